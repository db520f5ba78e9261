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
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pipeline.bop.camera import Camera, Fisheye624
from pipeline.utils.files import FileFormatError, atomic_write, safe_join
from pipeline.utils.inputs import note_input, note_missing

AnyCamera = Camera | Fisheye624
GLTF_TO_MM = 1000.0  # glTF scenes are in metres (glTF 2.0 spec); BOP models in millimetres


@dataclass(eq=False)
class TexturedMesh:
    """A triangle mesh in millimetres with a base colour from a texture or vertex colours."""

    vertices: np.ndarray  # [V, 3] float64, mm, model frame
    faces: np.ndarray  # [F, 3] int64
    uv: np.ndarray | None = None  # [V, 2] float64 texture coords, origin bottom-left
    texture: np.ndarray | None = None  # [Ht, Wt, 3] uint8 RGB
    vertex_colors: np.ndarray | None = None  # [V, 3] uint8 RGB (used when no texture)
    name: str = ""
    texture_filter: str = "bilinear"  # or "nearest" (cheaper; large tiled planes)
    _cache: dict[str, Any] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self.vertices = np.ascontiguousarray(self.vertices, dtype=np.float64).reshape(-1, 3)
        self.faces = np.ascontiguousarray(self.faces, dtype=np.int64).reshape(-1, 3)
        if len(self.faces) == 0:
            raise ValueError(f"mesh {self.name!r} has no faces")
        if self.faces.min() < 0 or self.faces.max() >= len(self.vertices):
            raise ValueError(f"mesh {self.name!r}: face indices out of range")
        if self.uv is not None:
            self.uv = np.asarray(self.uv, dtype=np.float64).reshape(-1, 2)
            if self.texture is None or len(self.uv) != len(self.vertices):
                raise ValueError(f"mesh {self.name!r}: uv needs a texture and one uv per vertex")
            self.texture = np.ascontiguousarray(self.texture, dtype=np.uint8)[..., :3]
        if self.vertex_colors is not None:
            self.vertex_colors = np.asarray(self.vertex_colors, dtype=np.uint8)[:, :3]

    # ---- derived geometry (cached) -------------------------------------------------------
    @property
    def vertex_normals(self) -> np.ndarray:  # [V, 3] unit, area-weighted face normals
        if "vn" not in self._cache:
            tri = self.vertices[self.faces]
            fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # |fn| = 2 * area
            vn = np.zeros_like(self.vertices)
            for k in range(3):
                np.add.at(vn, self.faces[:, k], fn)
            n = np.linalg.norm(vn, axis=1, keepdims=True)
            self._cache["vn"] = vn / np.where(n > 0, n, 1.0)
        return self._cache["vn"]

    @property
    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        """(centre [3], radius) enclosing every vertex (bbox centre; not minimal)."""
        if "bs" not in self._cache:
            c = 0.5 * (self.vertices.min(0) + self.vertices.max(0))
            self._cache["bs"] = (c, float(np.linalg.norm(self.vertices - c, axis=1).max()))
        return self._cache["bs"]

    def outline_points(self, max_step_frac: float = 0.02) -> np.ndarray:
        """[P, 3] the vertices plus points along every edge longer than ``max_step_frac`` x the
        bounding radius, spaced at most that far apart (cached).

        Under a fisheye projection straight edges bow outwards; the image of a triangle is
        bounded by the images of its edges, so these points bound the projected silhouette up
        to a sub-pixel chord error (pinhole: the vertices alone are exact).
        """
        key = f"outline{max_step_frac}"
        if key not in self._cache:
            _, radius = self.bounding_sphere
            step = max_step_frac * max(radius, 1e-9)
            e = np.concatenate([self.faces[:, [0, 1]], self.faces[:, [1, 2]],
                                self.faces[:, [2, 0]]])
            e = np.unique(np.sort(e, axis=1), axis=0)
            a, b = self.vertices[e[:, 0]], self.vertices[e[:, 1]]
            n = np.ceil(np.linalg.norm(b - a, axis=1) / step).astype(np.int64)
            long_ = n > 1
            a, b, n = a[long_], b[long_], n[long_]
            rep = np.repeat(np.arange(len(n)), n - 1)
            k = np.arange(len(rep)) - np.repeat(np.cumsum(n - 1) - (n - 1), n - 1) + 1
            t = (k / n[rep])[:, None]
            pts = a[rep] * (1 - t) + b[rep] * t
            self._cache[key] = np.concatenate([self.vertices, pts], 0)
        return self._cache[key]

    def embree_scene(self):
        """Embree scene of this mesh in the model frame, re-centred at the bounding-sphere
        centre for float32 precision (built once, reused for every pose)."""
        if "embree" not in self._cache:
            from embreex import rtcore_scene
            from embreex.mesh_construction import TriangleMesh

            c, _ = self.bounding_sphere
            scene = rtcore_scene.EmbreeScene()
            TriangleMesh(scene=scene, vertices=(self.vertices - c).astype(np.float32),
                         indices=self.faces.astype(np.int32))
            self._cache["embree"] = scene
        return self._cache["embree"]

    def albedo(self, face_idx: np.ndarray, bary: np.ndarray) -> np.ndarray:
        """Base colour in [0, 1], float32 [N, 3], at barycentric coords bary [N, 3] of faces [N]."""
        f = self.faces[face_idx]  # [N, 3]
        if self.uv is not None:
            uv = np.einsum("nk,nkc->nc", bary, self.uv[f])
            return sample_texture(self.texture, uv, self.texture_filter)
        if self.vertex_colors is not None:
            c = np.einsum("nk,nkc->nc", bary, self.vertex_colors[f].astype(np.float64))
            return (c / 255.0).astype(np.float32)
        return np.full((len(face_idx), 3), 0.7, dtype=np.float32)

    def transformed(self, R: np.ndarray, t_mm: np.ndarray) -> TexturedMesh:
        """A copy with vertices R v + t (e.g. to re-centre a model)."""
        v = self.vertices @ np.asarray(R, dtype=np.float64).T + np.asarray(t_mm).reshape(1, 3)
        return TexturedMesh(v, self.faces, self.uv, self.texture, self.vertex_colors, self.name)

    # ---- file output -------------------------------------------------------------------
    def save_ply(self, path: str | Path) -> Path:
        """Write a BOP-style binary PLY (mm): x y z nx ny nz and either ``texture_u texture_v``
        with a ``TextureFile`` comment (texture PNG written beside it) or ``red green blue``."""
        from pipeline.bop.io import write_image

        path = Path(path)
        n = self.vertex_normals.astype(np.float32)
        cols = [("x", "f4"), ("y", "f4"), ("z", "f4"), ("nx", "f4"), ("ny", "f4"), ("nz", "f4")]
        header = ["ply", "format binary_little_endian 1.0"]
        if self.uv is not None:
            tex_name = path.stem + ".png"
            header.append(f"comment TextureFile {tex_name}")
            write_image(path.parent / tex_name, self.texture)
            cols += [("texture_u", "f4"), ("texture_v", "f4")]
        elif self.vertex_colors is not None:
            cols += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
        header.append(f"element vertex {len(self.vertices)}")
        names = {"f4": "float", "u1": "uchar"}
        header += [f"property {names[t]} {c}" for c, t in cols]
        header += [f"element face {len(self.faces)}", "property list uchar int vertex_indices",
                   "end_header"]
        vert = np.zeros(len(self.vertices), dtype=[(c, "<" + t) for c, t in cols])
        for i, c in enumerate("xyz"):
            vert[c] = self.vertices[:, i]
            vert["n" + c] = n[:, i]
        if self.uv is not None:
            vert["texture_u"], vert["texture_v"] = self.uv[:, 0], self.uv[:, 1]
        elif self.vertex_colors is not None:
            for i, c in enumerate(("red", "green", "blue")):
                vert[c] = self.vertex_colors[:, i]
        face = np.zeros(len(self.faces), dtype=[("n", "u1"), ("v", "<i4", (3,))])
        face["n"], face["v"] = 3, self.faces
        data = ("\n".join(header) + "\n").encode("ascii") + vert.tobytes() + face.tobytes()
        return atomic_write(path, lambda tmp: tmp.write_bytes(data))


