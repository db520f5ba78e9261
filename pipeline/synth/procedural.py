"""Procedural textured objects (mm) of the kinds the BOP-H3 datasets hold, and their textures.

Shapes (all with per-vertex UVs into one texture atlas, z up, centred at the bbox centre):
``box`` (groceries: cereal / cheese boxes), ``can``, ``bottle`` (lathe profile with a neck),
``mug`` (open-looking cylinder with a handle), ``hammer`` / ``screwdriver`` / ``spatula``
(HANDAL-like tools: lathe handle + box or thin head), plus distractor shapes (``torus``,
``sphere``, ``cone``) that no dataset holds.

Textures are drawn with NumPy / OpenCV from a seeded generator: base colour, stripes, a label
with random "text" (letters drawn with ``cv2.putText``) and shapes, light noise. A look-alike
of an object uses the same shape and palette with another label seed.
"""

from __future__ import annotations

import string
from collections.abc import Sequence
from typing import Any

import cv2
import numpy as np

from pipeline.render.mesh import TexturedMesh

TEX_SIZE = 512
OBJECT_KINDS: tuple[str, ...] = ("box", "can", "bottle", "mug", "hammer", "screwdriver",
                                 "spatula")
DISTRACTOR_KINDS: tuple[str, ...] = ("torus", "sphere", "cone", "box")

Cell = tuple[float, float, float, float]  # (u0, v0, u1, v1) sub-rectangle of the atlas


def _to_cell(uv: np.ndarray, cell: Cell) -> np.ndarray:
    u0, v0, u1, v1 = cell
    return np.stack([u0 + uv[:, 0] * (u1 - u0), v0 + uv[:, 1] * (v1 - v0)], axis=1)


class _Builder:
    """Accumulates parts (vertices, faces, uv) of one mesh."""

    def __init__(self) -> None:
        self.v: list[np.ndarray] = []
        self.f: list[np.ndarray] = []
        self.uv: list[np.ndarray] = []
        self.n = 0

    def add(self, v: np.ndarray, f: np.ndarray, uv: np.ndarray) -> None:
        self.v.append(v)
        self.f.append(f + self.n)
        self.uv.append(uv)
        self.n += len(v)

    def mesh(self, texture: np.ndarray, name: str, center: bool = True) -> TexturedMesh:
        v = np.concatenate(self.v, 0)
        if center:
            v = v - 0.5 * (v.min(0) + v.max(0))
        return TexturedMesh(v, np.concatenate(self.f, 0), np.concatenate(self.uv, 0), texture,
                            name=name)


def add_box(b: _Builder, size: Sequence[float], cells: Sequence[Cell],
            offset: Sequence[float] = (0, 0, 0)) -> None:
    """Axis-aligned box of ``size`` (x, y, z) mm centred at ``offset``.

    ``cells``: the atlas cell of each face, in the order +x -x +y -y +z -z.
    """
    sx, sy, sz = (0.5 * float(s) for s in size)
    o = np.asarray(offset, dtype=np.float64)
    # each face: 4 corners (counter-clockwise seen from outside) with uv (0,0) (1,0) (1,1) (0,1)
    faces = [
        [(sx, -sy, -sz), (sx, sy, -sz), (sx, sy, sz), (sx, -sy, sz)],  # +x
        [(-sx, sy, -sz), (-sx, -sy, -sz), (-sx, -sy, sz), (-sx, sy, sz)],  # -x
        [(sx, sy, -sz), (-sx, sy, -sz), (-sx, sy, sz), (sx, sy, sz)],  # +y
        [(-sx, -sy, -sz), (sx, -sy, -sz), (sx, -sy, sz), (-sx, -sy, sz)],  # -y
        [(-sx, -sy, sz), (sx, -sy, sz), (sx, sy, sz), (-sx, sy, sz)],  # +z
        [(-sx, sy, -sz), (sx, sy, -sz), (sx, -sy, -sz), (-sx, -sy, -sz)],  # -z
    ]
    quad_uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)
    for corners, cell in zip(faces, cells, strict=True):
        b.add(np.asarray(corners, dtype=np.float64) + o, np.array([[0, 1, 2], [0, 2, 3]]),
              _to_cell(quad_uv, cell))


