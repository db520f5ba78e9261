"""A GT-free check of one sequence's onboarding masks, from its images and poses alone.

Real onboarding data ships no object masks, so the check scores a mask set with what is there.
Per frame ``i`` the visual hull carved from the other frames' masks (``hull``: per-frame votes,
so leaving a frame out is a subtraction) is projected into frame ``i``:

- ``inside``: the share of the mask inside that projection (mean over frames); 1.0 for correct
  masks, lower for leaks or for masks that each lose another part.
- ``area_cv``: coefficient of variation of mask area / hull silhouette area over the frames.
- ``consistency``: mean IoU of each mask with the projection (recorded; below 1 even for
  correct masks, a hull being looser than the object).
- ``separability``: 1 - Bhattacharyya coefficient between colour histograms of bands just
  inside and just outside each mask (recorded; near 0 on a look-alike desk).
- ``outside_px``: mask area outside the projection over its boundary length (recorded;
  shape-independent, unlike ``inside``).

``frame_score = min(inside, cover / neighbours' cover)``, ``cover`` being the share of the
hull's silhouette a mask covers against the median of the ``cover_neighbours`` nearest views. A
frame is flagged (left out of the fit) under ``frame_threshold``, with an empty mask, or when
its mask runs along more than ``border_max`` of the image border. The sequence ``score`` is
``inside - area_cv_weight * area_cv``; under ``threshold`` (``conf/mask_check/default.yaml``)
the masks are estimated again (``masks.estimate_checked``). The sequence is flagged (left out
as a whole) when fewer than ``min_good_share`` of its frames are good, its score is under
``drop_below`` (lower: a sequence between the two keeps its good frames), or its masks carve no
hull.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from pipeline.bop.camera import Camera
from pipeline.masks import mask_iou
from pipeline.onboarding.geometry import camera_centers, field_half_width_mm, scaled_camera
from pipeline.onboarding.hull import (
    VoxelHull,
    carve_votes,
    grid_centers,
    keep_rule,
    largest_components,
    mask_distances,
    silhouette,
)


@dataclass(frozen=True, kw_only=True)
class QualityCheck:
    """``mask_check``: the settings of ``mask_quality`` (``conf/mask_check/default.yaml``
    describes each one; its ``_target_`` builds this)."""

    enabled: bool
    threshold: float
    drop_below: float
    work_max_side: int
    coarse_n: int
    fine_n: int
    tol_px: float
    footprint: bool
    miss_frac: float
    min_miss: int
    min_seen_share: float
    area_cv_weight: float
    band_px: int
    bins: int
    clip_below: float
    clip_max_share: float
    frame_threshold: float
    cover_neighbours: int
    border_max: float
    min_good_share: float


def _working(masks: list[np.ndarray], images: list[np.ndarray], cams: list[Camera],
             max_side: int) -> tuple[list[np.ndarray], list[np.ndarray], list[Camera]]:
    ms, ims, cs = [], [], []
    for m, im, cam in zip(masks, images, cams, strict=True):
        s = min(1.0, max_side / max(cam.width, cam.height))
        c = scaled_camera(cam, s)
        if s < 1:
            m = cv2.resize(m.astype(np.float32), c.size, interpolation=cv2.INTER_AREA) > 0.5
            im = cv2.resize(im, c.size, interpolation=cv2.INTER_AREA)
        ms.append(np.asarray(m, bool))
        ims.append(im)
        cs.append(c)
    return ms, ims, cs


def _votes(pts: np.ndarray, s: float, dists: list[np.ndarray], cams: list[Camera],
           R: np.ndarray, t_mm: np.ndarray, tol_px: float, footprint: bool
           ) -> tuple[np.ndarray, np.ndarray]:
    """Per frame and voxel: seen [V, N] and inside [V, N] (bool)."""
    seen, ins = [], []
    for i in range(len(cams)):
        a, b = carve_votes(pts, s, dists[i:i + 1], cams[i:i + 1], R[i:i + 1], t_mm[i:i + 1],
                           tol_px, footprint=footprint)
        seen.append(a > 0)
        ins.append(b > 0)
    return np.stack(seen), np.stack(ins)


def _hull(occ: np.ndarray, pts: np.ndarray, s: float, g0: np.ndarray) -> VoxelHull:
    return VoxelHull(pts[occ.reshape(-1)], s, g0, np.eye(3), occ)


def _border_share(mask: np.ndarray) -> float:
    """The share of the image's border pixels (its outer ring) inside the mask."""
    ring = np.concatenate([mask[0], mask[-1], mask[1:-1, 0], mask[1:-1, -1]])
    return float(ring.mean()) if ring.size else 0.0


