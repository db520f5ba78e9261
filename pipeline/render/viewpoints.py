"""Template viewpoints: icosphere vertices and look-at poses (CNOS / SAM-6D convention).

``icosphere(level)``: the regular icosahedron (12 vertices) subdivided ``level + 1`` times,
vertices pushed onto the unit sphere: level 0 = 42, level 1 = 162, level 2 = 642 viewpoints
(the counts of CNOS' and SAM-6D's ``level`` 0/1/2 template sets).

``look_at_poses``: a camera at ``centre + distance * v`` for each unit vertex v, looking at
the centre (OpenCV frame: z forward, y down). In-plane rotation is fixed by an object-frame
``up`` vector: the image's "up" (-y) is the projection of ``up`` onto the image plane, i.e.
``z = -v``, ``x = normalise((-up) x z)``, ``y = z x x``. At the poles (``|v . up| > 1 - 1e-6``)
``up`` is undefined; there the object axis least aligned with ``up`` is used instead (for
``up = +z`` that is +x), so the two pole views are deterministic.
Poses are model-to-camera: ``p_c = R p + t`` with ``R = [x; y; z]`` (rows) and
``t = -R c_cam``.
"""

from __future__ import annotations

import numpy as np


def icosahedron() -> tuple[np.ndarray, np.ndarray]:
    """Unit icosahedron: vertices [12, 3], faces [20, 3] (counter-clockwise from outside)."""
    p = (1.0 + 5.0 ** 0.5) / 2.0
    v = np.array([[-1, p, 0], [1, p, 0], [-1, -p, 0], [1, -p, 0], [0, -1, p], [0, 1, p],
                  [0, -1, -p], [0, 1, -p], [p, 0, -1], [p, 0, 1], [-p, 0, -1], [-p, 0, 1]],
                 dtype=np.float64)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9],
                  [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2],
                  [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
                  [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    return v / np.linalg.norm(v, axis=1, keepdims=True), f


def _midpoint(verts: list, cache: dict, a: int, b: int) -> int:
    """Index of the unit midpoint of edge (a, b), created once per edge."""
    key = (min(a, b), max(a, b))
    if key not in cache:
        m = verts[a] + verts[b]
        verts.append(m / np.linalg.norm(m))
        cache[key] = len(verts) - 1
    return cache[key]


def icosphere(level: int) -> np.ndarray:
    """Unit viewpoint directions [V, 3], V = 10 * 4^(level + 1) + 2 (42, 162, 642, ...)."""
    if level < 0:
        raise ValueError(f"icosphere level must be >= 0, got {level}")
    verts, faces = icosahedron()
    verts = list(verts)
    for _ in range(level + 1):
        cache: dict[tuple[int, int], int] = {}
        new = []
        for a, b, c in faces:
            ab, bc, ca = (_midpoint(verts, cache, i, j) for i, j in ((a, b), (b, c), (c, a)))
            new += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        faces = np.array(new, dtype=np.int64)
    return np.asarray(verts)


def look_at_poses(
    dirs: np.ndarray,    # [V, 3] unit directions from the centre to the cameras
    centre: np.ndarray,  # [3] object-frame point looked at, mm
    distance: float,     # mm
    up: np.ndarray = np.array([0.0, 0.0, 1.0]),  # noqa: B008
) -> tuple[np.ndarray, np.ndarray]:
    """Model-to-camera rotations R [V, 3, 3] and translations t [V, 3] (module docstring)."""
    dirs = np.asarray(dirs, dtype=np.float64).reshape(-1, 3)
    dirs = dirs / np.linalg.norm(dirs, axis=1, keepdims=True)
    up = np.asarray(up, dtype=np.float64).reshape(3)
    up = up / np.linalg.norm(up)
    alt = np.eye(3)[int(np.argmin(np.abs(up)))]
    Rs, ts = [], []
    for v in dirs:
        z = -v
        u = alt if abs(float(v @ up)) > 1 - 1e-6 else up
        x = np.cross(-u, z)
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R = np.stack([x, y, z])
        cam = np.asarray(centre, dtype=np.float64) + distance * v
        Rs.append(R)
        ts.append(-R @ cam)
    return np.stack(Rs), np.stack(ts)