def sample_texture(texture: np.ndarray, uv: np.ndarray, filter: str = "bilinear") -> np.ndarray:
    """Texture lookup with wrap-around (bilinear, or nearest texel).

    Args:
        texture: [Ht, Wt, 3] uint8.
        uv: [N, 2] texture coordinates, u right, v up (origin at the bottom-left corner).
    Returns:
        [N, 3] float32 colours in [0, 1]. Texel (i, j) has its centre at
        u = (j + 0.5) / Wt, v = 1 - (i + 0.5) / Ht.
    """
    h, w = texture.shape[:2]
    x = np.mod(uv[:, 0], 1.0) * w - 0.5
    y = np.mod(1.0 - uv[:, 1], 1.0) * h - 0.5
    if filter == "nearest":
        xi = np.mod(np.round(x).astype(np.int64), w)
        yi = np.mod(np.round(y).astype(np.int64), h)
        return texture[yi, xi].astype(np.float32) * np.float32(1 / 255.0)
    x0, y0 = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    fx = (x - x0).astype(np.float32)[:, None]
    fy = (y - y0).astype(np.float32)[:, None]
    x0m, x1m = np.mod(x0, w), np.mod(x0 + 1, w)
    y0m, y1m = np.mod(y0, h), np.mod(y0 + 1, h)
    t = texture  # gather uint8 texels first: converting a 2048^2 atlas per call is slow

    def g(yy: np.ndarray, xx: np.ndarray) -> np.ndarray:
        return t[yy, xx].astype(np.float32)

    c = ((g(y0m, x0m) * (1 - fx) + g(y0m, x1m) * fx) * (1 - fy)
         + (g(y1m, x0m) * (1 - fx) + g(y1m, x1m) * fx) * fy)
    return c * np.float32(1 / 255.0)