def _separability(image: np.ndarray, mask: np.ndarray, band_px: int, bins: int) -> float | None:
    """1 - Bhattacharyya coefficient of the colour histograms of the bands inside / outside."""
    if not mask.any():
        return None
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * band_px + 1, 2 * band_px + 1))
    m8 = mask.astype(np.uint8)
    inner = mask & ~(cv2.erode(m8, k) > 0)
    outer = (cv2.dilate(m8, k) > 0) & ~mask
    if inner.sum() < 8 or outer.sum() < 8:
        return None
    im = image if image.ndim == 3 else image[..., None]
    q = (im.astype(np.int64) * bins) // 256
    code = np.zeros(q.shape[:2], np.int64)
    for c in range(q.shape[2]):
        code = code * bins + q[..., c]
    n = bins ** q.shape[2]
    h1 = np.bincount(code[inner], minlength=n).astype(np.float64)
    h2 = np.bincount(code[outer], minlength=n).astype(np.float64)
    bc = float(np.sqrt(h1 / h1.sum() * h2 / h2.sum()).sum())
    return 1.0 - min(1.0, bc)


def mask_quality(images: list[np.ndarray], masks: list[np.ndarray], cameras: list[Camera],
                 R: np.ndarray, t_mm: np.ndarray, cfg: QualityCheck,
                 silhouettes: list | None = None) -> dict:
    """The GT-free check of one sequence's masks (module docstring).

    images: V uint8 [H, W(, 3)]; masks: V bool [H, W]; cameras: V ideal cameras; R: [V, 3, 3],
    t_mm: [V, 3] model-to-camera poses (mm). Returns ``score``, ``flagged``, ``inside``,
    ``min_inside``, ``area_cv``, ``consistency``, ``separability``, per-frame
    ``frame_consistency`` and ``frame_inside`` and the flag's ``reason`` (or None). A list
    ``silhouettes`` receives each frame's leave-one-out hull silhouette (bool, working resolution).
    """
    V = len(masks)
    ms, ims, cams = _working(masks, images, cameras, int(cfg.work_max_side))
    empty = [i for i, m in enumerate(ms) if not m.any()]
    out: dict = {"threshold": float(cfg.threshold), "drop_below": float(cfg.drop_below),
                 "frame_threshold": float(cfg.frame_threshold),
                 "n_frames": V}
    none = dict(score=0.0, flagged=True, inside=0.0, min_inside=0.0, consistency=0.0,
                area_cv=None, separability=None, frame_consistency=[], frame_inside=[],
                frame_cover=[], frame_border=[], frame_score=[0.0] * V,
                flagged_frames=list(range(V)),
                outside_px=None, max_outside_px=None)
    if V < 3 or len(empty) > V // 2:
        out.update(none, reason=f"{len(empty)} of {V} masks empty")
        return out
    if empty and V - len(empty) >= 3:
        return _with_empty_frames(images, masks, cameras, R, t_mm, cfg, silhouettes, empty)
    dists = mask_distances(ms)
    half = field_half_width_mm(cams, t_mm)
    lo, hi = np.full(3, -half), np.full(3, half)
    need = max(3, int(np.floor(cfg.min_seen_share * V)))
    # coarse: the box of the hull of all masks (tolerant), then the fine grid over it
    G, s, g0 = grid_centers(lo, hi, int(cfg.coarse_n))
    pts = G.reshape(-1, 3)
    seen, ins = carve_votes(pts, s, dists, cams, R, t_mm, float(cfg.tol_px))
    keep = keep_rule(seen, ins, need, float(cfg.miss_frac), int(cfg.min_miss))
    if not keep.any():
        out.update(none, reason="the masks carve an empty hull")
        return out
    kp = pts[keep]
    lo, hi = kp.min(0) - 1.5 * s, kp.max(0) + 1.5 * s
    G, s, g0 = grid_centers(lo, hi, int(cfg.fine_n))
    shape, pts = G.shape[:3], G.reshape(-1, 3)
    Sv, Iv = _votes(pts, s, dists, cams, R, t_mm, float(cfg.tol_px), bool(cfg.footprint))
    S_all, I_all = Sv.sum(0), Iv.sum(0)
    cons, ratios, seps, prec, out_px, cover = [], [], [], [], [], []
    border = [_border_share(m) for m in ms]
    k3 = np.ones((3, 3), np.uint8)
    for i in range(V):
        keep = keep_rule(S_all - Sv[i], I_all - Iv[i], need - 1, float(cfg.miss_frac),
                         int(cfg.min_miss))
        occ = keep.reshape(shape)
        if occ.any():
            occ = largest_components(occ, 0.2)
        sil = silhouette(_hull(occ, pts, s, g0), cams[i], R[i], t_mm[i])
        if silhouettes is not None:
            silhouettes.append(sil)
        cons.append(mask_iou(ms[i], sil))
        prec.append(float((ms[i] & sil).sum() / max(1, ms[i].sum())) if ms[i].any() else 0.0)
        cover.append(float((ms[i] & sil).sum() / sil.sum()) if sil.any() else 0.0)
        if ms[i].any():
            edge = int((ms[i] & ~(cv2.erode(ms[i].astype(np.uint8), k3) > 0)).sum())
            out_px.append(float((ms[i] & ~sil).sum()) / max(1, edge))
        if sil.sum() > 0:
            ratios.append(ms[i].sum() / sil.sum())
        sp = _separability(ims[i], ms[i], int(cfg.band_px), int(cfg.bins))
        if sp is not None:
            seps.append(sp)
    consistency = float(np.mean(cons))
    area_cv = float(np.std(ratios) / np.mean(ratios)) if len(ratios) > 1 and np.mean(ratios) > 0 \
        else 1.0
    inside = float(np.mean(prec))
    score = inside - float(cfg.area_cv_weight) * area_cv
    outside = float(np.mean(out_px)) if out_px else 0.0
    fscore = frame_scores(prec, cover, camera_centers(R, t_mm), int(cfg.cover_neighbours))
    bad = [i for i in range(V) if fscore[i] < float(cfg.frame_threshold) or not ms[i].any()
           or border[i] > float(cfg.border_max)]
    flagged, reason = _verdict(V, len(bad), score, inside, outside, area_cv, len(empty),
                               cfg)
    out.update(score=round(score, 4), flagged=flagged, consistency=round(consistency, 4),
               area_cv=round(area_cv, 4),
               separability=round(float(np.mean(seps)), 4) if seps else None,
               inside=round(inside, 4), min_inside=round(float(np.min(prec)), 4),
               outside_px=round(outside, 4) if out_px else None,
               max_outside_px=round(float(np.max(out_px)), 4) if out_px else None,
               frame_consistency=[round(c, 4) for c in cons],
               frame_inside=[round(p, 4) for p in prec],
               frame_cover=[round(c, 4) for c in cover],
               frame_border=[round(b, 4) for b in border],
               frame_score=[round(f, 4) for f in fscore], flagged_frames=bad, reason=reason)
    return out


