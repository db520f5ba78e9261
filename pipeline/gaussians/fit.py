"""Fit one Gaussian object to the static onboarding frames of an object (GFreeDet, sec. 2).

Per object: masked, zoomed square crops of every onboarding frame (``up`` and ``down``); every
``holdout_every``-th frame is held out for evaluation. The Gaussians are seeded by a visual
hull carved from up to ``hull_views`` views per sequence picked by farthest point sampling over
the object rotations, then optimised with

    loss = w_l1 |I - I*|_1 + w_ssim (1 - SSIM(I, I*)) + w_sil BCE(A, M*)

(I rendered colour, A rendered alpha, I* masked crop, M* mask), Adam with per-parameter
learning rates, 3DGS densification (clone small / split large Gaussians whose accumulated
view-space gradient is high, prune transparent or huge ones) until ``densify_until`` and an
opacity reset every ``opacity_reset_every`` steps. Every number is a key of
``conf/onboarding/*.yaml``.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from pipeline.bop.camera import Camera
from pipeline.gaussians.model import Gaussians, rgb_to_sh_dc
from pipeline.gaussians.rasterize import raster_options, rasterize
from pipeline.masks import mask_iou
from pipeline.utils.inputs import note_input

log = logging.getLogger(__name__)


@dataclass
class OnboardingView:
    """One masked, zoomed onboarding crop."""

    image: np.ndarray    # float32 [S, S, 3] in [0, 1], background outside the mask
    mask: np.ndarray     # bool [S, S]
    camera: Camera       # the crop's camera
    T_m2c: np.ndarray    # float64 [4, 4] object-to-camera, mm
    side: str            # "up" | "down"
    im_id: int


# ---- data ------------------------------------------------------------------------------
def square_box(mask: np.ndarray, pad_factor: float) -> tuple[int, int, int]:
    """(x0, y0, side) of the square box around the mask's bbox enlarged by ``pad_factor``."""
    ys, xs = np.nonzero(mask)
    if xs.size == 0:
        raise ValueError("empty object mask: cannot crop")
    cx, cy = 0.5 * (xs.min() + xs.max()), 0.5 * (ys.min() + ys.max())
    side = int(math.ceil(max(xs.max() - xs.min() + 1, ys.max() - ys.min() + 1) * pad_factor))
    return int(round(cx - side / 2)), int(round(cy - side / 2)), max(side, 2)


