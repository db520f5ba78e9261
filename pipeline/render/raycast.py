"""Exact per-pixel rendering of textured triangle meshes by ray casting (any camera model).

Every pixel's ray comes from the camera itself (``Camera.pixel_rays`` / ``Fisheye624``), so a
pinhole, an equidistant or a distorted FISHEYE624 image is rendered exactly: no rasterisation
approximation, no undistortion step. Rays are intersected with Intel Embree (``embreex``):
one BVH per mesh, built once in the model frame and reused for every pose (the rays are moved
into the model frame instead of the mesh into the camera frame), and each mesh only gets the
rays of the cone around its bounding sphere. Embree's float32 hits agree with the float64
reference up to rays grazing an edge.

Shading (Lambert + ambient, two-sided), per pixel with ray ``d`` hitting mesh point ``p``:

    c = albedo(p) * (ambient + diffuse * max(0, n(p) . l)),   n flipped so that n . d < 0

with ``albedo`` the bilinearly sampled base-colour texture (or interpolated vertex colours),
``n`` the interpolated vertex normal and ``l`` the unit direction towards a directional light,
camera frame. Depth is the z coordinate (BOP convention), not the ray length.

``render_meshes_reference`` is the slow pure-NumPy oracle (Moeller-Trumbore against every
triangle) the tests compare against.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from pipeline.bop.camera import Camera, Fisheye624
from pipeline.render.mesh import TexturedMesh

AnyCamera = Camera | Fisheye624


def embree_scene(mesh: TexturedMesh):
    """Embree scene of ``mesh`` in the model frame, re-centred at the bounding-sphere centre
    for float32 precision (built once per mesh, kept in its cache, reused for every pose)."""
    if "embree" not in mesh._cache:
        from embreex import rtcore_scene
        from embreex.mesh_construction import TriangleMesh

        c, _ = mesh.bounding_sphere
        scene = rtcore_scene.EmbreeScene()
        TriangleMesh(scene=scene, vertices=(mesh.vertices - c).astype(np.float32),
                     indices=mesh.faces.astype(np.int32))
        mesh._cache["embree"] = scene
    return mesh._cache["embree"]


# ---- rays ---------------------------------------------------------------------------------
_RAY_CACHE: OrderedDict[Any, np.ndarray] = OrderedDict()
_RAY_CACHE_SIZE = 8


def camera_rays(camera: AnyCamera) -> np.ndarray:
    """Unit rays of every pixel centre, [H*W, 3] float64 row-major (cached per camera)."""
    key = camera
    if key in _RAY_CACHE:
        _RAY_CACHE.move_to_end(key)
        return _RAY_CACHE[key]
    rays = np.ascontiguousarray(camera.pixel_rays().reshape(-1, 3))
    rays.setflags(write=False)
    _RAY_CACHE[key] = rays
    while len(_RAY_CACHE) > _RAY_CACHE_SIZE:
        _RAY_CACHE.popitem(last=False)
    return rays


def region_rays(camera: AnyCamera, box: tuple[int, int, int, int],
                roundtrip_px: float = 1e-3) -> tuple[np.ndarray, np.ndarray]:
    """Rays of the pixels of ``box = (x0, y0, x1, y1)`` (exclusive ends) of ``camera``.

    Pixels whose ray does not project back onto them (beyond a fisheye's field of view, where
    the model is not invertible) get a zero ray and valid False.
    Returns rays [h*w, 3] and valid [h*w].
    """
    x0, y0, x1, y1 = box
    v, u = np.mgrid[y0:y1, x0:x1].astype(np.float64)
    uv = np.stack([u.ravel(), v.ravel()], 1)
    with np.errstate(all="ignore"):
        rays = camera.unproject(uv)
        back, ok = camera.project(rays)
    valid = ok & np.all(np.isfinite(rays), 1) & (np.abs(back - uv).max(1) < roundtrip_px)
    rays[~valid] = 0.0
    return rays, valid


@dataclass
class RayHits:
    """Nearest hits of a set of rays against one posed mesh."""

    ray_idx: np.ndarray  # [K] int64, index into the rays that were cast
    face_idx: np.ndarray  # [K] int64
    dist_mm: np.ndarray  # [K] float64, distance along the (unit) ray
    bary: np.ndarray  # [K, 3] barycentric coordinates of the hit in its face

    def subset(self, keep: np.ndarray) -> RayHits:
        return RayHits(self.ray_idx[keep], self.face_idx[keep], self.dist_mm[keep],
                       self.bary[keep])


def cast_mesh(mesh: TexturedMesh, R: np.ndarray, t_mm: np.ndarray, rays: np.ndarray,
              candidates: np.ndarray | None = None) -> RayHits:
    """Intersect camera rays (origin at the camera centre) with ``mesh`` posed by (R, t).

    In the model frame the camera centre is ``o = -R^T t`` and a ray ``d`` becomes ``R^T d``;
    distances along unit rays are preserved by the rotation. Embree returns the nearest hit's
    face, distance and barycentrics (u, v): p = (1 - u - v) a + u b + v c.

    Args:
        rays: [N, 3] unit rays, camera frame.
        candidates: optional [N] bool; only these rays are cast.
    """
    R = np.asarray(R, dtype=np.float64).reshape(3, 3)
    t = np.asarray(t_mm, dtype=np.float64).reshape(3)
    idx = np.arange(len(rays)) if candidates is None else np.flatnonzero(candidates)
    if len(idx) == 0:
        return RayHits(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0),
                       np.zeros((0, 3)))
    c, _ = mesh.bounding_sphere
    o = -R.T @ t - c
    d_m = (rays[idx] @ R).astype(np.float32)  # = (R^T d^T)^T
    origins = np.ascontiguousarray(np.broadcast_to(o.astype(np.float32), d_m.shape))
    res = embree_scene(mesh).run(origins, np.ascontiguousarray(d_m), output=1)
    hit = res["geomID"] >= 0
    u, v = res["u"][hit].astype(np.float64), res["v"][hit].astype(np.float64)
    bary = np.stack([1.0 - u - v, u, v], axis=1)
    return RayHits(idx[hit], res["primID"][hit].astype(np.int64),
                   res["tfar"][hit].astype(np.float64), bary)


def sphere_cone_candidates(mesh: TexturedMesh, R: np.ndarray, t_mm: np.ndarray,
                           rays: np.ndarray) -> np.ndarray:
    """[N] bool: rays inside the cone around the posed mesh's bounding sphere (exact cull)."""
    c_m, r = mesh.bounding_sphere
    c = np.asarray(R, dtype=np.float64) @ c_m + np.asarray(t_mm, dtype=np.float64).reshape(3)
    dist = float(np.linalg.norm(c))
    if dist <= r * 1.0001:
        return np.ones(len(rays), dtype=bool)
    cos_lim = np.sqrt(max(0.0, 1.0 - (r / dist) ** 2))
    return rays @ (c / dist) >= cos_lim - 1e-9


