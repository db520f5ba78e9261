"""A tiny ray-cast onboarding sequence: a textured box or cylinder on a textured desk.

Exact per-pixel ray casting (no mesh, no dependency on pipeline.render), so the GT masks are
exact. World frame: desk z = 0, z up. The object frame is rotated arbitrarily w.r.t. the world
(the pipeline must not assume it is aligned with the desk), its origin is off the object's
centre, and it rests on the desk. Cameras orbit it with zero roll (look-at).
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from pipeline.bop import io
from pipeline.bop.camera import Camera
from pipeline.onboarding.sequence import OnboardingSequence


def _rot(axis: np.ndarray, ang: float) -> np.ndarray:
    return cv2.Rodrigues(np.asarray(axis, float) * ang)[0]


def _texture(p2: np.ndarray, rng_params: np.ndarray, base: np.ndarray, amp: float) -> np.ndarray:
    """Procedural colour [N, 3] from 2-D coordinates [N, 2] (sum of sinusoids + checker)."""
    val = np.zeros((len(p2), 3))
    for fx, fy, ph, c in rng_params:
        val += np.sin(p2[:, 0] * fx + p2[:, 1] * fy + ph)[:, None] * np.array(
            [0.8 + np.cos(c), 0.8 + np.cos(c + 2.1), 0.8 + np.cos(c + 4.2)])[None]
    chk = ((np.floor(p2[:, 0] / 30.0) + np.floor(p2[:, 1] / 30.0)) % 2)[:, None]
    return np.clip(base[None] + amp * val / len(rng_params) + 25 * chk, 0, 255)


def render_sequence(n_frames: int = 12, width: int = 160, height: int = 120,
                    shape: str = "box", camera_model: str = "pinhole", gray: bool = False,
                    side: str = "up", seed: int = 0, desk_amp: float = 90.0,
                    half_mm: tuple[float, float, float] | None = None,
                    offset_mm: tuple[float, float, float] = (6.0, -4.0, 10.0),
                    obj_amp: float = 110.0) -> tuple[OnboardingSequence, list[np.ndarray]]:
    """Render one sequence; returns it (with GT masks) and the per-frame depth of the object.

    ``half_mm``: the shape's half-sizes (default a 60 x 44 x 80 mm box or a 50 x 90 mm
    cylinder); ``offset_mm``: where the shape's centre is from the object origin (negated);
    ``obj_amp``: the object texture's contrast (0: one colour, shading only).
    """
    rng = np.random.default_rng(seed)
    half = (np.asarray(half_mm, float) if half_mm is not None else
            np.array([30.0, 22.0, 40.0]) if shape == "box" else np.array([25.0, 25.0, 45.0]))
    offset = np.asarray(offset_mm, float)  # object origin is not the shape's centre
    # object -> world rotation: a random yaw, a flip for 'down', a random roll about z_obj
    R_o2w = _rot([0, 0, 1], rng.uniform(0, 2 * np.pi)) @ (
        _rot([1, 0, 0], np.pi) if side == "down" else np.eye(3)) @ _rot([0, 0, 1], 0.7)
    # lowest point of the shape (in the object frame the shape is centred at -offset)
    if shape == "box":
        corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * half
    else:
        a = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        ring = np.stack([np.cos(a) * half[0], np.sin(a) * half[1], np.zeros_like(a)], 1)
        corners = np.concatenate([ring + [0, 0, half[2]], ring - [0, 0, half[2]]])
    low = ((corners - offset) @ R_o2w.T)[:, 2].min()
    t_o2w = np.array([rng.uniform(-20, 20), rng.uniform(-20, 20), -low])
    target = t_o2w + R_o2w @ (-offset)
    f = 0.9 * width if camera_model == "pinhole" else 0.45 * width
    cam = Camera(camera_model, f, f, (width - 1) / 2, (height - 1) / 2, width, height)
    desk_par = np.stack([rng.uniform(0.03, 0.15, 6), rng.uniform(0.03, 0.15, 6),
                         rng.uniform(0, 6, 6), rng.uniform(0, 6, 6)], 1)
    obj_par = np.stack([rng.uniform(0.1, 0.5, 5), rng.uniform(0.1, 0.5, 5),
                        rng.uniform(0, 6, 5), rng.uniform(0, 6, 5)], 1)
    desk_base = np.array([150.0, 120.0, 90.0])
    obj_base = np.array([60.0, 110.0, 190.0])
    light = np.array([0.3, -0.4, 0.87])
    light /= np.linalg.norm(light)
    rays_c = cam.pixel_rays().reshape(-1, 3)
    images, Rs, ts, gts = [], [], [], []
    for k in range(n_frames):
        az = 2 * np.pi * k / n_frames + rng.uniform(-0.1, 0.1)
        el = np.deg2rad(rng.uniform(25, 55))
        dist = rng.uniform(330, 380)
        C = target + dist * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az),
                                      np.sin(el)])
        z = target - C
        z /= np.linalg.norm(z)
        x = np.cross(z, [0, 0, 1.0])
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R_w2c = np.stack([x, y, z])
        t_w2c = -R_w2c @ C
        d_w = rays_c @ R_w2c  # world rays [N, 3]
        # desk
        s_desk = np.where(d_w[:, 2] < -1e-9, -C[2] / np.minimum(d_w[:, 2], -1e-9), np.inf)
        # object (in object frame, shape centred at -offset)
        o = R_o2w.T @ (C - t_o2w) + offset
        d = d_w @ R_o2w
        s_obj, nrm = _hit_shape(o, d, half, shape)
        obj = s_obj < s_desk
        col = np.zeros((len(d_w), 3))
        pd = C[None] + s_desk[:, None] * d_w
        ok = np.isfinite(s_desk) & ~obj
        col[ok] = _texture(pd[ok, :2], desk_par, desk_base, desk_amp)
        col[~np.isfinite(s_desk) & ~obj] = [40, 40, 60]
        po = o[None] + s_obj[obj, None] * d[obj]
        uvo = np.stack([po[:, 0] + 1.3 * po[:, 2], po[:, 1] - 0.7 * po[:, 2]], 1)
        shade = 0.55 + 0.45 * np.abs((nrm[obj] @ R_o2w.T) @ light)
        col[obj] = _texture(uvo, obj_par, obj_base, obj_amp) * shade[:, None]
        img = col.reshape(height, width, 3).astype(np.uint8)
        if gray:
            img = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
        images.append(img)
        gts.append(obj.reshape(height, width))
        Rs.append(R_w2c @ R_o2w)
        ts.append(R_w2c @ t_o2w + t_w2c)
    seq = OnboardingSequence(1, side, list(range(n_frames)), images, [cam] * n_frames,
                             np.stack(Rs), np.stack(ts), None, gts)
    return seq, gts


def _hit_shape(o: np.ndarray, d: np.ndarray, half: np.ndarray, shape: str
               ) -> tuple[np.ndarray, np.ndarray]:
    """Nearest positive hit distance [N] (inf: none) and normals [N, 3] of rays o + s d."""
    N = len(d)
    nrm = np.zeros((N, 3))
    with np.errstate(divide="ignore", invalid="ignore"):
        if shape == "box":
            t1 = (-half[None] - o[None]) / d
            t2 = (half[None] - o[None]) / d
            tn = np.minimum(t1, t2)
            tf = np.maximum(t1, t2)
            t_in = np.nanmax(tn, 1)
            t_out = np.nanmin(tf, 1)
            hit = (t_in <= t_out) & (t_in > 0)
            ax = np.nanargmax(tn, 1)
            nrm[np.arange(N), ax] = 1.0
            return np.where(hit, t_in, np.inf), nrm
        # cylinder about z: x^2/a^2 + y^2/a^2 <= 1, |z| <= hz
        a = half[0]
        A = d[:, 0] ** 2 + d[:, 1] ** 2
        B = 2 * (o[0] * d[:, 0] + o[1] * d[:, 1])
        Cc = o[0] ** 2 + o[1] ** 2 - a * a
        disc = B * B - 4 * A * Cc
        sq = np.sqrt(np.maximum(disc, 0))
        ts = (-B - sq) / (2 * A)
        zs = o[2] + ts * d[:, 2]
        side_hit = (disc >= 0) & (ts > 0) & (np.abs(zs) <= half[2])
        tc = np.where(d[:, 2] < 0, (half[2] - o[2]) / d[:, 2], (-half[2] - o[2]) / d[:, 2])
        pc = o[None, :2] + tc[:, None] * d[:, :2]
        cap_hit = (tc > 0) & ((pc ** 2).sum(1) <= a * a)
        s = np.full(N, np.inf)
        s[cap_hit] = tc[cap_hit]
        better = side_hit & (ts < s)
        s[better] = ts[better]
        nrm[:, 2] = 1.0
        ps = o[None] + ts[:, None] * d
        nrm[better] = np.concatenate([ps[better, :2] / a, np.zeros((better.sum(), 1))], 1)
        return s, nrm


def write_bop_sequence(seq: OnboardingSequence, root: Path, with_masks: bool = True) -> Path:
    """Write a sequence as ``<root>/onboarding_static/obj_XXXXXX_<side>`` (BOP layout)."""
    d = Path(root) / "onboarding_static" / seq.key
    cams, gts = {}, {}
    for k, im_id in enumerate(seq.im_ids):
        folder = "gray" if seq.gray else "rgb"
        io.write_image(d / folder / f"{im_id:06d}.png", seq.images[k])
        cams[im_id] = io.camera_entry_from_camera(seq.cameras[k], depth_scale=1.0)
        gts[im_id] = [{"obj_id": seq.obj_id, "cam_R_m2c": seq.R[k], "cam_t_m2c": seq.t_mm[k]}]
        if with_masks and seq.gt_masks is not None:
            io.write_mask(d / "mask_visib" / f"{im_id:06d}_000000.png", seq.gt_masks[k])
    io.save_scene_camera(d / "scene_camera.json", cams)
    io.save_scene_gt(d / "scene_gt.json", gts)
    return d
