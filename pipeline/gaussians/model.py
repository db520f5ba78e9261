"""The Gaussian object: parameters, spherical harmonics and the standard 3DGS ``.ply`` layout.

A Gaussian object lives in the object frame (millimetres). Parameters (N Gaussians, SH degree d,
K = (d + 1)^2 coefficients per channel):

- ``means``           [N, 3]    centres, mm
- ``quats``           [N, 4]    rotations, (w, x, y, z), not necessarily normalised
- ``log_scales``      [N, 3]    log of the standard deviations along the rotated axes, log mm
- ``opacity_logits``  [N]       opacity = sigmoid(logit)
- ``sh``              [N, K, 3] SH coefficients;
                            colour(dir) = clamp_min(sum_k sh_k Y_k(dir) + 0.5, 0)

The ``.ply`` file is the layout of the original 3DGS code (viewers open it): vertex properties
``x y z nx ny nz f_dc_0..2 f_rest_0..(3 (K - 1) - 1) opacity scale_0..2 rot_0..3``, float32,
binary little endian; ``f_rest`` is channel-major (all R coefficients, then G, then B), opacity
is the logit and scales are logs, exactly as 3DGS stores them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import torch

from pipeline.utils.files import FileFormatError, atomic_write
from pipeline.utils.inputs import note_input

SH_C0 = 0.28209479177387814
SH_C1 = 0.4886025119029199
SH_C2 = (1.0925484305920792, -1.0925484305920792, 0.31539156525252005, -1.0925484305920792,
         0.5462742152960396)
SH_C3 = (-0.5900435899266435, 2.890611442640554, -0.4570457994644658, 0.3731763325901154,
         -0.4570457994644658, 1.445305721320277, -0.5900435899266435)


def num_sh_bases(degree: int) -> int:
    """K = (degree + 1)^2."""
    return (degree + 1) ** 2


def sh_degree_from_bases(k: int) -> int:
    d = int(round(math.sqrt(k))) - 1
    if (d + 1) ** 2 != k:
        raise ValueError(f"{k} SH coefficients per channel is not a square (d + 1)^2")
    return d


def eval_sh(degree: int, sh: torch.Tensor, dirs: torch.Tensor) -> torch.Tensor:
    """Evaluate real spherical harmonics (the 3DGS / gsplat basis and signs).

    Args:
        degree: bands used, 0..3 (<= the degree the coefficients hold).
        sh: [..., K, 3] coefficients, K >= (degree + 1)^2.
        dirs: [..., 3] view directions (any length; normalised here), camera centre -> point.
    Returns:
        [..., 3] sum_k sh_k Y_k(dir) (without the +0.5 offset).
    """
    if not 0 <= degree <= 3:
        raise ValueError(f"SH degree must be in 0..3, got {degree}")
    if sh.shape[-2] < num_sh_bases(degree):
        raise ValueError(f"SH degree {degree} needs {num_sh_bases(degree)} coefficients, "
                         f"got {sh.shape[-2]}")
    out = SH_C0 * sh[..., 0, :]
    if degree == 0:
        return out
    d = dirs / dirs.norm(dim=-1, keepdim=True).clamp_min(1e-12)
    x, y, z = d[..., 0:1], d[..., 1:2], d[..., 2:3]
    out = out + SH_C1 * (-y * sh[..., 1, :] + z * sh[..., 2, :] - x * sh[..., 3, :])
    if degree == 1:
        return out
    xx, yy, zz, xy, yz, xz = x * x, y * y, z * z, x * y, y * z, x * z
    out = (out + SH_C2[0] * xy * sh[..., 4, :] + SH_C2[1] * yz * sh[..., 5, :]
           + SH_C2[2] * (2.0 * zz - xx - yy) * sh[..., 6, :] + SH_C2[3] * xz * sh[..., 7, :]
           + SH_C2[4] * (xx - yy) * sh[..., 8, :])
    if degree == 2:
        return out
    return (out + SH_C3[0] * y * (3 * xx - yy) * sh[..., 9, :]
            + SH_C3[1] * xy * z * sh[..., 10, :]
            + SH_C3[2] * y * (4 * zz - xx - yy) * sh[..., 11, :]
            + SH_C3[3] * z * (2 * zz - 3 * xx - 3 * yy) * sh[..., 12, :]
            + SH_C3[4] * x * (4 * zz - xx - yy) * sh[..., 13, :]
            + SH_C3[5] * z * (xx - yy) * sh[..., 14, :]
            + SH_C3[6] * x * (xx - 3 * yy) * sh[..., 15, :])


def rgb_to_sh_dc(rgb: torch.Tensor) -> torch.Tensor:
    """The degree-0 coefficient [..., 3] that renders colour ``rgb`` [..., 3] in [0, 1]."""
    return (rgb - 0.5) / SH_C0


@dataclass
class Gaussians:
    """A set of 3D Gaussians in the object frame (see the module docstring for units)."""

    means: torch.Tensor           # [N, 3] mm
    quats: torch.Tensor           # [N, 4] wxyz
    log_scales: torch.Tensor      # [N, 3] log mm
    opacity_logits: torch.Tensor  # [N]
    sh: torch.Tensor              # [N, K, 3]

    def __post_init__(self) -> None:
        n = self.means.shape[0]
        shapes = {"means": (n, 3), "quats": (n, 4), "log_scales": (n, 3), "opacity_logits": (n,)}
        for name, shape in shapes.items():
            if tuple(getattr(self, name).shape) != shape:
                raise ValueError(f"Gaussians.{name} must be {list(shape)}, "
                                 f"got {list(getattr(self, name).shape)}")
        if self.sh.dim() != 3 or self.sh.shape[0] != n or self.sh.shape[2] != 3:
            raise ValueError(f"Gaussians.sh must be [N, K, 3], got {list(self.sh.shape)}")
        sh_degree_from_bases(self.sh.shape[1])

    @property
    def n(self) -> int:
        return int(self.means.shape[0])

    @property
    def sh_degree(self) -> int:
        """The largest degree the coefficients hold."""
        return sh_degree_from_bases(self.sh.shape[1])

    @property
    def scales(self) -> torch.Tensor:  # [N, 3] mm
        return self.log_scales.exp()

    @property
    def opacities(self) -> torch.Tensor:  # [N] in (0, 1)
        return torch.sigmoid(self.opacity_logits)

    def tensors(self) -> dict[str, torch.Tensor]:
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def to(self, device: str | torch.device) -> Gaussians:
        return Gaussians(**{k: v.to(device) for k, v in self.tensors().items()})

    def detach(self) -> Gaussians:
        return Gaussians(**{k: v.detach().clone() for k, v in self.tensors().items()})

    def subset(self, idx: torch.Tensor) -> Gaussians:
        """The Gaussians at ``idx`` (bool [N] mask or int index)."""
        return Gaussians(**{k: v[idx] for k, v in self.tensors().items()})


# ---- PLY (standard 3DGS layout) --------------------------------------------------------
def ply_property_names(sh_degree: int) -> list[str]:
    """Vertex property names of the 3DGS layout for ``sh_degree``."""
    n_rest = 3 * (num_sh_bases(sh_degree) - 1)
    return (["x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2"]
            + [f"f_rest_{i}" for i in range(n_rest)]
            + ["opacity", "scale_0", "scale_1", "scale_2", "rot_0", "rot_1", "rot_2", "rot_3"])


def gaussians_to_array(g: Gaussians) -> np.ndarray:
    """[N, P] float32 table in the order of ``ply_property_names``."""
    n, k = g.n, g.sh.shape[1]
    sh = g.sh.detach().float().cpu()
    rest = sh[:, 1:, :].transpose(1, 2).reshape(n, 3 * (k - 1))  # channel-major, as 3DGS
    cols = [g.means.detach().float().cpu(), torch.zeros(n, 3), sh[:, 0, :], rest,
            g.opacity_logits.detach().float().cpu()[:, None], g.log_scales.detach().float().cpu(),
            g.quats.detach().float().cpu()]
    return torch.cat(cols, dim=1).numpy().astype(np.float32)


def write_ply(path: str | Path, g: Gaussians) -> Path:
    """Write ``g`` as a binary little-endian 3DGS ``.ply`` (atomic)."""
    names = ply_property_names(g.sh_degree)
    table = gaussians_to_array(g)
    header = "ply\nformat binary_little_endian 1.0\n" f"element vertex {g.n}\n"
    header += "".join(f"property float {name}\n" for name in names) + "end_header\n"

    def _w(tmp: Path) -> None:
        with open(tmp, "wb") as f:
            f.write(header.encode("ascii"))
            f.write(np.ascontiguousarray(table, dtype="<f4").tobytes())

    return atomic_write(path, _w)


def read_ply(path: str | Path) -> Gaussians:
    """Read a 3DGS ``.ply`` (binary little endian, float properties) into ``Gaussians``."""
    path = Path(path)
    if not path.is_file():
        raise FileFormatError(f"Gaussian .ply not found: {path}")
    data = path.read_bytes()
    note_input(path, data)
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        raise FileFormatError(f"{path} is not a PLY file (no 'ply' magic / 'end_header')")
    header = data[:end].decode("ascii", errors="replace").splitlines()
    if "format binary_little_endian 1.0" not in header:
        raise FileFormatError(f"{path}: only binary_little_endian PLY is supported")
    n, names = None, []
    for line in header:
        parts = line.split()
        if parts[:2] == ["element", "vertex"]:
            n = int(parts[2])
        elif parts[:1] == ["element"] and n is not None:
            raise FileFormatError(f"{path}: unexpected element after vertex: {line!r}")
        elif parts[:1] == ["property"]:
            if parts[1] != "float":
                raise FileFormatError(f"{path}: property {parts[-1]} is {parts[1]}, expected float")
            names.append(parts[2])
    if n is None:
        raise FileFormatError(f"{path}: no 'element vertex' in the header")
    n_rest = sum(1 for name in names if name.startswith("f_rest_"))
    degree = sh_degree_from_bases(n_rest // 3 + 1)
    expected = ply_property_names(degree)
    missing = [e for e in expected if e not in names]
    if missing:
        raise FileFormatError(f"{path}: missing 3DGS properties {missing[:5]}")
    body = data[end + len(b"end_header\n"):]
    if len(body) < 4 * n * len(names):
        raise FileFormatError(f"{path}: truncated ({len(body)} bytes for {n} x {len(names)} "
                              "floats)")
    table = np.frombuffer(body[: 4 * n * len(names)], dtype="<f4").reshape(n, len(names))
    bad = ~np.isfinite(table)
    if bad.any():  # a NaN mean or scale renders nothing useful and breaks every box after it
        per = bad.sum(0)
        which = ", ".join(f"{names[i]} ({int(per[i])})" for i in np.flatnonzero(per)[:5])
        raise FileFormatError(f"Gaussian .ply {path}: {int(bad.any(1).sum())} of {n} Gaussians "
                              f"hold NaN or infinite values (property (count): {which}): "
                              "refused; re-run stages.fit_gaussians for this object")
    col = {name: i for i, name in enumerate(names)}

    def take(keys: list[str]) -> torch.Tensor:
        return torch.from_numpy(table[:, [col[k] for k in keys]].astype(np.float32).copy())

    k = num_sh_bases(degree)
    dc = take(["f_dc_0", "f_dc_1", "f_dc_2"])
    rest = take([f"f_rest_{i}" for i in range(3 * (k - 1))]).reshape(n, 3, k - 1).transpose(1, 2)
    return Gaussians(means=take(["x", "y", "z"]), quats=take([f"rot_{i}" for i in range(4)]),
                     log_scales=take([f"scale_{i}" for i in range(3)]),
                     opacity_logits=take(["opacity"])[:, 0],
                     sh=torch.cat([dc[:, None, :], rest], dim=1))


def bounding_sphere(g: Gaussians, min_opacity: float = 0.0) -> tuple[np.ndarray, float]:
    """Centre [3] (bounding-box centre of the means) and radius (mm) of the Gaussians whose
    opacity exceeds ``min_opacity`` (all of them if none does)."""
    keep = g.opacities.detach() > min_opacity
    m = g.means.detach()[keep] if bool(keep.any()) else g.means.detach()
    m = m.double().cpu().numpy()
    centre = 0.5 * (m.min(0) + m.max(0))
    return centre, float(np.linalg.norm(m - centre, axis=1).max())