@dataclass
class MeshRender:
    """Output of ``render_meshes``."""

    rgb: np.ndarray  # [H, W, 3] uint8
    depth: np.ndarray  # [H, W] float32, z in mm, 0 = no surface
    instance: np.ndarray  # [H, W] int32, index into items, -1 = background
    amodal: list[np.ndarray] | None = None  # per item bool [H, W]: the item alone (if asked)


DEFAULT_LIGHT: dict[str, Any] = {"direction": (0.0, 0.0, -1.0), "ambient": 0.35, "diffuse": 0.65}


def _shade(mesh: TexturedMesh, R: np.ndarray, hits: RayHits, rays: np.ndarray,
           light: dict[str, Any]) -> np.ndarray:
    """Lambert + ambient colours [K, 3] float32 in [0, 1] of the given hits."""
    bary = np.clip(hits.bary, 0.0, 1.0)
    alb = mesh.albedo(hits.face_idx, bary)
    vn = mesh.vertex_normals[mesh.faces[hits.face_idx]].astype(np.float32)  # [K, 3, 3]
    b32 = bary.astype(np.float32)
    n_m = vn[:, 0] * b32[:, :1] + vn[:, 1] * b32[:, 1:2] + vn[:, 2] * b32[:, 2:]
    n_c = n_m @ np.asarray(R, dtype=np.float32).T
    d = rays[hits.ray_idx].astype(np.float32)
    ldir = np.asarray(light.get("direction", DEFAULT_LIGHT["direction"]), dtype=np.float32)
    ldir = ldir / np.linalg.norm(ldir)
    # two-sided: n . l with n turned towards the camera (n . d < 0); |n| normalised after
    nd = np.einsum("nc,nc->n", n_c, d)
    nl = n_c @ ldir
    nl = np.where(nd > 0, -nl, nl) / np.maximum(np.linalg.norm(n_c, axis=1), 1e-12)
    lam = np.clip(nl, 0.0, None)
    inten = np.float32(light.get("ambient", 0.35)) + np.float32(light.get("diffuse", 0.65)) * lam
    col = alb * inten[:, None]
    tint = light.get("color")
    if tint is not None:
        col = col * np.asarray(tint, dtype=np.float32).reshape(1, 3)
    return col