def make_crop(
    image: np.ndarray,  # uint8 [H, W, 3] or [H, W]
    mask: np.ndarray,   # bool [H, W]
    camera: Camera,
    crop_size: int,
    pad_factor: float,
    background: np.ndarray,  # [3] in [0, 1]
) -> tuple[np.ndarray, np.ndarray, Camera]:
    """Masked square crop around the object, resized to crop_size (float32 RGB, bool mask,
    the crop's camera: ``Camera.crop_resize`` keeps the projection model)."""
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=2)
    x0, y0, side = square_box(mask, pad_factor)
    H, W = mask.shape
    pad = max(0, -x0, -y0, x0 + side - W, y0 + side - H)
    img_p = cv2.copyMakeBorder(image, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    msk_p = cv2.copyMakeBorder(mask.astype(np.float32), pad, pad, pad, pad,
                               cv2.BORDER_CONSTANT, value=0)
    sl = (slice(y0 + pad, y0 + pad + side), slice(x0 + pad, x0 + pad + side))
    interp = cv2.INTER_AREA if side > crop_size else cv2.INTER_LINEAR
    img = cv2.resize(img_p[sl], (crop_size, crop_size), interpolation=interp)
    msk = cv2.resize(msk_p[sl], (crop_size, crop_size), interpolation=interp) > 0.5
    img = img.astype(np.float32) / 255.0
    img = np.where(msk[..., None], img, background[None, None, :].astype(np.float32))
    cam = camera.crop_resize(x0, y0, side, side, crop_size, crop_size)
    return img.astype(np.float32), msk, cam


def _scene_camera(scene, im_id: int) -> Camera:
    cam = scene.ideal_camera(im_id) if hasattr(scene, "ideal_camera") else scene.camera(im_id)
    if not isinstance(cam, Camera):  # Fisheye624: images are undistorted into its ideal camera
        cam = cam.ideal_equidistant()
    return cam


def load_onboarding_views(
    dataset,                 # pipeline.bop.dataset.BopDataset
    obj_id: int,
    onb,                     # cfg.onboarding
    masks_dir: Path | None,  # outputs/<ds>/onboarding_masks (masks: estimated)
    background: np.ndarray,
) -> list[OnboardingView]:
    """Crops of every onboarding frame of ``obj_id`` (sides ``onb.sides``), masks from
    ``onb.masks``: ``gt`` (the dataset's ``mask_visib``) or ``estimated`` (the onboard_masks
    stage's PNGs)."""
    from pipeline.utils.files import FileFormatError

    views = []
    seen: list[str] = []  # per sequence: its folder, frames and frames with too small a mask
    for side in onb.sides:
        scene = dataset.onboarding(obj_id, side)
        if onb.masks == "gt" and not scene.has_masks(visib=True):
            # HOT3D's Quest3 gray onboarding streams ship no masks
            raise FileFormatError(
                f"onboarding.masks=gt: {scene.folder('mask_visib')} does not exist (this "
                "download ships no onboarding masks); use onboarding.masks=estimated with the "
                "masks of `python -m stages.onboard_masks` (onboard_masks=grabcut_hull or sam)")
        n_small = 0
        for im_id in scene.image_ids():
            gts = [g for g in scene.gt(im_id) if int(g.obj_id) == int(obj_id)]
            if not gts:
                raise FileFormatError(f"onboarding obj_{obj_id:06d}_{side} frame {im_id}: no GT "
                                      f"pose of object {obj_id}")
            gt = gts[0]
            if onb.masks == "gt":
                mask = scene.read_mask(im_id, gt.gt_id, visib=True)
            elif onb.masks == "estimated":
                p = Path(masks_dir) / f"obj_{obj_id:06d}_{side}" / f"{im_id:06d}.png"
                m = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
                note_input(p)
                if m is None:
                    raise FileFormatError(f"onboarding mask not found: {p} (run "
                                          "`python -m stages.onboard_masks` or set "
                                          "onboarding.masks=gt)")
                mask = m > 127
            else:
                raise ValueError(f"onboarding.masks must be 'gt' or 'estimated', got {onb.masks!r}")
            if mask.sum() < onb.min_mask_px:
                n_small += 1
                continue
            image = scene.read_image(im_id)
            T = np.eye(4)
            T[:3, :3] = np.asarray(gt.R, dtype=np.float64).reshape(3, 3)
            T[:3, 3] = np.asarray(gt.t_mm, dtype=np.float64).reshape(3)
            img, msk, cam = make_crop(image, mask, _scene_camera(scene, im_id), onb.crop_size,
                                      onb.crop_pad, background)
            views.append(OnboardingView(img, msk, cam, T, side, int(im_id)))
        n = len(scene.image_ids())
        seen.append(f"{scene.dir}: " + ("no frames" if n == 0 else
                                         f"{n_small} of {n} frames with a smaller mask"))
    if not views:
        raise ValueError(f"object {obj_id}: no onboarding frame with a mask of >= "
                         f"{onb.min_mask_px} px ({'; '.join(seen)}; masks: {onb.masks}): "
                         "nothing to fit; check the sequences and their masks")
    return views


def split_holdout(views: list[OnboardingView], every: int) -> tuple[list, list]:
    """Every ``every``-th view (per side, from the ``every // 2``-th) is held out; 0 = none."""
    if every <= 0:
        return views, []
    train, test = [], []
    for side in dict.fromkeys(v.side for v in views):
        sv = [v for v in views if v.side == side]
        for i, v in enumerate(sv):
            (test if i % every == every // 2 else train).append(v)
    return train, test


# ---- visual hull ----------------------------------------------------------------------
def rotation_fps(Rs: np.ndarray, k: int) -> list[int]:
    """Farthest point sampling of k rotations [M, 3, 3] under the geodesic angle
    ``acos((tr(R_i^T R_j) - 1) / 2)``, starting from the first."""
    m = len(Rs)
    if m <= k:
        return list(range(m))
    chosen = [0]
    dist = np.full(m, np.inf)
    for _ in range(k - 1):
        tr = np.einsum("mij,ij->m", Rs, Rs[chosen[-1]])
        dist = np.minimum(dist, np.arccos(np.clip((tr - 1) / 2, -1, 1)))
        chosen.append(int(np.argmax(dist)))
    return chosen


def _inside_counts(pts: np.ndarray, views: list[OnboardingView]) -> np.ndarray:
    """For points [M, 3] (object frame): in how many views' masks they project, [M] int."""
    count = np.zeros(len(pts), dtype=np.int32)
    for v in views:
        pc = pts @ v.T_m2c[:3, :3].T + v.T_m2c[:3, 3]
        uv, valid = v.camera.project(pc)
        ui, vi = np.round(uv[:, 0]).astype(np.int64), np.round(uv[:, 1]).astype(np.int64)
        S_h, S_w = v.mask.shape
        ok = valid & (pc[:, 2] > 0) & (ui >= 0) & (ui < S_w) & (vi >= 0) & (vi < S_h)
        hit = np.zeros(len(pts), dtype=bool)
        hit[ok] = v.mask[vi[ok], ui[ok]]
        count += hit
    return count


def _grid(lo: np.ndarray, hi: np.ndarray, res: int) -> tuple[np.ndarray, float, tuple]:
    voxel = float((hi - lo).max()) / res
    dims = tuple(int(max(1, math.ceil((hi[i] - lo[i]) / voxel))) for i in range(3))
    axes = [lo[i] + (np.arange(dims[i]) + 0.5) * voxel for i in range(3)]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    return g, voxel, dims


def visual_hull(views: list[OnboardingView], onb, rng: np.random.Generator
                ) -> tuple[np.ndarray, np.ndarray, float]:
    """Seed points [M, 3] (mm), colours [M, 3] and voxel size (mm) of the visual hull.

    Views: up to ``onb.hull_views`` per side by rotation FPS. A voxel is kept when it projects
    inside >= n - ``onb.hull_tolerance`` of the n masks; grid ``onb.hull_coarse_res``^3 in a
    box around the origin sized from the masks' back-projection, then ``onb.hull_res``^3 in the
    kept voxels' box. Only surface voxels (a 6-neighbour carved away) seed Gaussians.
    """
    sel = []
    for side in dict.fromkeys(v.side for v in views):
        sv = [v for v in views if v.side == side]
        idx = rotation_fps(np.stack([v.T_m2c[:3, :3] for v in sv]), onb.hull_views)
        sel += [sv[i] for i in idx]
    n = len(sel)
    need = max(1, n - onb.hull_tolerance)
    half = 0.0
    for v in sel:  # the farthest mask pixel from the origin's projection, back-projected
        z = float(np.linalg.norm(v.T_m2c[:3, 3]))
        uv_o, _ = v.camera.project(v.T_m2c[:3, 3][None])
        ys, xs = np.nonzero(v.mask)
        r_px = np.hypot(xs - uv_o[0, 0], ys - uv_o[0, 1]).max()
        half = max(half, r_px / min(v.camera.fx, v.camera.fy) * z)
    half *= onb.hull_box_margin
    lo, hi = np.full(3, -half), np.full(3, half)
    for res in (onb.hull_coarse_res, onb.hull_res):
        pts, voxel, dims = _grid(lo, hi, res)
        keep = _inside_counts(pts, sel) >= need
        if not keep.any():
            raise ValueError(f"visual hull is empty ({n} views, need >= {need} masks per voxel): "
                             "masks or poses inconsistent; check the onboarding masks")
        k = pts[keep]
        lo, hi = k.min(0) - voxel, k.max(0) + voxel
    occ = keep.reshape(dims)
    padded = np.pad(occ, 1)
    interior = occ.copy()
    for ax in range(3):
        for sh in (-1, 1):
            interior &= np.roll(padded, sh, axis=ax)[1:-1, 1:-1, 1:-1]
    surf = pts[(occ & ~interior).reshape(-1)]
    if len(surf) > onb.init_max_points:
        surf = surf[np.sort(rng.choice(len(surf), onb.init_max_points, replace=False))]
    col_sum = np.zeros((len(surf), 3))
    col_n = np.zeros(len(surf))
    for v in sel:
        pc = surf @ v.T_m2c[:3, :3].T + v.T_m2c[:3, 3]
        uv, _ = v.camera.project(pc)
        ui = np.clip(np.round(uv[:, 0]).astype(int), 0, v.mask.shape[1] - 1)
        vi = np.clip(np.round(uv[:, 1]).astype(int), 0, v.mask.shape[0] - 1)
        hit = v.mask[vi, ui]
        col_sum[hit] += v.image[vi[hit], ui[hit]]
        col_n[hit] += 1
    colors = np.where(col_n[:, None] > 0, col_sum / np.maximum(col_n, 1)[:, None], 0.5)
    return surf, colors, voxel


def init_gaussians(points: np.ndarray, colors: np.ndarray, voxel: float, onb) -> Gaussians:
    """Isotropic Gaussians at the hull points (std = ``init_scale`` voxels, opacity
    ``init_opacity``, SH degree ``sh_degree`` with only the DC term set)."""
    n = len(points)
    k = (onb.sh_degree + 1) ** 2
    sh = torch.zeros(n, k, 3)
    sh[:, 0] = rgb_to_sh_dc(torch.as_tensor(colors, dtype=torch.float32))
    op = float(onb.init_opacity)
    return Gaussians(means=torch.as_tensor(points, dtype=torch.float32),
                     quats=torch.tensor([[1.0, 0, 0, 0]]).repeat(n, 1),
                     log_scales=torch.full((n, 3), math.log(voxel * onb.init_scale)),
                     opacity_logits=torch.full((n,), math.log(op / (1 - op))), sh=sh)


# ---- losses ----------------------------------------------------------------------------
def ssim(a: torch.Tensor, b: torch.Tensor, window: int = 11, sigma: float = 1.5) -> torch.Tensor:
    """Mean SSIM of images a, b [B, 3, H, W] in [0, 1] (Gaussian window, zero padding)."""
    x = torch.arange(window, dtype=a.dtype, device=a.device) - window // 2
    g1 = torch.exp(-x * x / (2 * sigma * sigma))
    g1 = g1 / g1.sum()
    w = (g1[:, None] * g1[None, :]).expand(a.shape[1], 1, window, window).contiguous()

    def filt(z):
        return F.conv2d(z, w, padding=window // 2, groups=a.shape[1])

    mu_a, mu_b = filt(a), filt(b)
    s_aa = filt(a * a) - mu_a * mu_a
    s_bb = filt(b * b) - mu_b * mu_b
    s_ab = filt(a * b) - mu_a * mu_b
    c1, c2 = 0.01 ** 2, 0.03 ** 2
    m = ((2 * mu_a * mu_b + c1) * (2 * s_ab + c2)) / (
        (mu_a ** 2 + mu_b ** 2 + c1) * (s_aa + s_bb + c2))
    return m.mean()


def masked_psnr(pred: np.ndarray, gt: np.ndarray, mask: np.ndarray) -> float:
    """PSNR (dB, peak 1) over the pixels of mask [H, W] of images [H, W, 3] in [0, 1]."""
    if not mask.any():
        return float("nan")
    mse = float(((pred[mask] - gt[mask]) ** 2).mean())
    return 10.0 * math.log10(1.0 / max(mse, 1e-12))


# ---- optimisation ----------------------------------------------------------------------
PARAM_NAMES = ("means", "quats", "log_scales", "opacity_logits", "sh0", "shN")


class _Trainer:
    """Adam over the Gaussian parameters with densification-aware optimizer state."""

    def __init__(self, g: Gaussians, onb, scene_scale: float, device: str):
        self.onb, self.scene_scale, self.device = onb, scene_scale, device
        t = {"means": g.means, "quats": g.quats, "log_scales": g.log_scales,
             "opacity_logits": g.opacity_logits, "sh0": g.sh[:, :1], "shN": g.sh[:, 1:]}
        self.params = {k: torch.nn.Parameter(v.detach().clone().to(device)) for k, v in t.items()}
        lr = onb.lr
        self.base_lr = {"means": lr.means * scene_scale, "quats": lr.quats,
                        "log_scales": lr.scales, "opacity_logits": lr.opacities,
                        "sh0": lr.sh0, "shN": lr.shN}
        self.opt = torch.optim.Adam([{"params": [self.params[k]], "lr": self.base_lr[k],
                                      "name": k} for k in PARAM_NAMES], eps=1e-15)
        self.reset_stats()

    def gaussians(self) -> Gaussians:
        p = self.params
        return Gaussians(p["means"], p["quats"], p["log_scales"], p["opacity_logits"],
                         torch.cat([p["sh0"], p["shN"]], dim=1))

    @property
    def n(self) -> int:
        return int(self.params["means"].shape[0])

    def reset_stats(self) -> None:
        self.grad2d = torch.zeros(self.n, device=self.device)
        self.count = torch.zeros(self.n, device=self.device)

    def set_means_lr(self, step: int, total: int) -> None:
        frac = step / max(total, 1)
        lr = self.base_lr["means"] * (self.onb.lr.means_final_factor ** frac)
        for group in self.opt.param_groups:
            if group["name"] == "means":
                group["lr"] = lr

    def _remap(self, src: torch.Tensor, new_vals: dict[str, torch.Tensor],
               fresh: torch.Tensor) -> None:
        """Replace every parameter by new_vals (rows from old rows ``src``); Adam moments are
        carried over from ``src`` except for ``fresh`` rows (zeroed)."""
        for group in self.opt.param_groups:
            name = group["name"]
            old = group["params"][0]
            new = torch.nn.Parameter(new_vals[name].detach().contiguous())
            state = self.opt.state.pop(old, None)
            if state:
                for key in ("exp_avg", "exp_avg_sq"):
                    s = state[key][src].clone()
                    s[fresh] = 0
                    state[key] = s
                self.opt.state[new] = state
            group["params"] = [new]
            self.params[name] = new
        self.reset_stats()

    @torch.no_grad()
    def densify(self, step: int) -> dict[str, int]:
        onb, p = self.onb.densify, self.params
        avg = self.grad2d / self.count.clamp_min(1)
        scales_max = p["log_scales"].exp().amax(-1)
        high = avg > onb.grow_grad2d
        small = scales_max <= onb.grow_scale3d * self.scene_scale
        if self.n >= onb.max_gaussians:
            high = torch.zeros_like(high)
        clone, split = high & small, high & ~small
        n_old = self.n
        keep_old = ~split
        idx_keep = torch.nonzero(keep_old)[:, 0]
        idx_clone = torch.nonzero(clone)[:, 0]
        idx_split = torch.nonzero(split)[:, 0]
        vals = {k: [v[idx_keep], v[idx_clone]] for k, v in p.items()}
        if idx_split.numel():
            from pipeline.gaussians.raster_torch import quat_to_rotmat

            rot = quat_to_rotmat(p["quats"][idx_split])
            sc = p["log_scales"][idx_split].exp()
            for _ in range(2):
                noise = torch.randn(idx_split.numel(), 3, device=self.device,
                                    generator=self.gen) * sc
                for k, v in p.items():
                    if k == "means":
                        vals[k].append(v[idx_split] + torch.einsum("nij,nj->ni", rot, noise))
                    elif k == "log_scales":
                        vals[k].append(v[idx_split] - math.log(1.6))
                    else:
                        vals[k].append(v[idx_split])
        src = torch.cat([idx_keep, idx_clone, idx_split, idx_split])
        new_vals = {k: torch.cat(v) for k, v in vals.items()}
        fresh = torch.zeros(src.numel(), dtype=torch.bool, device=self.device)
        fresh[idx_keep.numel() + idx_clone.numel():] = True
        # prune transparent Gaussians, and (after the first reset) huge ones
        op = torch.sigmoid(new_vals["opacity_logits"])
        prune = op < onb.prune_opacity
        if step > self.onb.opacity_reset_every:
            prune |= new_vals["log_scales"].exp().amax(-1) > onb.prune_scale3d * self.scene_scale
        if bool(prune.all()):
            prune[:] = False
        keep = ~prune
        self._remap(src[keep], {k: v[keep] for k, v in new_vals.items()}, fresh[keep])
        return {"clone": int(idx_clone.numel()), "split": int(idx_split.numel()),
                "prune": int(prune.sum()), "n_before": n_old, "n_after": self.n}

    @torch.no_grad()
    def reset_opacity(self) -> None:
        cap = 2 * self.onb.densify.prune_opacity
        logit_cap = math.log(cap / (1 - cap))
        self.params["opacity_logits"].clamp_(max=logit_cap)
        for group in self.opt.param_groups:
            if group["name"] == "opacity_logits":
                st = self.opt.state.get(group["params"][0])
                if st:
                    st["exp_avg"].zero_()
                    st["exp_avg_sq"].zero_()


def _to_torch(views: list[OnboardingView], device: str):
    imgs = [torch.as_tensor(v.image, device=device) for v in views]
    masks = [torch.as_tensor(v.mask, device=device, dtype=torch.float32) for v in views]
    vms = [torch.as_tensor(v.T_m2c, dtype=torch.float32, device=device)[None] for v in views]
    return imgs, masks, vms


def fit_gaussians(
    train: list[OnboardingView],
    onb,
    renderer,     # cfg.renderer
    device: str,
    seed: int,
    gray: bool = False,
    init: Gaussians | None = None,
    log_every: int = 0,
    log_name: str = "fit",
) -> tuple[Gaussians, dict]:
    """Optimise Gaussians on the training views; returns them (detached, CPU) and stats
    (steps, skipped non-finite steps, densification counts, seconds)."""
    t0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    if init is None:
        pts, cols, voxel = visual_hull(train, onb, rng)
        init = init_gaussians(pts, cols, voxel, onb)
    centre = init.means.mean(0)
    scene_scale = float((init.means - centre).norm(dim=-1).max().clamp_min(1e-3))
    tr = _Trainer(init, onb, scene_scale, device)
    tr.gen = torch.Generator(device=device).manual_seed(seed)
    imgs, masks, vms = _to_torch(train, device)
    bg = torch.as_tensor(list(onb.background), dtype=torch.float32, device=device)
    order = rng.permutation(len(train))
    skipped = consecutive = 0
    dens_log = []
    t_hull = time.perf_counter() - t0
    for step in range(onb.iterations):
        i = int(order[step % len(order)])
        if step % len(order) == len(order) - 1:
            order = rng.permutation(len(train))
        v = train[i]
        deg = min(onb.sh_degree, step // max(onb.sh_increase_every, 1))
        tr.set_means_lr(step, onb.iterations)
        out = rasterize(tr.gaussians(), vms[i], v.camera, deg, bg, **raster_options(renderer))
        means2d = out.meta["means2d"]
        if means2d.requires_grad:
            means2d.retain_grad()
        rgb = out.rgb[0]
        if gray:
            rgb = rgb.mean(-1, keepdim=True).expand_as(rgb)
        a = out.alpha[0, ..., 0].clamp(1e-6, 1 - 1e-6)
        pred, gt = rgb.permute(2, 0, 1)[None], imgs[i].permute(2, 0, 1)[None]
        loss = (onb.loss.l1 * (rgb - imgs[i]).abs().mean()
                + onb.loss.ssim * (1 - ssim(pred, gt))
                + onb.loss.silhouette * F.binary_cross_entropy(a, masks[i]))
        tr.opt.zero_grad(set_to_none=True)
        loss.backward()
        # one device sync per step: loss and every gradient finite
        checks = [torch.isfinite(loss)] + [torch.isfinite(p.grad).all()
                                          for p in tr.params.values() if p.grad is not None]
        ok = bool(torch.stack(checks).all())
        if not ok:
            skipped += 1
            consecutive += 1
            tr.opt.zero_grad(set_to_none=True)
            if consecutive > onb.max_bad_steps:
                raise FloatingPointError(
                    f"Gaussian fit: {consecutive} consecutive steps with a non-finite loss or "
                    f"gradient (step {step}, {tr.n} Gaussians); lower onboarding.lr.* or check "
                    "the input crops")
            continue
        consecutive = 0
        with torch.no_grad():
            if means2d.grad is not None and step < onb.densify_until:
                # NDC-scaled view-space gradient, as 3DGS / gsplat accumulate it
                g2 = means2d.grad[0].clone()
                g2[:, 0] *= v.camera.width / 2
                g2[:, 1] *= v.camera.height / 2
                vis = (out.meta["radii"][0] > 0).float()
                tr.grad2d += g2.norm(dim=-1) * vis
                tr.count += vis
        tr.opt.step()
        d = onb.densify
        if (d.start <= step < onb.densify_until and step % d.every == 0 and step > 0):
            dens_log.append({"step": step, **tr.densify(step)})
        if step > 0 and onb.opacity_reset_every > 0 and step % onb.opacity_reset_every == 0 \
                and step < onb.densify_until:
            tr.reset_opacity()
        if log_every and (step % log_every == 0 or step == onb.iterations - 1):
            log.info("%s: step %d/%d loss %.4f, %d Gaussians, %.1f s", log_name, step + 1,
                     onb.iterations, float(loss.detach()), tr.n, time.perf_counter() - t0)
    g = tr.gaussians().detach().to("cpu")
    if gray:  # 3 equal channels
        g.sh[:] = g.sh.mean(-1, keepdim=True)
    stats = {"iterations": int(onb.iterations), "skipped_steps": skipped,
             "n_gaussians": g.n, "n_init": init.n, "scene_scale_mm": scene_scale,
             "hull_seconds": round(t_hull, 3), "densify": dens_log,
             "fit_seconds": round(time.perf_counter() - t0, 3)}
    return g, stats


@torch.no_grad()
def evaluate_views(g: Gaussians, views: list[OnboardingView], onb, renderer, device: str,
                   gray: bool = False) -> dict:
    """Masked PSNR (dB) and alpha-mask IoU (alpha > ``onb.eval_alpha_threshold``) per view
    and their means."""
    if not views:
        return {"n_views": 0, "psnr_masked": float("nan"), "iou": float("nan")}
    gd = g.to(device)
    bg = torch.as_tensor(list(onb.background), dtype=torch.float32, device=device)
    psnrs, ious = [], []
    for v in views:
        out = rasterize(gd, torch.as_tensor(v.T_m2c, dtype=torch.float32, device=device)[None],
                        v.camera, g.sh_degree, bg, **raster_options(renderer))
        rgb = out.rgb[0].clamp(0, 1)
        if gray:
            rgb = rgb.mean(-1, keepdim=True).expand_as(rgb)
        rgb = rgb.cpu().numpy()
        alpha = out.alpha[0, ..., 0].cpu().numpy()
        psnrs.append(masked_psnr(rgb, v.image, v.mask))
        ious.append(mask_iou(alpha > onb.eval_alpha_threshold, v.mask))
    return {"n_views": len(views), "psnr_masked": float(np.mean(psnrs)),
            "iou": float(np.mean(ious)), "psnr_min": float(np.min(psnrs)),
            "iou_min": float(np.min(ious))}