def _verdict(V: int, n_bad: int, score: float, inside: float, outside: float, area_cv: float,
             n_empty: int, cfg: QualityCheck) -> tuple[bool, str | None]:
    """The sequence's flag and its reason: fewer good frames than ``min_good_share`` of ``V``, or a
    score under ``drop_below`` (masks wrong the same way pass frame by frame).
    """
    need = int(np.ceil(float(cfg.min_good_share) * V))
    few, low = V - n_bad < need, score < float(cfg.drop_below)
    if not few and not low:
        return False, None
    why = ([f"{n_bad} of {V} frames' masks look wrong (fewer than {need} good)"] if few else []
           ) + ([f"score {score:.3f} < {float(cfg.drop_below)}"] if low else [])
    return True, ("; ".join(why) + f": {100 * (1 - inside):.1f}% of the masks fall outside the "
                  f"hull of the other views ({outside:.1f} px along their boundary), area "
                  f"spread {area_cv:.2f}" + (f", {n_empty} empty" if n_empty else ""))


def _with_empty_frames(images, masks, cameras, R, t_mm, cfg: QualityCheck,
                       silhouettes: list | None, empty: list[int]) -> dict:
    """``mask_quality`` of the frames with a mask, the empty ones added back flagged (score 0,
    inside 0). Why: an empty mask carves every voxel away, leaving no hull for the others.
    """
    V = len(masks)
    idx = [i for i in range(V) if i not in set(empty)]
    sub_sils = None if silhouettes is None else []
    q = mask_quality([images[i] for i in idx], [masks[i] for i in idx],
                     [cameras[i] for i in idx], R[idx], t_mm[idx], cfg, sub_sils)
    q["n_frames"] = V
    if not q["frame_score"] or len(q["frame_inside"]) != len(idx):  # (no hull: all flagged)
        q.update(frame_score=[0.0] * V, flagged_frames=list(range(V)))
        return q
    for key in ("frame_consistency", "frame_inside", "frame_cover", "frame_border",
                "frame_score"):
        full = [0.0] * V
        for j, i in enumerate(idx):
            full[i] = q[key][j]
        q[key] = full
    bad = sorted({idx[j] for j in q["flagged_frames"]} | set(empty))
    inside = float(np.mean(q["frame_inside"]))
    area_cv = float(q["area_cv"])
    score = inside - float(cfg.area_cv_weight) * area_cv
    flagged, reason = _verdict(V, len(bad), score, inside, float(q["outside_px"] or 0.0),
                               area_cv,
                               len(empty), cfg)
    q.update(score=round(score, 4), inside=round(inside, 4), min_inside=0.0,
             consistency=round(float(np.mean(q["frame_consistency"])), 4),
             flagged=flagged, reason=reason, flagged_frames=bad)
    if silhouettes is not None:
        blank = np.zeros_like(sub_sils[0])
        it = iter(sub_sils)
        silhouettes.extend(blank if i in set(empty) else next(it) for i in range(V))
    return q


