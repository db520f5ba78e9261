"""Weight-free onboarding masks: desk model + visual hull + GrabCut, iterated.

From images, intrinsics and object poses alone (no CAD, no network):

1. Geometry: the up direction (``geometry.estimate_up``); the field half-width at the object's
   distance bounds its size.
2. Desk: the plane under the object and its mosaics, near and far (``desk.DeskModel``); per
   frame the desk difference ``D``.
3. Seeds: ``D > seed.tau`` (opened, holes filled); later seed rounds rebuild the mosaics
   without the current hull.
4. Visual hull from the seeds (coarse grid, then fine), nothing below the desk; its
   silhouettes are the multi-view prior.
5. GrabCut per frame on a crop around the silhouette, the desk model rebuilt without the
   silhouettes and the hull re-carved from the masks, ``iterations`` times; a re-carve that is
   empty or disagrees with its masks (``hull.min_agree_iou``) keeps the previous hull. The last
   masks get their boundary placed on a finer crop (``refine_boundary``).
6. Flat objects (``footprint``): their seeds are empty or fragments, so a slab cut from the
   desk mosaic starts step 5 instead of, or besides, the seed hull; the run whose masks agree
   best with their re-carve is kept.

Work runs at ``work_max_side``, GrabCut at ``grabcut.max_side`` per crop; masks come back at
the full resolution of the ideal cameras.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from pipeline.bop.camera import Camera
from pipeline.config import settings
from pipeline.masks import fill_holes, grabcut_labels, mask_iou
from pipeline.onboarding.desk import (
    DeskModel,
    DeskSamples,
    Frames,
    MosaicGrid,
    PlaneFit,
    estimate_vignetting,
    fit_desk_plane,
    frames_from_images,
)
from pipeline.onboarding.footprint import flat_prior
from pipeline.onboarding.geometry import (
    Plane,
    camera_centers,
    estimate_up,
    farthest_point_sampling,
    field_half_width_mm,
    project_points,
    scaled_camera,
)
from pipeline.onboarding.hull import VoxelHull, carve, silhouette
from pipeline.onboarding.sequence import OnboardingSequence


class NoObjectFoundError(RuntimeError):
    """No voxel survived carving: the seeds disagree across frames (message says what to try)."""


@dataclass
class MaskEstimate:
    """Masks of one sequence: V bool [H, W] in the ideal cameras, plus diagnostics."""

    masks: list[np.ndarray]
    info: dict = field(default_factory=dict)
    prompts: list[dict] | None = None  # per frame box/point (for prompting a segmenter)
    # seconds since the start at each step's end: measured, so kept out of ``info`` (the data)
    seconds: dict[str, float] = field(default_factory=dict)


def _odd_kernel(r: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))


def keep_components(mask: np.ndarray, prior: np.ndarray, min_frac: float) -> np.ndarray:
    """Keep connected components that overlap ``prior`` and have >= min_frac of the largest."""
    n, lab, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if n <= 2:
        return mask
    areas = stats[1:, cv2.CC_STAT_AREA]
    over = np.bincount(lab[prior & mask], minlength=n)[1:]
    ok = (over > 0) & (areas >= min_frac * areas.max())
    return np.isin(lab, np.flatnonzero(ok) + 1)


def seed_mask(D: np.ndarray, cfg, k_open: np.ndarray) -> np.ndarray:
    """bool [H, W] object seed from a desk difference map D [H, W] (NaN: unknown).

    The seed is where the fraction of pixels with ``D > tau`` in a ``window_px`` box reaches
    ``min_frac`` (a textured object differs from the desk only in places), opened by ``k_open``,
    holes filled.
    """
    diff = (np.nan_to_num(D, nan=0.0) > cfg.tau).astype(np.float32)
    w = int(cfg.window_px)
    frac = cv2.boxFilter(diff, -1, (w, w), borderType=cv2.BORDER_CONSTANT) if w > 1 else diff
    m = (frac >= cfg.min_frac).astype(np.uint8)
    m = cv2.morphologyEx(m, cv2.MORPH_OPEN, k_open) > 0
    return fill_holes(m)


def working_frames(seq: OnboardingSequence, max_side: int) -> tuple[Frames, list[float]]:
    """The sequence shrunk so that its longest image side is <= max_side; per-frame scales."""
    ims, cams, vals, scales = [], [], [], []
    for i, (im, cam) in enumerate(zip(seq.images, seq.cameras, strict=True)):
        s = min(1.0, max_side / max(cam.width, cam.height))
        c = scaled_camera(cam, s)
        ims.append(cv2.resize(im, c.size, interpolation=cv2.INTER_AREA) if s < 1 else im)
        cams.append(c)
        scales.append(s)
        if seq.valid is not None:
            vals.append(cv2.resize(seq.valid[i].astype(np.uint8), c.size,
                                   interpolation=cv2.INTER_NEAREST) > 0)
    return frames_from_images(ims, cams, seq.R, seq.t_mm, vals or None), scales


def farthest_views(R: np.ndarray, t_mm: np.ndarray, k: int) -> list[int]:
    """Up to k frame indices spread over viewing directions (farthest point sampling of the
    unit camera directions seen from the object), sorted."""
    C = camera_centers(R, t_mm)
    d = C / np.linalg.norm(C, axis=1, keepdims=True)
    return sorted(farthest_point_sampling(len(d), k, lambda j: np.linalg.norm(d - d[j], axis=1)))


def _crop_maps(x0: float, y0: float, w: float, h: float, gw: int, gh: int, s: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """Maps from a (gw x gh) resampling of the full-res crop to working-resolution pixels.

    Crop pixel (i, j) is full-res ``u = (i + 0.5) w / gw - 0.5 + x0``, which is working-res
    ``(u + 0.5) s - 0.5`` (pixel-centre aligned resizes).
    """
    i = (np.arange(gw, dtype=np.float64) + 0.5) * w / gw - 0.5 + x0
    j = (np.arange(gh, dtype=np.float64) + 0.5) * h / gh - 0.5 + y0
    mx = np.broadcast_to(((i + 0.5) * s - 0.5)[None, :], (gh, gw)).astype(np.float32)
    my = np.broadcast_to(((j + 0.5) * s - 0.5)[:, None], (gh, gw)).astype(np.float32)
    return np.ascontiguousarray(mx), np.ascontiguousarray(my)


def _object(fg: np.ndarray, prior: np.ndarray, cfg) -> np.ndarray:
    """A GrabCut result's object: the components that touch ``prior`` and are not tiny
    (``cfg.min_component_frac``), holes filled where ``cfg.fill_holes``."""
    fg = keep_components(fg, prior, cfg.min_component_frac)
    return fill_holes(fg) if cfg.fill_holes else fg


def grabcut_frame(image: np.ndarray, sil_w: np.ndarray, D_w: np.ndarray, s: float,
                  valid: np.ndarray | None, cfg, seed: int) -> tuple[np.ndarray, list[int]]:
    """GrabCut one full-resolution frame, seeded by a working-resolution prior.

    image: uint8 [H, W(, 3)]; valid: bool [H, W] or None; sil_w: bool [h, w] hull silhouette at
    working resolution (scale ``s``); D_w: float32 [h, w] desk difference (NaN: unknown); cfg:
    ``onboard_masks.grabcut``. Returns the bool [H, W] mask and its crop box [x0, y0, w, h]
    (full-res pixels).
    """
    H, W = image.shape[:2]
    out = np.zeros((H, W), bool)
    ys, xs = np.nonzero(sil_w)
    if len(xs) == 0:
        return out, [0, 0, 0, 0]
    bx0, bx1 = (xs.min() - 0.5 + 0.5) / s - 0.5, (xs.max() + 1.0) / s - 0.5
    by0, by1 = (ys.min()) / s - 0.5, (ys.max() + 1.0) / s - 0.5
    m = cfg.crop_margin * max(bx1 - bx0, by1 - by0) + 2.0 / s
    x0, y0 = int(max(0, np.floor(bx0 - m))), int(max(0, np.floor(by0 - m)))
    x1, y1 = int(min(W, np.ceil(bx1 + m) + 1)), int(min(H, np.ceil(by1 + m) + 1))
    w, h = x1 - x0, y1 - y0
    g = min(1.0, cfg.max_side / max(w, h))
    gw, gh = max(8, round(w * g)), max(8, round(h * g))
    crop = image[y0:y1, x0:x1]
    img = cv2.resize(crop, (gw, gh), interpolation=cv2.INTER_AREA) if (gw, gh) != (w, h) else crop
    mx, my = _crop_maps(x0, y0, w, h, gw, gh, s)
    sil = cv2.remap(sil_w.astype(np.float32), mx, my, cv2.INTER_LINEAR,
                    borderMode=cv2.BORDER_CONSTANT, borderValue=0) > 0.5
    D = cv2.remap(np.nan_to_num(D_w, nan=-1.0), mx, my, cv2.INTER_NEAREST,
                  borderMode=cv2.BORDER_CONSTANT, borderValue=-1.0)
    known = D >= 0
    lab = np.full((gh, gw), cv2.GC_BGD, np.uint8)
    lab[cv2.dilate(sil.astype(np.uint8), _odd_kernel(int(cfg.bg_margin_px))) > 0] = cv2.GC_PR_BGD
    lab[sil] = cv2.GC_PR_FGD
    lab[sil & known & (D < cfg.tau_desk)] = cv2.GC_PR_BGD
    core = cv2.erode(sil.astype(np.uint8), _odd_kernel(int(cfg.fg_erode_px))) > 0
    lab[core & known & (D > cfg.tau_object)] = cv2.GC_FGD
    if valid is not None:
        vc = cv2.resize(valid[y0:y1, x0:x1].astype(np.uint8), (gw, gh),
                        interpolation=cv2.INTER_NEAREST) > 0
        lab[~vc] = cv2.GC_BGD
    fgl = (lab == cv2.GC_FGD) | (lab == cv2.GC_PR_FGD)
    if not fgl.any():
        return out, [x0, y0, w, h]
    if fgl.all():
        lab[0, :] = lab[-1, :] = lab[:, 0] = lab[:, -1] = cv2.GC_PR_BGD
    img_x, lab_x = with_shadowed_desk(img, lab, cfg.shadow_factors, int(cfg.shadow_rows))
    fg = _object(grabcut_labels(img_x, lab_x, cfg.iterations, seed)[:gh], sil, cfg)
    if (gw, gh) != (w, h):
        fg = cv2.resize(fg.astype(np.float32), (w, h), interpolation=cv2.INTER_LINEAR) > 0.5
    out[y0:y1, x0:x1] = fg
    return out, [x0, y0, w, h]


def with_shadowed_desk(image: np.ndarray, labels: np.ndarray, factors, rows: int
                       ) -> tuple[np.ndarray, np.ndarray]:
    """The crop and its labels with rows appended: sure-background pixels darkened by each of
    ``factors``, labelled sure background (no factors or no sure background: the crop as it is).

    Why: where the desk model is unknown next to the object, GrabCut's colour models alone let a
    dark object take in its shadow; shadowed desk colours in the background model keep it out.
    """
    if not len(factors) or rows <= 0:
        return image, labels
    im = image if image.ndim == 3 else image[:, :, None]
    desk = im[labels == cv2.GC_BGD]
    if len(desk) == 0:
        return image, labels
    w = im.shape[1]
    pick = desk[np.linspace(0, len(desk) - 1, rows * w).round().astype(np.int64)]
    extra = [np.clip(pick.astype(np.float32) * float(f), 0, 255).astype(np.uint8)
             .reshape(rows, w, im.shape[2]) for f in factors]
    out = np.concatenate([im, *extra], 0)
    lab = np.concatenate([labels, np.full((rows * len(factors), w), cv2.GC_BGD, np.uint8)], 0)
    return (out if image.ndim == 3 else out[:, :, 0]), lab


def refine_boundary(image: np.ndarray, mask: np.ndarray, valid: np.ndarray | None, cfg,
                    seed: int) -> np.ndarray:
    """The last round's mask with its boundary placed again on a finer crop.

    A second GrabCut on a crop of at most ``boundary.max_side`` px may move the boundary only
    within ``boundary.band_px``: sure object inside the mask eroded by the band, sure background
    beyond it dilated by the band. Why: the coarse crop loses thin parts, and a finer crop without
    a band lets the boundary run onto desk texture of the object's colours.

    image: uint8 [H, W(, 3)]; mask: bool [H, W]; valid: bool [H, W] or None. Returns bool [H, W];
    ``mask`` itself where the band leaves nothing to decide or GrabCut finds no object.
    """
    bcfg = cfg.boundary
    band = int(bcfg.band_px)
    if band <= 0 or not mask.any():
        return mask
    H, W = mask.shape
    ys, xs = np.nonzero(mask)
    pad = 2 * band + 2
    x0, y0 = max(0, xs.min() - pad), max(0, ys.min() - pad)
    x1, y1 = min(W, xs.max() + pad + 1), min(H, ys.max() + pad + 1)
    w, h = x1 - x0, y1 - y0
    g = min(1.0, int(bcfg.max_side) / max(w, h))
    gw, gh = max(8, round(w * g)), max(8, round(h * g))
    crop, m = image[y0:y1, x0:x1], mask[y0:y1, x0:x1]
    if (gw, gh) != (w, h):
        crop = cv2.resize(crop, (gw, gh), interpolation=cv2.INTER_AREA)
        m = cv2.resize(m.astype(np.float32), (gw, gh), interpolation=cv2.INTER_LINEAR) > 0.5
    b = max(1, round(band * g))
    k = _odd_kernel(b)
    m8 = m.astype(np.uint8)
    lab = np.full((gh, gw), cv2.GC_BGD, np.uint8)
    lab[cv2.dilate(m8, k) > 0] = cv2.GC_PR_BGD
    lab[m] = cv2.GC_PR_FGD
    lab[cv2.erode(m8, k) > 0] = cv2.GC_FGD
    if valid is not None:
        vc = valid[y0:y1, x0:x1]
        if vc.shape != (gh, gw):
            vc = cv2.resize(vc.astype(np.uint8), (gw, gh), interpolation=cv2.INTER_NEAREST) > 0
        lab[~vc] = cv2.GC_BGD
    if not ((lab == cv2.GC_PR_FGD) | (lab == cv2.GC_FGD)).any() or (lab != cv2.GC_BGD).all():
        return mask
    fg = _object(grabcut_labels(crop, lab, bcfg.iterations, seed), m, cfg)
    if not fg.any():
        return mask
    if (gw, gh) != (w, h):
        fg = cv2.resize(fg.astype(np.float32), (w, h), interpolation=cv2.INTER_LINEAR) > 0.5
    out = np.zeros_like(mask)
    out[y0:y1, x0:x1] = fg
    return out


def _to_full(mask_w: np.ndarray, cam: Camera) -> np.ndarray:
    """bool [H, W]: a working-resolution mask brought to the full resolution of ``cam``."""
    if mask_w.shape == (cam.height, cam.width):
        return mask_w.copy()
    return cv2.resize(mask_w.astype(np.float32), cam.size, interpolation=cv2.INTER_LINEAR) > 0.5


def _to_working(mask: np.ndarray, cam: Camera) -> np.ndarray:
    if mask.shape == (cam.height, cam.width):
        return mask
    return cv2.resize(mask.astype(np.float32), cam.size, interpolation=cv2.INTER_AREA) > 0.5


def estimate_grabcut_hull(seq: OnboardingSequence, cfg, seed: int = 0) -> MaskEstimate:
    """Estimate the object mask of every frame (module docstring); cfg: ``onboard_masks``.

    Raises NoObjectFoundError when carving keeps no voxel.
    """
    return GrabCutHull(seq, cfg, seed).estimate()


@dataclass
class DeskFit:
    """What ``GrabCutHull.fit_desk`` finds: the working frames (vignetting divided out where
    estimated) and their scales, the desk plane, the mosaics' grids and samples, and the
    ``info`` it adds. A retry given it takes its working frames too (``work_max_side`` is in
    ``desk_key``) instead of shrinking the images again.

    It depends on the frames, their poses and the ``desk``, ``work_max_side`` and
    ``up_min_spread`` settings alone (``desk_key``), so one sequence's retries, whose settings
    change the seeds and GrabCut, share it: the plane sweep and the mosaic sampling, about a
    tenth of an attempt. The samples' lazily filled caches are shared with it; nothing else in
    it changes after the fit.
    """

    fr: Frames
    scales: list[float]  # ``working_frames``' per-frame scales of ``fr``
    fit: PlaneFit
    plane_ok: bool
    grids: list[MosaicGrid]
    samples: list[DeskSamples]
    info: dict


def desk_key(cfg) -> str:
    """The settings a ``DeskFit`` depends on (``onboard_masks`` options), as one string."""
    return json.dumps({k: settings(cfg[k]) for k in ("desk", "work_max_side", "up_min_spread")},
                      sort_keys=True)


class GrabCutHull:
    """One sequence's masks, step by step (``estimate`` runs them in the module's order):

    ``fit_desk`` (plane, mosaics, grid basis) -> ``seed_hull`` (seed rounds) ->
    ``find_slab`` (footprint slab) -> ``refine`` from the seed hull, the slab or both
    (``choose_refinement``) -> ``prompts``. The desk differences (``desk_differences``) and
    the hull's silhouettes (``prior_silhouettes``) are what the steps share.
    """

    def __init__(self, seq: OnboardingSequence, cfg, seed: int = 0, desk: DeskFit | None = None):
        # plain settings: the per-frame loops read them thousands of times a sequence
        self.seq, self.cfg, self.seed, self.desk = seq, settings(cfg), seed, desk
        cfg = self.cfg
        self.t0 = time.perf_counter()
        self.info: dict = {}
        self.seconds: dict[str, float] = {}  # step -> seconds since t0 (``MaskEstimate.seconds``)
        if desk is None:
            self.fr, self.scales = working_frames(seq, int(cfg.work_max_side))
        else:  # a retry: the working frames its desk was fitted on (same poses, same cameras)
            self.fr, self.scales = desk.fr, desk.scales
        self.V = len(self.fr.images)
        self.up = estimate_up(self.fr.R, self.fr.t_mm, cfg.up_min_spread)
        self.half = field_half_width_mm(self.fr.cameras, self.fr.t_mm)
        desk = cfg.desk
        self.k_ex = _odd_kernel(int(desk.exclude_dilate_px))
        self.front_cos = desk.front_cos
        self.front_min_r = float(desk.front_min_r) * self.half
        self.hidden_unknown = bool(desk.hidden_unknown)

    def _seconds(self) -> float:
        return round(time.perf_counter() - self.t0, 3)

    # ---- desk ------------------------------------------------------------------------------
    def fit_desk(self) -> None:
        """The desk plane (a wider sweep when the narrow one finds no contrast), its mosaics
        and the desk frame the hull grids use; ``self.desk`` where given (a retry's)."""
        if self.desk is None:
            self.desk = self._fit_desk()
        d = self.desk
        self.fr, self.fit, self.plane_ok = d.fr, d.fit, d.plane_ok
        self.grids, self.samples = d.grids, d.samples
        self.hull_plane = d.fit.plane if d.plane_ok else None
        self.info.update(d.info)
        self.seconds["desk"] = self._seconds()
        e1, e2 = d.fit.plane.basis()
        self.basis = np.stack([e1, e2, d.fit.plane.n])  # desk frame: the grid's third axis is up
        self.extrude = bool(self.cfg.extrude_to_desk) and d.plane_ok

    def _fit_desk(self) -> DeskFit:
        cfg, fr, half = self.cfg, self.fr, self.half
        info: dict = {}
        sweep = fr.subset(farthest_views(fr.R, fr.t_mm, int(cfg.desk.n_views)))
        fit = fit_desk_plane(sweep, self.up, half, cfg.desk)
        plane_ok = fit.contrast >= cfg.desk.min_contrast
        wide = cfg.desk.retry_sweep_extent
        if not plane_ok and wide:
            # little desk texture around the object (large uniform tiles): the object's own
            # surface wins the sweep; a wider patch takes in more desk. The sweep's cost leans
            # to planes nearer the cameras (a wide patch alone finds planes above the object),
            # so the wider sweep is trusted only when it finds the desk lower: the desk is the
            # lowest surface around the object
            fit2 = fit_desk_plane(sweep, self.up, half,
                                  settings({**cfg.desk, "sweep_extent": float(wide)},
                                           cfg.desk._path))
            info.update(plane_contrast_narrow=round(fit.contrast, 4),
                        plane_h_wide_mm=round(fit2.plane.h, 3))
            if fit2.contrast >= cfg.desk.min_contrast and fit2.plane.h < fit.plane.h:
                fit, plane_ok = fit2, True
                info["plane_sweep_extent"] = float(wide)
        info.update(up=self.up.round(5).tolist(), plane_n=fit.plane.n.round(5).tolist(),
                    plane_h_mm=round(fit.plane.h, 3), plane_contrast=round(fit.contrast, 4),
                    plane_used=bool(plane_ok), field_half_mm=round(half, 2))
        # near (fine) and far desk mosaics: rays passing over a tall object meet the desk far
        # behind it; a farther mosaic's cells are far_cell_scale times the near one's
        e0, fs = float(cfg.desk.mosaic_extents[0]), float(cfg.desk.far_cell_scale)
        grids = [MosaicGrid(fit.plane, e * half,
                            round(int(cfg.desk.cells_mosaic) * e / e0 / (fs if k else 1.0)))
                 for k, e in enumerate(cfg.desk.mosaic_extents)]
        # the grids' samples, cells and coverage depend only on the frames, their poses and
        # the plane: taken once, shared by every round's rebuild
        samples = [DeskSamples.take(fr, g, self.front_cos, self.front_min_r) for g in grids]
        fr = self.flat_field(fr, samples, info)
        return DeskFit(fr, self.scales, fit, bool(plane_ok), grids, samples, info)

    def prior_silhouettes(self, h: VoxelHull) -> list[np.ndarray]:
        """The hull's silhouette in every frame (standing on the desk when extruded)."""
        hx = h.extruded() if self.extrude else h
        return [silhouette(hx, self.fr.cameras[i], self.fr.R[i], self.fr.t_mm[i])
                for i in range(self.V)]

    def desk_differences(self, sils: list[np.ndarray] | None) -> list[np.ndarray]:
        """Per frame, the difference to the desk model (NaN: unknown), the mosaics rebuilt
        without the silhouettes ``sils`` (dilated); nearer mosaics first."""
        cfg, fr = self.cfg, self.fr
        excl = None if sils is None else [cv2.dilate(s.astype(np.uint8), self.k_ex) > 0
                                          for s in sils]
        out = [np.full((c.height, c.width), np.nan, np.float32) for c in fr.cameras]
        for k, grid in enumerate(self.grids):
            desk = DeskModel.build(fr, grid, excl, int(cfg.desk.min_views),
                                   front_cos=self.front_cos, front_min_r_mm=self.front_min_r,
                                   hidden_unknown=self.hidden_unknown, samples=self.samples[k],
                                   gain_cells=cfg.desk.gain_cells)
            for i in range(self.V):
                todo = np.isnan(out[i])
                if k > 0:
                    # a farther mosaic takes only the rays that meet the desk beyond the
                    # nearer ones: where a nearer mosaic is unknown (the desk under the
                    # object), its coarse cells would give the object's own colour
                    todo &= ~self.samples[k - 1].covers(i)
                if todo.any():
                    box = None
                    if k > 0:  # (a farther mosaic: only the box of the rays it takes)
                        ys, xs = np.nonzero(todo)
                        box = (int(xs.min()), int(ys.min()), int(xs.max()) + 1,
                               int(ys.max()) + 1)
                    d = desk.difference(fr, i, int(cfg.desk.envelope_px), box)
                    out[i][todo] = d[todo]
        return out

    # ---- hulls -----------------------------------------------------------------------------
    def seed_hull(self) -> tuple[VoxelHull | None, list[np.ndarray] | None,
                                 NoObjectFoundError | None]:
        """Seeds and the first hull; later seed rounds leave the current object out of the
        mosaic. Returns the hull (None when the first round's carve is empty), its
        silhouettes and that round's error."""
        cfg, fr = self.cfg, self.fr
        k_open = _odd_kernel(int(cfg.seed.open_px))
        ext = cfg.hull.coarse_extent * self.half
        lo, hi = -np.full(3, ext), np.full(3, ext)
        if self.plane_ok:
            lo[2] = self.fit.plane.h
        sils = None
        hull: VoxelHull | None = None
        prev: tuple[list[np.ndarray], list[np.ndarray]] | None = None
        for _ in range(int(cfg.seed.rounds)):
            D = self.desk_differences(sils)
            seeds = [seed_mask(d, cfg.seed, k_open) for d in D]
            # pixels without a desk model (beyond it, off the desk) give no evidence: no vote
            known = [~np.isnan(d) if fr.valid is None else (~np.isnan(d) & fr.valid[i])
                     for i, d in enumerate(D)]
            if prev is not None:
                # a later round leaves the current silhouettes out of the mosaic, so the desk
                # they hide from most frames becomes unknown; where a loose first hull hides
                # most of the object, the object would lose its votes and the hull collapse.
                # There, the earlier round's evidence stands
                seeds = [np.where(k, s, ps) for s, k, ps in zip(seeds, known, prev[0],
                                                                 strict=True)]
                known = [k | pk for k, pk in zip(known, prev[1], strict=True)]
            prev = (seeds, known)
            try:
                # seeds miss parts of the object (desk-coloured parts): carve leniently (a
                # soft hull)
                hull = _carve_twice(lo, hi, seeds, fr, self.hull_plane, self.basis, cfg,
                                    miss_frac=cfg.seed.miss_frac, valid=known)
            except NoObjectFoundError as e:
                if hull is None:
                    return None, sils, e  # (a flat object's footprint may still be found)
                self.info["seed_hull_kept"] = True  # a later round disagrees: keep the last
                break
            sils = self.prior_silhouettes(hull)
        return hull, sils, None

    def flat_field(self, fr: Frames, samples: list[DeskSamples], info: dict) -> Frames:
        """The working frames with the lens's vignetting divided out, and the mosaics'
        ``samples`` alike (in place); ``fr`` itself where it is not.

        The falloff is estimated on the near mosaic's desk cells (``estimate_vignetting``) and
        divided out where it reaches ``desk.vignetting_min`` (null, the default: nothing estimated).
        """
        vmin = self.cfg.desk.vignetting_min
        if vmin is None:
            return fr
        a = estimate_vignetting(samples[0], None, int(self.cfg.desk.min_views))
        info["vignetting"] = round(a, 4)
        if a < float(vmin):
            return fr
        fr = fr.flat_fielded(a)
        for smp in samples:
            smp.flat_field(fr, a)
        return fr

    def find_slab(self, hull: VoxelHull | None) -> tuple[VoxelHull | None, dict]:
        """A flat object is part of the desk to the desk model: its footprint in the mosaic
        gives a slab (None when the footprint is off, the desk unused or nothing found)."""
        fcfg = self.cfg.footprint
        if not fcfg.enabled or not self.plane_ok:
            return None, {}
        slab, finfo = flat_prior(self.fr, self.fit.plane, self.half, hull, fcfg, self.front_cos,
                                 self.seed)
        self.info.update(finfo)
        return slab, finfo

    def refine(self, hull: VoxelHull, sils: list[np.ndarray], tag: str,
               bounds: tuple[np.ndarray, np.ndarray] | None = None
               ) -> tuple[list, VoxelHull, dict]:
        """GrabCut every frame from the prior ``sils``, re-carve (within ``bounds``, default
        the hull's), repeat ``iterations`` times (module docstring)."""
        cfg, seq = self.cfg, self.seq
        n_it = int(cfg.iterations)
        min_sil_iou = float(cfg.grabcut.min_sil_iou)
        min_agree = float(cfg.hull.min_agree_iou)
        rinfo: dict = {"hull_mask_iou": [], "n_kept_sil": 0}
        masks: list[np.ndarray] = []
        for it in range(n_it):
            D = self.desk_differences(sils)
            masks = []
            for i in range(self.V):
                m, _ = grabcut_frame(seq.images[i], sils[i], D[i], self.scales[i],
                                     None if seq.valid is None else seq.valid[i], cfg.grabcut,
                                     self.seed + 7919 * i + it)
                if it + 1 == n_it:
                    m = refine_boundary(seq.images[i], m,
                                        None if seq.valid is None else seq.valid[i],
                                        cfg.grabcut, self.seed + 7919 * i + it)
                if min_sil_iou > 0 and it + 1 == n_it:  # (earlier rounds: the carve decides)
                    sf = _to_full(sils[i], seq.cameras[i])
                    if mask_iou(m, sf) < min_sil_iou:  # GrabCut collapsed or flipped
                        m = sf
                        rinfo["n_kept_sil"] += 1
                masks.append(m)
            if it + 1 < n_it:
                hull, sils = self._recarve(hull, sils, masks, bounds, min_agree, rinfo)
                bounds = None
            self.seconds[f"{tag}_iter{it}"] = self._seconds()
        return masks, hull, rinfo

    def _recarve(self, hull: VoxelHull, sils: list[np.ndarray], masks: list[np.ndarray],
                 bounds: tuple[np.ndarray, np.ndarray] | None, min_agree: float, rinfo: dict
                 ) -> tuple[VoxelHull, list[np.ndarray]]:
        """The hull carved again from the GrabCut masks, or the previous one when that comes
        out empty or its silhouettes agree less than ``min_agree`` with the masks."""
        cfg, fr = self.cfg, self.fr
        lo, hi = hull.bounds() if bounds is None else bounds
        pad = cfg.hull.refine_pad * hull.voxel_mm
        lo, hi = lo - pad, hi + pad
        if self.plane_ok:
            lo[2] = self.fit.plane.h
        masks_w = [_to_working(m, c) for m, c in zip(masks, fr.cameras, strict=True)]
        try:
            new_hull = _carve_twice(lo, hi, masks_w, fr, self.hull_plane, self.basis, cfg,
                                    coarse=False)
            new_sils = self.prior_silhouettes(new_hull)
            agree = float(np.mean([mask_iou(a, b) for a, b in
                                   zip(new_sils, masks_w, strict=True)]))
        except NoObjectFoundError:
            new_hull, agree = None, 0.0
        rinfo["hull_mask_iou"].append(round(agree, 3))
        if new_hull is not None and agree >= min_agree:
            return new_hull, new_sils
        # the GrabCut masks disagree (the hull collapsed): keep the previous hull
        rinfo["hull_kept"] = rinfo.get("hull_kept", 0) + 1
        return hull, sils

    def choose_refinement(self, hull: VoxelHull | None, sils: list[np.ndarray] | None,
                          slab: VoxelHull | None, finfo: dict
                          ) -> tuple[list[np.ndarray], VoxelHull, dict]:
        """GrabCut / hull iterations from the seed hull; from the footprint slab where the seed
        hull missed a flat object, or where the seed hull's masks disagree across the frames
        (the run whose masks agree best with their re-carved hull is kept)."""
        fcfg, info = self.cfg.footprint, self.info
        if hull is None or (slab is not None and finfo.get("hull_cover", 1.0)
                            < fcfg.min_hull_cover):
            masks, hull, rinfo = self.refine(slab, self.prior_silhouettes(slab), "slab")
            info["footprint_used"] = True
            return masks, hull, rinfo
        masks, hull, rinfo = self.refine(hull, sils, "hull")
        retry = float(fcfg.retry_below_agree) if slab is not None else 0.0
        if _agreement(rinfo) < retry:
            slab_sils = [a | b for a, b in zip(self.prior_silhouettes(slab), sils, strict=True)]
            (slo, shi), (hlo, hhi) = slab.bounds(), hull.bounds()
            m2, h2, r2 = self.refine(slab, slab_sils, "retry",
                                     (np.minimum(slo, hlo), np.maximum(shi, hhi)))
            info["seed_hull_mask_iou"] = rinfo["hull_mask_iou"]
            info["retry_hull_mask_iou"] = r2["hull_mask_iou"]
            if _agreement(r2) > _agreement(rinfo):
                masks, hull, rinfo = m2, h2, r2
                info["footprint_used"] = True
        return masks, hull, rinfo

    def prompts(self, masks: list[np.ndarray]) -> list[dict]:
        """Per frame, the mask's box (xyxy, full resolution) and the object origin's pixel:
        prompts for a segmenter (``sam_prompted``)."""
        seq, out = self.seq, []
        for i in range(self.V):
            uv, ok, _ = project_points(seq.cameras[i], seq.R[i], seq.t_mm[i], np.zeros((1, 3)))
            ys, xs = np.nonzero(masks[i])
            box = ([int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())] if len(xs)
                   else None)
            out.append({"box_xyxy": box, "origin_uv": uv[0].tolist() if ok[0] else None})
        return out

    def estimate(self) -> MaskEstimate:
        """The masks of every frame, with the steps' diagnostics in ``info``."""
        self.fit_desk()
        hull, sils, seed_error = self.seed_hull()
        slab, finfo = self.find_slab(hull)
        self.seconds["seed_hull"] = self._seconds()
        if hull is None and slab is None:
            raise seed_error
        masks, hull, rinfo = self.choose_refinement(hull, sils, slab, finfo)
        self.info.update(rinfo)
        self.info.update(n_voxels=int(hull.n), voxel_mm=round(hull.voxel_mm, 4))
        self.seconds["total"] = self._seconds()
        return MaskEstimate(masks, self.info, self.prompts(masks), dict(self.seconds))


