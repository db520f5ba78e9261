"""The Gaussian object file (stage ``fit_gaussians`` -> ``render_templates``): 3DGS ``.ply``.

The layout of the original 3DGS code (viewers open it): vertex properties
``x y z nx ny nz f_dc_0..2 f_rest_0..(3 (K - 1) - 1) opacity scale_0..2 rot_0..3``, float32,
binary little endian; ``f_rest`` is channel-major (all R coefficients, then G, then B), opacity
is the logit and scales are logs, exactly as 3DGS stores them (``pipeline.gaussians.model``:
what they mean). ``Gaussians`` is the object in memory: the fit (``pipeline.gaussians``) makes
it, the template renderer (``pipeline.render``) reads it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import torch

from pipeline.utils.files import FileFormatError, atomic_write
from pipeline.utils.inputs import note_input


def num_sh_bases(degree: int) -> int:
    """K = (degree + 1)^2."""
    return (degree + 1) ** 2


def sh_degree_from_bases(k: int) -> int:
    d = int(round(math.sqrt(k))) - 1
    if (d + 1) ** 2 != k:
        raise ValueError(f"{k} SH coefficients per channel is not a square (d + 1)^2")
    return d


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


def gaussians_ply_properties(sh_degree: int) -> list[str]:
    """Vertex property names of the 3DGS layout for ``sh_degree``."""
    n_rest = 3 * (num_sh_bases(sh_degree) - 1)
    return (["x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2"]
            + [f"f_rest_{i}" for i in range(n_rest)]
            + ["opacity", "scale_0", "scale_1", "scale_2", "rot_0", "rot_1", "rot_2", "rot_3"])


def gaussians_to_array(g: Gaussians) -> np.ndarray:
    """[N, P] float32 table in the order of ``gaussians_ply_properties``."""
    n, k = g.n, g.sh.shape[1]
    sh = g.sh.detach().float().cpu()
    rest = sh[:, 1:, :].transpose(1, 2).reshape(n, 3 * (k - 1))  # channel-major, as 3DGS
    cols = [g.means.detach().float().cpu(), torch.zeros(n, 3), sh[:, 0, :], rest,
            g.opacity_logits.detach().float().cpu()[:, None], g.log_scales.detach().float().cpu(),
            g.quats.detach().float().cpu()]
    return torch.cat(cols, dim=1).numpy().astype(np.float32)


def write_gaussians_ply(path: str | Path, g: Gaussians) -> Path:
    """Write ``g`` as a binary little-endian 3DGS ``.ply`` (atomic)."""
    names = gaussians_ply_properties(g.sh_degree)
    table = gaussians_to_array(g)
    header = "ply\nformat binary_little_endian 1.0\n" f"element vertex {g.n}\n"
    header += "".join(f"property float {name}\n" for name in names) + "end_header\n"

    def _w(tmp: Path) -> None:
        with open(tmp, "wb") as f:
            f.write(header.encode("ascii"))
            f.write(np.ascontiguousarray(table, dtype="<f4").tobytes())

    return atomic_write(path, _w)


def read_gaussians_ply(path: str | Path) -> Gaussians:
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
    expected = gaussians_ply_properties(degree)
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