# ---- loading ----------------------------------------------------------------------------
def _from_trimesh(geom, name: str) -> TexturedMesh:
    """Convert one trimesh.Trimesh (texture or colour visuals) to a TexturedMesh."""
    vis = geom.visual
    v, f = np.asarray(geom.vertices), np.asarray(geom.faces)
    if getattr(vis, "kind", None) == "texture" and getattr(vis, "uv", None) is not None:
        mat = vis.material
        img = getattr(mat, "baseColorTexture", None) or getattr(mat, "image", None)
        # glTF PBR: colour = baseColorFactor * texture. A SimpleMaterial's `diffuse` is a
        # trimesh default (not from the file) when a texture is present: ignored then.
        factor = getattr(mat, "baseColorFactor", None)
        if factor is None and img is None:
            factor = getattr(mat, "diffuse", None)
        fac = (np.ones(3) if factor is None
               else np.asarray(factor, dtype=np.float64).reshape(-1)[:3] / 255.0)
        if img is not None:
            tex = np.asarray(img.convert("RGB"), dtype=np.float64) * fac
            return TexturedMesh(v, f, np.asarray(vis.uv), np.clip(tex, 0, 255).astype(np.uint8),
                                name=name)
        col = np.clip(np.round(fac * 255), 0, 255).astype(np.uint8)
        return TexturedMesh(v, f, vertex_colors=np.tile(col, (len(v), 1)), name=name)
    vc = None
    if getattr(vis, "kind", None) in ("vertex", "face"):
        vc = np.asarray(vis.vertex_colors)[:, :3]
    elif hasattr(vis, "to_color"):
        vc = np.asarray(vis.to_color().vertex_colors)[:, :3]
    return TexturedMesh(v, f, vertex_colors=vc, name=name)


def _merge(parts: list[TexturedMesh], name: str) -> TexturedMesh:
    """Concatenate meshes; several textures are stacked into one atlas (uv remapped)."""
    if len(parts) == 1:
        return parts[0]
    if all(p.uv is not None for p in parts):
        w = max(p.texture.shape[1] for p in parts)
        import cv2

        texs = [cv2.resize(p.texture, (w, max(1, round(p.texture.shape[0] * w /
                                                      p.texture.shape[1]))),
                           interpolation=cv2.INTER_AREA) for p in parts]
        heights = [t.shape[0] for t in texs]
        total = sum(heights)
        uvs, top = [], 0
        for p, h in zip(parts, heights, strict=True):
            uv = np.mod(p.uv, 1.0)  # atlas cells cannot wrap
            v_atlas = 1.0 - (top + (1.0 - uv[:, 1]) * h) / total
            uvs.append(np.stack([uv[:, 0], v_atlas], axis=1))
            top += h
        tex, uv = np.concatenate(texs, 0), np.concatenate(uvs, 0)
        vc = None
    else:
        tex = uv = None
        vc = np.concatenate([p.vertex_colors if p.vertex_colors is not None
                             else _vertex_albedo(p) for p in parts], 0)
    offs = np.cumsum([0] + [len(p.vertices) for p in parts])[:-1]
    v = np.concatenate([p.vertices for p in parts], 0)
    f = np.concatenate([p.faces + o for p, o in zip(parts, offs, strict=True)], 0)
    return TexturedMesh(v, f, uv, tex, vc, name)


def _vertex_albedo(p: TexturedMesh) -> np.ndarray:
    if p.uv is not None:
        return np.round(sample_texture(p.texture, p.uv) * 255).astype(np.uint8)
    return np.full((len(p.vertices), 3), 178, dtype=np.uint8)