def frame_scores(inside: list[float], cover: list[float], centres: np.ndarray, k: int
                 ) -> list[float]:
    """Per frame ``min(inside, cover / neighbours' cover)`` (module docstring), capped at 1.

    ``centres`` [V, 3]: the cameras in the object frame; the neighbours are the ``k`` frames
    looking from the nearest directions.
    """
    d = centres / np.maximum(np.linalg.norm(centres, axis=1, keepdims=True), 1e-9)
    cos = d @ d.T
    out = []
    for i, (p, c) in enumerate(zip(inside, cover, strict=True)):
        order = [j for j in np.argsort(-cos[i]) if j != i and cover[j] > 0][:max(1, k)]
        ref = float(np.median([cover[j] for j in order])) if order else 0.0
        out.append(float(min(p, min(1.0, c / ref) if ref > 0 else 1.0)))
    return out


def consensus_clip(masks: list[np.ndarray], silhouettes: list[np.ndarray], q: dict,
                   cfg: QualityCheck) -> tuple[list[np.ndarray], list[int]]:
    """The masks with each leaking frame clipped to the hull of the other frames.

    A frame with less than ``clip_below`` of its mask inside the other frames' hull
    (``q['frame_inside']`` and ``silhouettes`` from the ``mask_quality`` call that made ``q``) is
    cut to that hull's silhouette. Where more than ``clip_max_share`` of the frames leak, nothing is
    clipped: the fault is the sequence's, and masks clipped to each other's hulls would agree
    however wrong. Returns the masks (the same objects where not clipped) and the clipped indices.
    """
    lim = float(cfg.clip_below)
    inside = q.get("frame_inside") or []
    todo = [i for i, p in enumerate(inside) if p < lim and masks[i].any()]
    if lim <= 0 or not todo or len(todo) > float(cfg.clip_max_share) * len(masks):
        return masks, []
    out, done = list(masks), []
    for i in todo:
        sil = silhouettes[i]
        if not sil.any():  # (no hull of the others here: nothing to clip to)
            continue
        if sil.shape != masks[i].shape:
            sil = cv2.resize(sil.astype(np.uint8), masks[i].shape[::-1],
                             interpolation=cv2.INTER_NEAREST) > 0
        out[i] = masks[i] & sil
        done.append(i)
    return out, done