def _agreement(rinfo: dict) -> float:
    """The first re-carve's mean silhouette IoU with the masks it came from (1: none)."""
    return rinfo["hull_mask_iou"][0] if rinfo["hull_mask_iou"] else 1.0


def _carve_twice(lo: np.ndarray, hi: np.ndarray, masks: list[np.ndarray], fr: Frames,
                 plane: Plane | None, basis: np.ndarray, cfg, coarse: bool = True,
                 miss_frac: float | None = None, valid: list[np.ndarray] | None = None
                 ) -> VoxelHull:
    """Coarse grid over [lo, hi], then a fine grid over the kept voxels (GaussianObject).

    Boxes are in the desk frame (``basis`` rows); with a plane, the fine box reaches down to
    the desk so that the hull can be extruded onto it.
    """
    hc = {}
    if miss_frac is not None:
        hc["miss_frac"] = float(miss_frac)
    # a voxel seen by a handful of frames only is not carved by the others: ask for a share
    hc["min_seen"] = max(int(cfg.hull.min_seen),
                         int(np.floor(float(cfg.hull.min_seen_share) * len(masks))))
    hc = settings({**cfg.hull, **hc}, cfg.hull._path)
    valid = fr.valid if valid is None else valid
    if coarse:
        h0 = carve(lo, hi, int(hc.coarse_n), masks, fr.cameras, fr.R, fr.t_mm, plane, hc,
                   valid, basis)
        if h0.n == 0:
            raise NoObjectFoundError(
                "visual hull is empty: the seed masks disagree across frames (check that the "
                "poses in scene_gt.json are model-to-camera in mm, or lower "
                "onboard_masks.seed.tau / raise onboard_masks.hull.miss_frac)")
        lo, hi = h0.bounds()
        pad = hc.refine_pad * h0.voxel_mm
        lo, hi = lo - pad, hi + pad
        if plane is not None:
            lo[2] = plane.h
    h1 = carve(lo, hi, int(hc.fine_n), masks, fr.cameras, fr.R, fr.t_mm, plane, hc, valid,
               basis)
    if h1.n == 0:
        raise NoObjectFoundError(
            "visual hull is empty after refinement: the refined masks disagree across frames "
            "(check that the poses in scene_gt.json are model-to-camera in mm, or raise "
            "onboard_masks.hull.miss_frac or tol_px)")
    return h1
