"""One static onboarding sequence in memory: frames, ideal cameras, object poses, GT masks.

Model-free: only the images, the per-frame intrinsics and the object pose ``T_m2c`` are read
(never ``models/``). Images are in the IDEAL (undistorted) camera of each frame, so that every
mask estimated here lives in the pixels of ``BopScene.read_image(..., undistort=True)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pipeline.bop.camera import Camera, Fisheye624
from pipeline.bop.dataset import BopScene
from pipeline.layout import sequence_key
from pipeline.utils.files import FileFormatError


@dataclass
class OnboardingSequence:
    """Frames of one sequence (V frames), everything in the ideal cameras.

    Attributes:
        obj_id, side: which object and which side (``up`` / ``down``).
        im_ids: [V] BOP image ids.
        images: V arrays, uint8 ``[H, W, 3]`` RGB or ``[H, W]`` gray.
        cameras: V ideal ``Camera`` (pinhole or equidistant).
        R: [V, 3, 3] model-to-camera rotations; t_mm: [V, 3] translations (mm).
        valid: V bool ``[H, W]``: pixels that the raw camera actually saw (fisheye
            undistortion leaves black corners), or None when every pixel is valid.
        gt_masks: V bool ``[H, W]`` shipped visible masks, or None.
    """

    obj_id: int
    side: str
    im_ids: list[int]
    images: list[np.ndarray]
    cameras: list[Camera]
    R: np.ndarray  # [V, 3, 3]
    t_mm: np.ndarray  # [V, 3]
    valid: list[np.ndarray] | None = None
    gt_masks: list[np.ndarray] | None = None

    def __len__(self) -> int:
        return len(self.im_ids)

    @property
    def key(self) -> str:
        return sequence_key(self.obj_id, self.side)

    @property
    def gray(self) -> bool:
        return self.images[0].ndim == 2


def raw_valid_mask(raw: Camera | Fisheye624, ideal: Camera) -> np.ndarray | None:
    """bool [H, W] of the ideal camera: pixels whose ray lands inside the raw image.

    None for a pinhole raw camera (the ideal camera is the raw one: all pixels valid).
    """
    if not isinstance(raw, Fisheye624):
        return None
    uv, ok = raw.project(ideal.pixel_rays().reshape(-1, 3))
    inside = ok & (uv[:, 0] >= -0.5) & (uv[:, 0] <= raw.width - 0.5) & (uv[:, 1] >= -0.5) & (
        uv[:, 1] <= raw.height - 0.5)
    return inside.reshape(ideal.height, ideal.width)


def load_sequence(scene: BopScene, obj_id: int, side: str, with_gt: bool = True,
                  max_frames: int | None = None) -> OnboardingSequence:
    """Read one onboarding sequence through ``BopScene`` (images undistorted).

    Args:
        scene: ``BopDataset.onboarding(obj_id, side)``.
        with_gt: also read the shipped ``mask_visib`` of the object when the scene has them.
        max_frames: keep at most this many frames, evenly spaced (None: all).
    Raises:
        FileFormatError: a frame without a GT pose of ``obj_id`` (the pose is the input).
    """
    im_ids = scene.image_ids()
    if max_frames is not None and len(im_ids) > max_frames:
        pick = np.linspace(0, len(im_ids) - 1, int(max_frames)).round().astype(int)
        im_ids = [im_ids[i] for i in sorted(set(pick.tolist()))]
    has_gt = with_gt and scene.has_masks(visib=True)
    images, cameras, Rs, ts, valids, gts = [], [], [], [], [], []
    valid_cache: dict[tuple, np.ndarray | None] = {}
    for im_id in im_ids:
        inst = [g for g in scene.gt(im_id) if g.obj_id == int(obj_id) and g.valid_pose]
        if not inst:
            raise FileFormatError(f"{scene.file('scene_gt')}: image {im_id} has no pose of object "
                                  f"{obj_id}; onboarding needs the object pose in every frame")
        g = inst[0]
        raw, cam = scene.camera(im_id), scene.ideal_camera(im_id)
        ck = (repr(raw), cam)
        if ck not in valid_cache:
            valid_cache[ck] = raw_valid_mask(raw, cam)
        images.append(scene.read_image(im_id, undistort=True))
        cameras.append(cam)
        Rs.append(np.asarray(g.R, dtype=np.float64).reshape(3, 3))
        ts.append(np.asarray(g.t_mm, dtype=np.float64).reshape(3))
        valids.append(valid_cache[ck])
        if has_gt:
            gts.append(scene.read_mask(im_id, g.gt_id, visib=True, undistort=True))
    any_invalid = any(v is not None for v in valids)
    if any_invalid:
        valids = [v if v is not None else np.ones((c.height, c.width), bool)
                  for v, c in zip(valids, cameras, strict=True)]
    return OnboardingSequence(int(obj_id), side, list(im_ids), images, cameras, np.stack(Rs),
                              np.stack(ts), valids if any_invalid else None,
                              gts if has_gt else None)
