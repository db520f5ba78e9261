"""Shared fixtures: a tiny BOP dataset written with plain JSON and PNG writes."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pipeline.utils.files import write_json

W, H = 80, 64
K = [100.0, 0.0, 40.0, 0.0, 100.0, 32.0, 0.0, 0.0, 1.0]
POSE = {"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [0, 0, 500]}


def rect(r0, r1, c0, c1):
    m = np.zeros((H, W), bool)
    m[r0:r1, c0:c1] = True
    return m


def write_scene(root, scene_id, images):
    """images: {im_id: [(obj_id, amodal mask, visible mask, visib_fract)]}."""
    d = root / "test" / f"{scene_id:06d}"
    cams, gts, infos = {}, {}, {}
    for im_id, insts in images.items():
        cams[str(im_id)] = {"cam_K": K, "depth_scale": 1.0}
        cv2.imwrite(str(_mk(d / "rgb") / f"{im_id:06d}.png"), np.zeros((H, W, 3), np.uint8))
        gts[str(im_id)] = [{"obj_id": o, **POSE} for o, *_ in insts]
        infos[str(im_id)] = [{"bbox_obj": [0, 0, 1, 1], "bbox_visib": [0, 0, 1, 1],
                              "px_count_all": 1, "px_count_valid": 1, "px_count_visib": 1,
                              "visib_fract": vf} for *_, vf in insts]
        for k, (_, full, vis, _) in enumerate(insts):
            for folder, m in (("mask", full), ("mask_visib", vis)):
                cv2.imwrite(str(_mk(d / folder) / f"{im_id:06d}_{k:06d}.png"),
                            m.astype(np.uint8) * 255)
    write_json(d / "scene_camera.json", cams)
    write_json(d / "scene_gt.json", gts)
    write_json(d / "scene_gt_info.json", infos)


def _mk(p):
    p.mkdir(parents=True, exist_ok=True)
    return p


@pytest.fixture()
def bop_root(tmp_path):
    root = tmp_path / "tiny"
    write_json(root / "models" / "models_info.json",
               {str(o): {"diameter": 10.0} for o in (1, 2, 3)})
    write_scene(root, 1, {
        0: [(1, rect(10, 30, 20, 60), rect(10, 20, 20, 60), 0.5),  # box from the amodal mask
            (2, rect(40, 50, 40, 50), np.zeros((H, W), bool), 0.0),  # empty visible: skipped
            (3, rect(0, 10, 0, 10), rect(0, 1, 0, 5), 0.05)],  # visib_fract < 0.1: ignore
        1: [],  # no instance
        2: [(1, rect(5, 15, 5, 15), rect(5, 15, 5, 15), 1.0)],  # not a target
    })
    write_scene(root, 2, {7: [(2, rect(30, 60, 10, 70), rect(30, 60, 10, 70), 1.0)]})
    write_json(root / "test_targets_bop24.json",
               [{"scene_id": 2, "im_id": 7}, {"scene_id": 1, "im_id": 1},
                {"scene_id": 1, "im_id": 0}])
    return root