def referenced_files(path: str | Path) -> list[Path]:
    """Files a mesh file names (PLY ``comment TextureFile``, OBJ ``mtllib``, glTF ``uri``),
    resolved; ``FileFormatError`` for a name that leads outside the mesh's folder.

    A dataset's model files are user input: a texture name like ``../../x`` must not make the
    loader read (or silently substitute) a file elsewhere. Keywords are matched as the loader
    (trimesh) matches them: case-insensitively, ``texturefile`` anywhere in a PLY header line
    (``comment TextureFile a.png``, ``comment texturefile a.png``), ``mtllib`` in OBJ files.
    """
    import json

    path = Path(path)
    names: list[str] = []
    suffix = path.suffix.lower()
    if suffix in (".ply", ".obj"):
        with open(path, "rb") as f:
            head = f.read(1 << 16)
        if suffix == ".ply":
            head = head.split(b"end_header", 1)[0]
        for line in head.decode("latin-1").splitlines():
            low = line.lower()
            if suffix == ".ply" and "texturefile" in low:
                names.append(line[low.index("texturefile") + len("texturefile"):].strip())
            elif suffix == ".obj":
                parts = line.strip().split(None, 1)
                if len(parts) == 2 and parts[0].lower() == "mtllib":
                    names.append(parts[1])
    elif suffix == ".gltf":
        try:
            doc = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise FileFormatError(f"glTF file {path} is not valid JSON: {e}") from e
        for key in ("buffers", "images"):
            for item in doc.get(key, []) if isinstance(doc, dict) else []:
                uri = item.get("uri") if isinstance(item, dict) else None
                if isinstance(uri, str) and not uri.startswith("data:"):
                    names.append(uri)
    return [safe_join(path.parent, n, f"file named by mesh {path}") for n in names]


def load_textured_mesh(path: str | Path, unit_scale: float | None = None) -> TexturedMesh:
    """Load a GLB / glTF (base-colour texture, node transforms applied) or PLY / OBJ model.

    Args:
        unit_scale: multiplies the coordinates to get millimetres; default 1000 for glTF
            (metres by the spec) and 1 for everything else (BOP models are in mm).
    """
    import trimesh
    from trimesh.resolvers import FilePathResolver

    path = Path(path)
    if not path.is_file():
        note_missing(path)
        raise FileFormatError(f"mesh file not found: {path}")
    note_input(path)
    textures = _check_referenced(path)  # refuses names that leave the mesh's folder
    try:
        loaded = trimesh.load(str(path), process=False,
                              resolver=FilePathResolver(str(path), allow_anywhere=False))
    except Exception as e:
        raise FileFormatError(f"mesh {path} could not be loaded: {type(e).__name__}: {e}") from e
    is_gltf = path.suffix.lower() in (".glb", ".gltf")
    scale = unit_scale if unit_scale is not None else (GLTF_TO_MM if is_gltf else 1.0)
    if isinstance(loaded, trimesh.Scene):
        parts = []
        for node in loaded.graph.nodes_geometry:
            T, gname = loaded.graph[node]
            g = loaded.geometry[gname].copy()
            g.apply_transform(T)
            parts.append(_from_trimesh(g, f"{path.stem}:{node}"))
        if not parts:
            raise FileFormatError(f"mesh {path} holds no geometry")
        mesh = _merge(parts, path.stem)
    else:
        mesh = _from_trimesh(loaded, path.stem)
    if textures and mesh.texture is None:  # the loader dropped it: no flat-grey stand-in
        raise FileFormatError(f"mesh {path}: its texture {textures[0]} could not be applied "
                              "(no texture coordinates, or the loader could not read it)")
    if scale != 1.0:
        mesh = TexturedMesh(mesh.vertices * scale, mesh.faces, mesh.uv, mesh.texture,
                            mesh.vertex_colors, mesh.name)
    return mesh


def _check_referenced(path: Path) -> list[Path]:
    """The texture images a PLY names (``referenced_files``), each checked to exist and decode
    (``FileFormatError`` naming it otherwise: a model must not silently render flat grey);
    other referenced files (OBJ material libraries, glTF buffers) must exist."""
    from PIL import Image

    files = referenced_files(path)
    for f in files:
        if not f.is_file():
            note_missing(f)
            raise FileFormatError(f"file {f.name} named by mesh {path} not found: {f}")
        note_input(f)
    textures = files if path.suffix.lower() == ".ply" else []
    for f in textures:
        try:
            with Image.open(f) as im:
                im.verify()
        except Exception as e:
            raise FileFormatError(f"texture {f} named by mesh {path} cannot be read: "
                                  f"{type(e).__name__}: {e}") from e
    return textures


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
    res = mesh.embree_scene().run(origins, np.ascontiguousarray(d_m), output=1)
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