def add_lathe(b: _Builder, profile: Sequence[tuple[float, float]], side_cell: Cell,
              cap_cells: tuple[Cell, Cell] | None, segments: int = 48,
              offset: Sequence[float] = (0, 0, 0), axis: str = "z") -> None:
    """Surface of revolution of ``profile`` [(r, z), ...] (z increasing) around ``axis``.

    Side uv: u = angle / 2 pi, v = arc-length fraction along the profile. Caps (discs at the
    first and last profile points) map to ``cap_cells`` with planar uv.
    """
    prof = np.asarray(profile, dtype=np.float64)
    arc = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(prof, axis=0), axis=1))])
    vfrac = arc / max(arc[-1], 1e-9)
    ang = np.linspace(0, 2 * np.pi, segments + 1)  # duplicate seam column for the uv
    R, A = np.meshgrid(prof[:, 0], ang, indexing="ij")  # [P, S+1]
    Z = np.repeat(prof[:, 1:2], segments + 1, axis=1)
    pts = np.stack([R * np.cos(A), R * np.sin(A), Z], -1).reshape(-1, 3)
    uv = np.stack(np.meshgrid(vfrac, ang / (2 * np.pi), indexing="ij")[::-1], -1).reshape(-1, 2)
    P, S = len(prof), segments + 1
    ii, jj = np.meshgrid(np.arange(P - 1), np.arange(segments), indexing="ij")
    a = (ii * S + jj).ravel()
    f = np.concatenate([np.stack([a, a + 1, a + S + 1], 1), np.stack([a, a + S + 1, a + S], 1)])
    parts = [(pts, f, _to_cell(uv, side_cell))]
    if cap_cells is not None:
        for end, cell in ((0, cap_cells[0]), (P - 1, cap_cells[1])):
            r, z = prof[end]
            if r <= 1e-9:
                continue
            ring = np.stack([r * np.cos(ang[:-1]), r * np.sin(ang[:-1]), np.full(segments, z)], 1)
            cv = np.concatenate([[[0, 0, z]], ring], 0)
            k = np.arange(segments)
            cf = np.stack([np.zeros(segments, int), 1 + k, 1 + (k + 1) % segments], 1)
            if end == 0:
                cf = cf[:, ::-1]
            cuv = 0.5 + 0.5 * cv[:, :2] / r
            parts.append((cv, cf, _to_cell(cuv, cell)))
    perm = {"z": [0, 1, 2], "x": [2, 0, 1], "y": [0, 2, 1]}[axis]
    o = np.asarray(offset, dtype=np.float64)
    for v, f_, u in parts:
        b.add(v[:, perm] + o, f_, u)


def add_torus(b: _Builder, R: float, r: float, cell: Cell, arc: float = 2 * np.pi,
              seg_u: int = 48, seg_v: int = 16, offset: Sequence[float] = (0, 0, 0),
              plane: str = "xz") -> None:
    """Torus (or a torus arc, e.g. a mug handle) of major radius R, minor r, in ``plane``."""
    us = np.linspace(0, arc, seg_u + 1)
    vs = np.linspace(0, 2 * np.pi, seg_v + 1)
    U, V = np.meshgrid(us, vs, indexing="ij")
    x = (R + r * np.cos(V)) * np.cos(U)
    y = (R + r * np.cos(V)) * np.sin(U)
    z = r * np.sin(V)
    pts = np.stack([x, y, z], -1).reshape(-1, 3)
    if plane == "xz":
        pts = pts[:, [0, 2, 1]]
    uv = np.stack([U / max(arc, 1e-9), V / (2 * np.pi)], -1).reshape(-1, 2)
    S = seg_v + 1
    ii, jj = np.meshgrid(np.arange(seg_u), np.arange(seg_v), indexing="ij")
    a = (ii * S + jj).ravel()
    f = np.concatenate([np.stack([a, a + S, a + S + 1], 1), np.stack([a, a + S + 1, a + 1], 1)])
    b.add(pts + np.asarray(offset, dtype=np.float64), f, _to_cell(uv, cell))