def render_meshes(
    items: Sequence[tuple[TexturedMesh, np.ndarray, np.ndarray]],
    camera: AnyCamera,
    light: dict[str, Any] | None = None,
    background: Sequence[int] | np.ndarray = (0, 0, 0),
    return_amodal: bool = False,
) -> MeshRender:
    """Render posed meshes with one camera, exactly per pixel.

    Args:
        items: (mesh, R [3, 3], t_mm [3]) model-to-camera poses.
        camera: any ``Camera`` or a raw ``Fisheye624``.
        light: ``{"direction": [3] towards the light (camera frame), "ambient", "diffuse",
            "color": optional [3] tint}``; default a head light.
        background: RGB of pixels hitting nothing, or an [H, W, 3] uint8 image.
        return_amodal: also return each item's silhouette as if alone (BOP ``mask/``).
    """
    light = DEFAULT_LIGHT if light is None else light
    rays = camera_rays(camera)
    n = len(rays)
    best = np.full(n, np.inf)
    owner = np.full(n, -1, dtype=np.int32)
    all_hits: list[RayHits] = []
    amodal = [] if return_amodal else None
    for k, (mesh, R, t) in enumerate(items):
        hits = cast_mesh(mesh, R, t, rays, sphere_cone_candidates(mesh, R, t, rays))
        all_hits.append(hits)
        if amodal is not None:
            m = np.zeros(n, dtype=bool)
            m[hits.ray_idx] = True
            amodal.append(m.reshape(camera.height, camera.width))
        closer = hits.dist_mm < best[hits.ray_idx]
        best[hits.ray_idx[closer]] = hits.dist_mm[closer]
        owner[hits.ray_idx[closer]] = k
    depth = np.where(owner >= 0, best * rays[:, 2], 0.0).astype(np.float32)
    bg = np.asarray(background, dtype=np.uint8)
    if bg.ndim == 3:
        rgb = bg.reshape(n, 3).astype(np.float32) / 255.0
    else:
        rgb = np.tile(bg.reshape(1, 3).astype(np.float32) / 255.0, (n, 1))
    for k, (mesh, R, _t) in enumerate(items):
        h = all_hits[k]
        win = owner[h.ray_idx] == k
        if not np.any(win):
            continue
        sub = h.subset(win)
        rgb[sub.ray_idx] = _shade(mesh, R, sub, rays, light)
    out = np.clip(np.round(rgb * 255.0), 0, 255).astype(np.uint8)
    return MeshRender(out.reshape(camera.height, camera.width, 3),
                      depth.reshape(camera.height, camera.width),
                      owner.reshape(camera.height, camera.width), amodal)


def render_silhouette(mesh: TexturedMesh, R: np.ndarray, t_mm: np.ndarray, camera: AnyCamera,
                      box: tuple[int, int, int, int] | None = None) -> np.ndarray:
    """bool [y1 - y0, x1 - x0]: pixels of ``box`` (default the whole image) whose ray hits the
    posed mesh. Only that box's rays are computed (for big enlarged canvases)."""
    box = (0, 0, camera.width, camera.height) if box is None else box
    x0, y0, x1, y1 = box
    out = np.zeros((max(0, y1 - y0), max(0, x1 - x0)), dtype=bool)
    if out.size == 0:
        return out
    rays, valid = region_rays(camera, box)
    hits = cast_mesh(mesh, R, t_mm, rays, valid & sphere_cone_candidates(mesh, R, t_mm, rays))
    out.reshape(-1)[hits.ray_idx] = True
    return out


