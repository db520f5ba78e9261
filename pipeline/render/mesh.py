"""Textured triangle meshes (millimetres) and their files.

``TexturedMesh``: vertices, faces and a base colour from a texture (``sample_texture``) or
vertex colours, with cached vertex normals, bounding sphere and outline points.
``load_textured_mesh`` reads GLB / glTF (base-colour texture, node transforms applied), PLY
(UV texture or vertex colours) and OBJ models; ``referenced_files`` lists the files a mesh
file names (refusing names that leave its folder); ``TexturedMesh.save_ply`` writes a
BOP-style binary PLY. Ray casting them is ``pipeline.render.raycast``'s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pipeline.utils.files import FileFormatError, atomic_write, safe_join
from pipeline.utils.inputs import note_input, note_missing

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