# ---- textures -----------------------------------------------------------------------------
def random_color(rng: np.random.Generator, sat: tuple[float, float] = (0.4, 1.0),
                 val: tuple[float, float] = (0.35, 1.0)) -> np.ndarray:
    """uint8 [3] RGB from a random hue, saturation and value."""
    hsv = np.array([[[rng.uniform(0, 180), rng.uniform(*sat) * 255, rng.uniform(*val) * 255]]],
                   dtype=np.float32)
    return cv2.cvtColor(hsv.astype(np.uint8), cv2.COLOR_HSV2RGB)[0, 0]


def jitter_color(rng: np.random.Generator, c: np.ndarray, amount: float) -> np.ndarray:
    return np.clip(np.asarray(c, np.float64) + rng.normal(0, amount, 3), 0, 255).astype(np.uint8)


def draw_label(img: np.ndarray, rng: np.random.Generator, box: tuple[int, int, int, int],
               bg: np.ndarray, fg: np.ndarray) -> None:
    """A label: filled rectangle, rows of random letters, a few random shapes (in place)."""
    x0, y0, x1, y1 = box
    cv2.rectangle(img, (x0, y0), (x1, y1), tuple(int(c) for c in bg), -1)
    h = y1 - y0
    n_rows = int(rng.integers(2, 5))
    font = [cv2.FONT_HERSHEY_SIMPLEX, cv2.FONT_HERSHEY_DUPLEX, cv2.FONT_HERSHEY_TRIPLEX][
        int(rng.integers(0, 3))]
    for r in range(n_rows):
        txt = "".join(rng.choice(list(string.ascii_uppercase + string.digits),
                                 int(rng.integers(3, 9))))
        scale = float(rng.uniform(0.5, 1.6)) * h / 260
        y = int(y0 + (r + 1) * h / (n_rows + 1))
        cv2.putText(img, txt, (x0 + int(rng.integers(4, 30)), y), font, scale,
                    tuple(int(c) for c in fg), max(1, int(3 * scale)), cv2.LINE_AA)
    for _ in range(int(rng.integers(1, 4))):
        col = tuple(int(c) for c in random_color(rng))
        cx, cy = int(rng.integers(x0, x1)), int(rng.integers(y0, y1))
        s = int(rng.integers(8, max(9, h // 4)))
        if rng.random() < 0.5:
            cv2.circle(img, (cx, cy), s, col, -1, cv2.LINE_AA)
        else:
            pts = np.array([[cx, cy - s], [cx - s, cy + s], [cx + s, cy + s]], np.int32)
            cv2.fillPoly(img, [pts], col, cv2.LINE_AA)


def object_texture(rng: np.random.Generator, palette: dict[str, np.ndarray],
                   label_rng: np.random.Generator, size: int = TEX_SIZE) -> np.ndarray:
    """[size, size, 3] uint8 texture atlas: base colour + stripes + label + noise."""
    base, accent = palette["base"], palette["accent"]
    img = np.empty((size, size, 3), np.uint8)
    img[:] = base
    n_str = int(rng.integers(0, 4))
    for _ in range(n_str):
        y = int(rng.integers(0, size))
        cv2.rectangle(img, (0, y), (size, y + int(rng.integers(6, 40))),
                      tuple(int(c) for c in accent), -1)
    x0, y0 = int(label_rng.integers(size // 10, size // 4)), int(label_rng.integers(size // 8,
                                                                                    size // 3))
    draw_label(img, label_rng, (x0, y0, size - x0, size - y0 // 2), palette["label"],
               palette["text"])
    noise = rng.normal(0, 6, (size // 8, size // 8, 1)).astype(np.float32)
    noise = cv2.resize(noise, (size, size), interpolation=cv2.INTER_LINEAR)[..., None]
    return np.clip(img.astype(np.float32) + noise, 0, 255).astype(np.uint8)


def make_palette(rng: np.random.Generator) -> dict[str, np.ndarray]:
    return {"base": random_color(rng), "accent": random_color(rng),
            "label": random_color(rng, sat=(0.0, 0.3), val=(0.8, 1.0)),
            "text": random_color(rng, val=(0.1, 0.5))}


def pattern_texture(rng: np.random.Generator, size: int = 256) -> np.ndarray:
    """Backgrounds and distractors: checker, wood-like stripes, blobs or smooth noise."""
    kind = int(rng.integers(0, 4))
    c1, c2 = random_color(rng, sat=(0.0, 0.6)), random_color(rng, sat=(0.0, 0.6))
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32) / size
    if kind == 0:
        n = int(rng.integers(4, 16))
        t = ((np.floor(xx * n) + np.floor(yy * n)) % 2)[..., None]
    elif kind == 1:
        f = float(rng.uniform(10, 40))
        warp = cv2.resize(rng.normal(0, 1, (8, 8)).astype(np.float32), (size, size))
        t = (0.5 + 0.5 * np.sin(2 * np.pi * (yy * f + 0.6 * warp)))[..., None]
    elif kind == 2:
        t = np.zeros((size, size), np.float32)
        for _ in range(int(rng.integers(5, 20))):
            cv2.circle(t, (int(rng.integers(0, size)), int(rng.integers(0, size))),
                       int(rng.integers(5, size // 4)), float(rng.uniform(0.3, 1.0)), -1)
        t = t[..., None]
    else:
        t = cv2.resize(rng.uniform(0, 1, (6, 6)).astype(np.float32), (size, size),
                       interpolation=cv2.INTER_CUBIC)[..., None]
    img = c1.astype(np.float32) * (1 - t) + c2.astype(np.float32) * t
    img += rng.normal(0, 4, img.shape).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)


# ---- object shapes ----------------------------------------------------------------------
FULL: Cell = (0.0, 0.0, 1.0, 1.0)
SIDE: Cell = (0.0, 0.25, 1.0, 1.0)  # upper 3/4: the wrapped label
CAP0: Cell = (0.0, 0.0, 0.25, 0.25)
CAP1: Cell = (0.25, 0.0, 0.5, 0.25)
PLAIN: Cell = (0.02, 0.02, 0.04, 0.04)  # a spot of base colour (handles, heads)


def make_object(kind: str, params: dict[str, Any], texture: np.ndarray, name: str) -> TexturedMesh:
    """A procedural object (mm, centred). ``params`` per kind (defaults in brackets):

    - box: ``size_mm`` [3] (x, y, z)
    - can: ``radius_mm``, ``height_mm``
    - bottle: ``radius_mm``, ``height_mm``, ``neck_radius_mm`` [0.35 r], ``neck_fraction`` [0.3]
    - mug: ``radius_mm``, ``height_mm`` (+ a handle)
    - hammer / screwdriver / spatula: ``length_mm``, ``handle_radius_mm``
    """
    b = _Builder()
    if kind == "box":
        sx, sy, sz = (float(s) for s in params["size_mm"])
        big: Cell = (0.0, 0.25, 1.0, 1.0)
        cells = [(0.5, 0.0, 0.75, 0.25), (0.75, 0.0, 1.0, 0.25), big, big, CAP0, CAP1]
        add_box(b, (sx, sy, sz), cells)
    elif kind == "can":
        r, h = float(params["radius_mm"]), float(params["height_mm"])
        add_lathe(b, [(r * 0.92, 0), (r, 0.04 * h), (r, 0.96 * h), (r * 0.92, h)], SIDE,
                  (CAP0, CAP1))
    elif kind == "bottle":
        r, h = float(params["radius_mm"]), float(params["height_mm"])
        nr = float(params.get("neck_radius_mm", 0.35 * r))
        nf = float(params.get("neck_fraction", 0.3))
        zb = h * (1 - nf)
        prof = [(r * 0.9, 0), (r, 0.03 * h), (r, zb), (0.5 * (r + nr), zb + 0.35 * nf * h),
                (nr, zb + 0.6 * nf * h), (nr, h)]
        add_lathe(b, prof, SIDE, (CAP0, CAP1))
    elif kind == "mug":
        r, h = float(params["radius_mm"]), float(params["height_mm"])
        add_lathe(b, [(r * 0.95, 0), (r, 0.05 * h), (r, h)], SIDE, (CAP0, CAP1))
        # half torus arc bulging out of the side (+x), spanning the mug's middle height
        add_torus(b, 0.32 * h, 0.07 * h, PLAIN, arc=np.pi, plane="xz")
        b.v[-1] = b.v[-1][:, [2, 1, 0]] + np.array([0.95 * r, 0.0, 0.5 * h])
    elif kind in ("hammer", "screwdriver", "spatula"):
        L, hr = float(params["length_mm"]), float(params["handle_radius_mm"])
        hl = 0.45 * L if kind != "screwdriver" else 0.4 * L
        add_lathe(b, [(hr * 0.8, 0), (hr, 0.05 * hl), (hr * 1.1, 0.6 * hl), (hr * 0.9, hl)],
                  SIDE, (CAP0, CAP1), segments=32)
        if kind == "hammer":
            add_lathe(b, [(hr * 0.6, hl), (hr * 0.6, L - 0.08 * L)], PLAIN, None, segments=24)
            add_box(b, (0.42 * L, 2.4 * hr, 0.12 * L), [PLAIN] * 6,
                    offset=(0.08 * L, 0, L - 0.06 * L))
        elif kind == "screwdriver":
            add_lathe(b, [(hr * 0.25, hl), (hr * 0.25, L - 0.03 * L), (hr * 0.08, L)], PLAIN,
                      (PLAIN, PLAIN), segments=16)
        else:
            add_lathe(b, [(hr * 0.35, hl), (hr * 0.35, 0.62 * L)], PLAIN, None, segments=16)
            add_box(b, (0.16 * L, 0.02 * L, 0.36 * L), [PLAIN, PLAIN, CAP0, CAP1, PLAIN, PLAIN],
                    offset=(0, 0, 0.80 * L))
    elif kind == "torus":
        R_, r_ = float(params["radius_mm"]), float(params.get("tube_mm", 0.3 * params["radius_mm"]))
        add_torus(b, R_, r_, FULL, plane="xy")
    elif kind == "sphere":
        r = float(params["radius_mm"])
        th = np.linspace(0, np.pi, 17)
        add_lathe(b, [(r * np.sin(t) + 1e-6, -r * np.cos(t)) for t in th], FULL, None)
    elif kind == "cone":
        r, h = float(params["radius_mm"]), float(params["height_mm"])
        add_lathe(b, [(r, 0), (1e-6, h)], FULL, (CAP0, CAP1))
    else:
        raise ValueError(f"unknown procedural object kind {kind!r}; expected one of "
                         f"{OBJECT_KINDS + DISTRACTOR_KINDS}")
    return b.mesh(texture, name)


def random_object_params(kind: str, rng: np.random.Generator,
                         scale: float = 1.0) -> dict[str, Any]:
    """Random sizes (mm) typical of each kind (groceries ~60-250 mm, tools ~150-300 mm)."""
    u = lambda a, b: float(rng.uniform(a, b)) * scale  # noqa: E731
    if kind == "box":
        return {"size_mm": sorted([u(30, 70), u(70, 140), u(120, 220)])}
    if kind == "can":
        return {"radius_mm": u(28, 50), "height_mm": u(60, 130)}
    if kind == "bottle":
        return {"radius_mm": u(25, 40), "height_mm": u(140, 230)}
    if kind == "mug":
        return {"radius_mm": u(35, 48), "height_mm": u(80, 110)}
    if kind in ("hammer", "screwdriver", "spatula"):
        return {"length_mm": u(170, 300), "handle_radius_mm": u(10, 16)}
    if kind == "torus":
        return {"radius_mm": u(30, 70)}
    if kind == "sphere":
        return {"radius_mm": u(25, 60)}
    if kind == "cone":
        return {"radius_mm": u(25, 55), "height_mm": u(60, 150)}
    raise ValueError(f"unknown procedural object kind {kind!r}")