def projected_box(mesh: TexturedMesh, R: np.ndarray, t_mm: np.ndarray, camera: AnyCamera,
                  pad_px: int = 2) -> tuple[int, int, int, int] | None:
    """Integer box (x0, y0, x1, y1) around the projected mesh (vertices; for fisheye cameras
    also points along long edges, which bow outwards), padded, clipped to the image; None when
    a vertex is behind a pinhole camera (the box would be unbounded)."""
    pinhole = isinstance(camera, Camera) and camera.model == "pinhole"
    src = mesh.vertices if pinhole else mesh.outline_points()
    pts = src @ np.asarray(R, dtype=np.float64).T + np.asarray(t_mm).reshape(1, 3)
    if pinhole and np.any(pts[:, 2] <= 1e-6):
        return None
    uv, ok = camera.project(pts)
    if not np.all(ok) or not np.all(np.isfinite(uv)):
        return None
    x0 = int(np.floor(uv[:, 0].min())) - pad_px
    y0 = int(np.floor(uv[:, 1].min())) - pad_px
    x1 = int(np.ceil(uv[:, 0].max())) + pad_px + 1
    y1 = int(np.ceil(uv[:, 1].max())) + pad_px + 1
    x0, y0 = max(0, x0), max(0, y0)
    x1, y1 = min(camera.width, x1), min(camera.height, y1)
    if x1 <= x0 or y1 <= y0:
        return (0, 0, 0, 0)
    return (x0, y0, x1, y1)


# ---- slow reference ------------------------------------------------------------------------
def intersect_reference(origin: np.ndarray, dirs: np.ndarray, tris: np.ndarray,
                        eps: float = 1e-12) -> tuple[np.ndarray, np.ndarray]:
    """Moeller-Trumbore nearest hit of rays against every triangle (pure NumPy, slow).

    Args:
        origin: [3] common ray origin. dirs: [N, 3] unit directions. tris: [F, 3, 3].
    Returns:
        dist [N] (inf where no hit) and face [N] (-1 where no hit).
    """
    e1, e2 = tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]  # [F, 3]
    dist = np.full(len(dirs), np.inf)
    face = np.full(len(dirs), -1, dtype=np.int64)
    for s in range(0, len(dirs), 256):
        d = dirs[s : s + 256][:, None, :]  # [n, 1, 3]
        p = np.cross(d, e2[None])  # [n, F, 3]
        det = np.einsum("fc,nfc->nf", e1, p)
        ok = np.abs(det) > eps
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        tv = origin[None, :] - tris[:, 0]  # [F, 3]
        u = np.einsum("fc,nfc->nf", tv, p) * inv
        q = np.cross(tv, e1)  # [F, 3]
        v = np.einsum("nc,fc->nf", d[:, 0], q) * inv
        tt = np.einsum("fc,fc->f", e2, q)[None] * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (tt > 0)
        tt = np.where(hit, tt, np.inf)
        j = np.argmin(tt, axis=1)
        dist[s : s + 256] = tt[np.arange(len(j)), j]
        face[s : s + 256] = np.where(np.isfinite(dist[s : s + 256]), j, -1)
    return dist, face


def render_meshes_reference(items: Sequence[tuple[TexturedMesh, np.ndarray, np.ndarray]],
                            camera: AnyCamera) -> tuple[np.ndarray, np.ndarray]:
    """Oracle for ``render_meshes``: (depth float64 [H, W] mm, instance int32 [H, W])."""
    rays = camera.pixel_rays().reshape(-1, 3)
    best = np.full(len(rays), np.inf)
    owner = np.full(len(rays), -1, dtype=np.int32)
    for k, (mesh, R, t) in enumerate(items):
        tris = mesh.vertices[mesh.faces] @ np.asarray(R).T + np.asarray(t).reshape(1, 1, 3)
        dist, _ = intersect_reference(np.zeros(3), rays, tris)
        closer = dist < best
        best[closer], owner[closer] = dist[closer], k
    depth = np.where(owner >= 0, best * rays[:, 2], 0.0)
    return depth.reshape(camera.height, camera.width), owner.reshape(camera.height, camera.width)

