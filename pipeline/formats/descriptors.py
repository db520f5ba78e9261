"""The template descriptor parquet (stage ``describe_templates`` -> ``match``).

Path: ``outputs/<ds>/descriptors/<descriptor>/<source>/templates.parquet``.

Columns (docs/ARCHITECTURE.md): ``obj_id:int, template_id:int, R:list<float>[9],
t_mm:list<float>[3], cls:list<float>[D], patches:binary (float16 [P, Dp] row-major),
valid:binary (bool [P])``, plus ``dim:int, n_patches:int`` and ``patch_dim:int`` (Dp; equal
to D for ViTs, different for the classical descriptor; an addition to the contract).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.utils.files import FileFormatError, atomic_write
from pipeline.utils.inputs import note_input

DESCRIPTOR_COLUMNS = ("obj_id", "template_id", "R", "t_mm", "cls", "patches", "valid", "dim",
                      "n_patches", "patch_dim")


def descriptor_rows(obj_id: int, template_ids, Rs, ts, cls: np.ndarray, patches: np.ndarray,
                  valid: np.ndarray) -> list[dict]:
    """Rows for one object: cls [T, D], patches [T, P, Dp], valid [T, P]."""
    rows = []
    for i, tid in enumerate(template_ids):
        rows.append(dict(
            obj_id=int(obj_id), template_id=int(tid),
            R=[float(v) for v in np.asarray(Rs[i]).reshape(9)],
            t_mm=[float(v) for v in np.asarray(ts[i]).reshape(3)],
            cls=[float(v) for v in cls[i]],
            patches=np.ascontiguousarray(patches[i], dtype=np.float16).tobytes(),
            valid=np.ascontiguousarray(valid[i], dtype=bool).tobytes(),
            dim=int(cls.shape[1]), n_patches=int(patches.shape[1]),
            patch_dim=int(patches.shape[2])))
    return rows


def write_descriptor_table(path: str | Path, df_or_rows) -> Path:
    """Write descriptor rows (or a table), sorted by (obj_id, template_id), atomically."""
    df = df_or_rows if isinstance(df_or_rows, pd.DataFrame) else pd.DataFrame(
        df_or_rows, columns=list(DESCRIPTOR_COLUMNS))
    df = df.sort_values(["obj_id", "template_id"], kind="stable").reset_index(drop=True)
    return atomic_write(path, lambda tmp: df.to_parquet(tmp, index=False))


def read_descriptor_table(path: str | Path) -> pd.DataFrame:
    """The table of a descriptor parquet, its columns checked."""
    path = Path(path)
    if not path.is_file():
        raise FileFormatError(f"template descriptors not found: {path} "
                              "(run stages.describe_templates first)")
    note_input(path)
    df = pd.read_parquet(path)
    missing = [c for c in DESCRIPTOR_COLUMNS if c not in df.columns]
    if missing:
        raise FileFormatError(f"template descriptor file {path} lacks columns {missing}")
    if len(df) == 0:
        raise FileFormatError(f"template descriptor file {path} has no rows")
    return df


def decode_descriptor_arrays(df: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """cls float32 [T, D], patches float16 [T, P, Dp], valid bool [T, P] of a table."""
    d, p, dp = int(df["dim"].iloc[0]), int(df["n_patches"].iloc[0]), int(df["patch_dim"].iloc[0])
    cls = np.stack([np.asarray(v, np.float32) for v in df["cls"]]).reshape(-1, d)
    patches = np.stack([np.frombuffer(b, np.float16).reshape(p, dp) for b in df["patches"]])
    valid = np.stack([np.frombuffer(b, bool).reshape(p) for b in df["valid"]])
    return cls, patches, valid
