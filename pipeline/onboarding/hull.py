"""Visual hulls by voxel carving, and their silhouettes: the one voxel hull of the pipeline.

Both carvings share the grid (``grid_centers``), the per-frame votes (``carve_votes``) and the
kept voxels (``VoxelHull``), and run coarse over a box around the origin, then fine over the
kept voxels' bounds (as GaussianObject):

- ``carve`` (onboarding masks): a voxel is kept when it falls inside the mask of at least
  ``n_seen - max(min_miss, floor(miss_frac * n_seen))`` of the frames that see it. Inside means
  its projected disc, radius ``sqrt(3)/2 * s * f / z + tol_px``, touches the mask, so thin
  parts survive a coarse grid. Nothing below the desk; grid centred, axes ``basis``.
- ``carve_min_inside`` (seed of the Gaussian fit): a voxel is kept when its centre projects
  inside at least ``min_inside`` masks; grid anchored at the box's lower corner, object axes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from pipeline.bop.camera import Camera
from pipeline.onboarding.geometry import Plane, project_points, project_points_xyz, transform_points


@dataclass
class VoxelHull:
    """Kept voxels of a regular grid of edge ``voxel_mm``, axes the rows of ``basis``.

    Voxel ``(i, j, k)`` has object-frame centre ``grid_min + (i, j, k) * voxel_mm @ basis``;
    with ``basis = [e1, e2, n]`` (the desk frame) the third axis points up.
    """

    centers: np.ndarray  # [N, 3] object frame, mm
    voxel_mm: float
    grid_min: np.ndarray  # [3] object-frame centre of voxel (0, 0, 0)
    basis: np.ndarray  # [3, 3] rows: the grid axes (orthonormal)
    occupied: np.ndarray  # bool [nx, ny, nz]
    _corners: np.ndarray | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def n(self) -> int:
        return len(self.centers)

    def _centers_of(self, idx: np.ndarray) -> np.ndarray:
        return self.grid_min + (idx * self.voxel_mm) @ self.basis

    def surface_mask(self) -> np.ndarray:
        """bool [nx, ny, nz]: the kept voxels with at least one empty 6-neighbour."""
        o = np.pad(self.occupied, 1)
        inner = o[1:-1, 1:-1, 1:-1]
        full = (o[:-2, 1:-1, 1:-1] & o[2:, 1:-1, 1:-1] & o[1:-1, :-2, 1:-1] & o[1:-1, 2:, 1:-1]
                & o[1:-1, 1:-1, :-2] & o[1:-1, 1:-1, 2:])
        return inner & ~full

    def surface(self) -> np.ndarray:
        """Centres [M, 3] of the surface voxels (``surface_mask``), from their grid indices."""
        return self._centers_of(np.argwhere(self.surface_mask()))

    def corners(self) -> np.ndarray:
        """[8 M, 3]: the 8 corners of each of the M surface voxels, corner-major (corner ``c`` of
        voxel ``j`` at row ``c M + j``, so min / max over corners runs across rows); computed once a
        hull.
        """
        if self._corners is None:
            offs = (np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1], indexing="ij"))
                    .reshape(3, -1).T * self.voxel_mm / 2) @ self.basis
            self._corners = (offs[:, None, :] + self.surface()[None]).reshape(-1, 3)
        return self._corners

    def surface_centers(self) -> np.ndarray:
        """The same voxels as ``surface``, picked from ``centers`` (the grid's own values)."""
        return self.centers[self.surface_mask()[self.occupied]]

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds (lo [3], hi [3]) of the kept voxels' outer faces, in grid-axis coordinates."""
        c = self.centers @ self.basis.T
        return c.min(0) - self.voxel_mm / 2, c.max(0) + self.voxel_mm / 2

    def extruded(self) -> VoxelHull:
        """Every voxel below a kept one (along the third axis) kept too: the hull "standing"
        on the bottom of its grid (with the desk basis: the object resting on the desk)."""
        occ = np.flip(np.logical_or.accumulate(np.flip(self.occupied, 2), axis=2), 2)
        return VoxelHull(self._centers_of(np.argwhere(occ)), self.voxel_mm, self.grid_min,
                         self.basis, occ)


def grid_centers(lo: np.ndarray, hi: np.ndarray, n_max: int, basis: np.ndarray | None = None,
                 anchor: str = "centre") -> tuple[np.ndarray, float, np.ndarray]:
    """Cubic voxels over the box [lo, hi] (grid-axis coordinates), ``n_max`` on its longest side.

    ``anchor="centre"``: the grid centred on the box; ``"corner"``: voxel (0, 0, 0) at the
    box's lower corner, centres ``lo + (i + 1/2) s`` (the box's far side may be cut short).
    ``basis`` [3, 3] (rows: the grid axes in the object frame; None: the object frame's own,
    no rotation applied).

    Returns object-frame centres [nx, ny, nz, 3], the voxel edge (mm) and the centre of voxel
    (0, 0, 0) in the object frame.
    """
    size = np.maximum(hi - lo, 1e-6)
    s = float(size.max() / n_max)
    shape = [int(max(1, np.ceil(v / s))) for v in size]
    if anchor == "corner":
        axes = [lo[i] + (np.arange(shape[i]) + 0.5) * s for i in range(3)]
        G = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
        g0 = G[0, 0, 0].copy()
    elif anchor == "centre":
        mid = (lo + hi) / 2
        g0 = mid - (np.array(shape) - 1) / 2 * s  # grid-axis coordinates
        ii = np.stack(np.meshgrid(*[np.arange(k) for k in shape], indexing="ij"), -1)
        G = g0 + ii * s
    else:
        raise ValueError(f"grid anchor must be 'centre' or 'corner', got {anchor!r}")
    if basis is None:
        return G, s, g0
    return G @ basis, s, g0 @ basis


def mask_distances(masks: list[np.ndarray]) -> list[np.ndarray]:
    """Per mask, float32 [H, W] Euclidean distance (px) to the nearest mask pixel (0 inside)."""
    out = []
    for m in masks:
        if not m.any():
            out.append(np.full(m.shape, np.float32(1e9)))
            continue
        out.append(cv2.distanceTransform((~m).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE))
    return out


def carve_votes(pts: np.ndarray, voxel_mm: float, dists: list[np.ndarray], cams: list[Camera],
                R: np.ndarray, t_mm: np.ndarray, tol_px: float,
                valid: list[np.ndarray] | None = None, footprint: bool = True
                ) -> tuple[np.ndarray, np.ndarray]:
    """Per voxel centre [N, 3]: (n_seen [N], n_inside [N]) over the frames (vectorised).

    Inside: the centre's pixel is within ``r`` of the mask (``dists``: ``mask_distances``),
    ``r`` = the voxel's projected footprint + ``tol_px``; ``footprint=False``: ``r = tol_px``
    (0: the centre's pixel itself is a mask pixel). With ``valid`` (per frame bool [H, W]),
    ``n_seen`` counts the frames where the centre lands on a valid pixel;
    ``carve_votes.n_image`` (set on return) the frames where it lands inside the image at all.
    """
    seen = np.zeros(len(pts), np.int32)
    ins = np.zeros(len(pts), np.int32)
    n_img = np.zeros(len(pts), np.int32)
    for i, (d, cam) in enumerate(zip(dists, cams, strict=True)):
        ok, ok_in = _frame_votes(pts, voxel_mm, d, cam, R[i], t_mm[i], tol_px,
                                 None if valid is None else valid[i], footprint, n_img)
        seen += ok
        ins += ok_in
    carve_votes.n_image = n_img
    return seen, ins


def _frame_votes(pts: np.ndarray, voxel_mm: float, d: np.ndarray, cam: Camera, R: np.ndarray,
                 t_mm: np.ndarray, tol_px: float, valid: np.ndarray | None, footprint: bool,
                 n_img: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One frame's ``carve_votes``: seen [N] and inside [N] bool (``n_img`` += in the image)."""
    u, v, ok, z = project_points_xyz(cam, R, t_mm, pts)
    ui = np.clip(np.rint(u).astype(np.int64), 0, cam.width - 1)
    vi = np.clip(np.rint(v).astype(np.int64), 0, cam.height - 1)
    pix = vi * cam.width + ui  # one gather a map instead of a 2-D fancy index
    n_img += ok
    if valid is not None:
        ok &= valid.reshape(-1)[pix]
    if footprint:
        f = 0.5 * (cam.fx + cam.fy)
        r = np.sqrt(3.0) / 2 * voxel_mm * f / np.maximum(z, 1e-6) + tol_px
    else:
        r = tol_px
    return ok, ok & (d.reshape(-1)[pix] <= r)


def carve_keep(pts: np.ndarray, voxel_mm: float, dists: list[np.ndarray], cams: list[Camera],
               R: np.ndarray, t_mm: np.ndarray, tol_px: float, valid: list[np.ndarray] | None,
               min_seen: int, miss_frac: float, min_miss: int, min_seen_frac: float = 0.0
               ) -> np.ndarray:
    """bool [N]: ``keep_rule`` of ``carve_votes`` (same arguments), the same voxels, faster.

    The later frames skip a voxel whose misses exceed
    ``max(min_miss, floor(miss_frac * (seen + left)))``.
    """
    V, N = len(dists), len(pts)
    alive, live_pts = np.arange(N), pts  # the voxels still voted on, and their centres
    seen = np.zeros(N, np.int32)
    ins = np.zeros(N, np.int32)
    n_img = np.zeros(N, np.int32)
    for i, (d, cam) in enumerate(zip(dists, cams, strict=True)):
        ok, ok_in = _frame_votes(live_pts, voxel_mm, d, cam, R[i], t_mm[i], tol_px,
                                 None if valid is None else valid[i], True, n_img)
        seen += ok
        ins += ok_in
        left = V - 1 - i
        lost = seen - ins > np.maximum(min_miss, np.floor(miss_frac * (seen + left)))
        if not len(lost):  # every voxel lost: nothing left to vote on
            break
        if lost.mean() > 0.1:  # (a pass over the survivors costs less than the lost ones')
            live = ~lost
            alive, seen, ins, n_img = alive[live], seen[live], ins[live], n_img[live]
            live_pts = live_pts[live]
    keep = np.zeros(N, bool)
    keep[alive] = keep_rule(seen, ins, min_seen, miss_frac, min_miss, n_img, min_seen_frac)
    return keep


def keep_rule(seen: np.ndarray, ins: np.ndarray, min_seen: int, miss_frac: float,
              min_miss: int, n_image: np.ndarray | None = None, min_seen_frac: float = 0.0
              ) -> np.ndarray:
    """bool [N]: seen by >= max(min_seen, min_seen_frac * n_image) frames and outside at most
    ``max(min_miss, floor(miss_frac * seen))`` of their masks."""
    allowed = np.maximum(min_miss, np.floor(miss_frac * seen)).astype(np.int32)
    need = np.full(len(seen), float(min_seen))
    if n_image is not None:
        need = np.maximum(need, min_seen_frac * n_image)
    return (seen >= need) & (seen - ins <= allowed)


def carve_reference(pts: np.ndarray, voxel_mm: float, masks: list[np.ndarray],
                    cams: list[Camera], R: np.ndarray, t_mm: np.ndarray, tol_px: float
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Slow reference of ``carve_votes``: per voxel and frame, brute-force distance to the mask."""
    seen = np.zeros(len(pts), np.int32)
    ins = np.zeros(len(pts), np.int32)
    for i, (m, cam) in enumerate(zip(masks, cams, strict=True)):
        mv, mu = np.nonzero(m)
        f = 0.5 * (cam.fx + cam.fy)
        for j, p in enumerate(pts):
            uv, ok, z = project_points(cam, R[i], t_mm[i], p[None])
            if not ok[0]:
                continue
            u, v = int(np.clip(np.rint(uv[0, 0]), 0, cam.width - 1)), int(
                np.clip(np.rint(uv[0, 1]), 0, cam.height - 1))
            seen[j] += 1
            r = np.sqrt(3.0) / 2 * voxel_mm * f / max(z[0], 1e-6) + tol_px
            if len(mu) and np.sqrt(((mu - u) ** 2 + (mv - v) ** 2).min()) <= r:
                ins[j] += 1
    return seen, ins


def carve(lo: np.ndarray, hi: np.ndarray, n_max: int, masks: list[np.ndarray],
          cams: list[Camera], R: np.ndarray, t_mm: np.ndarray, plane: Plane | None, cfg,
          valid: list[np.ndarray] | None = None, basis: np.ndarray | None = None
          ) -> VoxelHull:
    """Carve a grid over [lo, hi] (grid-axis coordinates; ``n_max`` voxels on its longest side).

    masks: V bool [H, W] in the cameras ``cams``; plane: the desk (voxels with
    ``n . x < h - below_tol * s`` go); cfg: ``onboard_masks.hull``; basis: [3, 3] grid axes as
    rows (default identity).
    """
    basis = np.eye(3) if basis is None else np.asarray(basis, float)
    G, s, g0 = grid_centers(np.asarray(lo, float), np.asarray(hi, float), n_max, basis)
    shape = G.shape[:3]
    pts = G.reshape(-1, 3)
    pre = np.ones(len(pts), bool)
    if plane is not None:
        pre = pts @ plane.n >= plane.h - cfg.below_tol * s
    keep = np.zeros(len(pts), bool)
    keep[np.flatnonzero(pre)] = carve_keep(pts[pre], s, mask_distances(masks), cams, R, t_mm,
                                           cfg.tol_px, valid, int(cfg.min_seen), cfg.miss_frac,
                                           int(cfg.min_miss), float(cfg.min_seen_frac))
    occ = keep.reshape(shape)
    if cfg.min_component_frac > 0 and occ.any():
        occ = largest_components(occ, float(cfg.min_component_frac))
    return VoxelHull(pts[occ.reshape(-1)], s, g0, basis, occ)


def carve_min_inside(lo: np.ndarray, hi: np.ndarray, n_max: int, masks: list[np.ndarray],
                     cams: list[Camera], R: np.ndarray, t_mm: np.ndarray, min_inside: int
                     ) -> VoxelHull:
    """The plain visual hull over [lo, hi] (object frame, corner-anchored, ``n_max`` voxels on the
    longest side): voxels whose centre projects into at least ``min_inside`` of the V masks.

    masks: bool [H, W] in ``cams``; ``R`` [V, 3, 3], ``t_mm`` [V, 3]. A frame the centre projects
    outside of counts as a miss.
    """
    G, s, g0 = grid_centers(np.asarray(lo, float), np.asarray(hi, float), n_max, None, "corner")
    pts = G.reshape(-1, 3)
    _, ins = carve_votes(pts, s, mask_distances(masks), cams, R, t_mm, 0.0, footprint=False)
    keep = ins >= min_inside
    return VoxelHull(pts[keep], s, g0, np.eye(3), keep.reshape(G.shape[:3]))


def largest_components(occ: np.ndarray, min_frac: float) -> np.ndarray:
    """bool [nx, ny, nz]: the 26-connected components of ``occ`` with at least ``min_frac``
    of the largest one's voxels (the object is one blob; carving leaves stray islands)."""
    from scipy import ndimage

    lab, n = ndimage.label(occ, structure=np.ones((3, 3, 3), bool))
    if n <= 1:
        return occ
    sizes = np.bincount(lab.reshape(-1))[1:]
    keep = np.flatnonzero(sizes >= min_frac * sizes.max()) + 1
    return np.isin(lab, keep)


def silhouette(hull: VoxelHull, cam: Camera, R: np.ndarray, t_mm: np.ndarray) -> np.ndarray:
    """bool [H, W]: pixels covered by the projected hull (fast).

    Each surface voxel covers the bounding box of its 8 projected corners (a slight
    over-estimate of the projected cube); the boxes are rasterised at once with a summed-area
    table: +1 / -1 at the box corners, then a 2-D cumulative sum.
    """
    H, W = cam.height, cam.width
    corners = hull.corners()
    if len(corners) == 0:
        return np.zeros((H, W), bool)
    xc, yc, zc = transform_points(R, t_mm, corners)
    u, v, ok = cam.project_xyz(xc, yc, zc)
    if cam.model == "pinhole":
        ok &= zc > 1e-6
    u, v = u.reshape(8, -1), v.reshape(8, -1)
    ok = ok.reshape(8, -1).all(0)
    u0 = np.floor(u.min(0) + 0.5)
    u1 = np.floor(u.max(0) + 0.5)
    v0 = np.floor(v.min(0) + 0.5)
    v1 = np.floor(v.max(0) + 0.5)
    ok &= (u1 >= 0) & (u0 <= W - 1) & (v1 >= 0) & (v0 <= H - 1)
    u0, u1 = np.clip(u0[ok], 0, W - 1).astype(np.int64), np.clip(u1[ok], 0, W - 1).astype(np.int64)
    v0, v1 = np.clip(v0[ok], 0, H - 1).astype(np.int64), np.clip(v1[ok], 0, H - 1).astype(np.int64)
    # the +1 / -1 corner marks in one bincount (np.add.at is several times slower)
    W1 = W + 1
    idx = np.concatenate([v0 * W1 + u0, v0 * W1 + u1 + 1, (v1 + 1) * W1 + u0,
                          (v1 + 1) * W1 + u1 + 1])
    sign = np.repeat(np.array([1, -1, -1, 1], np.int64), len(u0))
    acc = np.bincount(idx, weights=sign, minlength=(H + 1) * W1).astype(np.int64)
    return np.cumsum(np.cumsum(acc.reshape(H + 1, W1), 0), 1)[:H, :W] > 0


def silhouette_reference(hull: VoxelHull, cam: Camera, R: np.ndarray, t_mm: np.ndarray
                         ) -> np.ndarray:
    """Slow reference of ``silhouette``: every surface voxel's corner box filled one by one."""
    H, W = cam.height, cam.width
    out = np.zeros((H, W), bool)
    offs = (np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1], indexing="ij")).reshape(3, -1).T
            * hull.voxel_mm / 2) @ hull.basis
    for c in hull.surface():
        Xc = (c[None] + offs) @ R.T + t_mm
        uv, ok = cam.project(Xc)
        if cam.model == "pinhole":
            ok &= Xc[:, 2] > 1e-6
        if not ok.all():
            continue
        u0, u1 = np.floor(uv[:, 0].min() + 0.5), np.floor(uv[:, 0].max() + 0.5)
        v0, v1 = np.floor(uv[:, 1].min() + 0.5), np.floor(uv[:, 1].max() + 0.5)
        if u1 < 0 or v1 < 0 or u0 > W - 1 or v0 > H - 1:
            continue
        u0, u1 = int(max(u0, 0)), int(min(u1, W - 1))
        v0, v1 = int(max(v0, 0)), int(min(v1, H - 1))
        out[v0:v1 + 1, u0:u1 + 1] = True
    return out
