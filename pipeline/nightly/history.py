"""``outputs/history.parquet``: one row per run x dataset x method x metric.

Columns: ``run_id, utc, commit, dirty, experiment, overrides, status, dataset, method,
segmentor, source, descriptor, metric, value``; metrics ``AP, AP50, AP75, AR100`` (fractions,
as BOP reports them), ``s_per_image`` (the match stage's measured mean, -1 unknown) and
``failures`` (units and items the stages recorded as failed). Only complete runs are
appended: a failed or interrupted run's score files may be an earlier run's.

Appending is atomic and safe for concurrent runs: an exclusive ``flock`` on
``history.parquet.lock`` serialises read-concatenate-write, the new table is written to a
temporary file in the same folder and renamed over the old one, so a reader sees the old or
the new file, never half of one, and two runs finishing together both land.
"""

from __future__ import annotations

import fcntl
import os
import tempfile
from collections.abc import Iterable, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pandas as pd

from pipeline.utils.files import FileFormatError

COLUMNS = ("run_id", "utc", "commit", "dirty", "experiment", "overrides", "status", "dataset",
           "method", "segmentor", "source", "descriptor", "metric", "value")
METRICS = ("AP", "AP50", "AP75", "AR100", "s_per_image", "failures")


@contextmanager
def locked(path: Path):
    """Exclusive lock on ``<path>.lock`` for the duration of the block."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(str(path) + ".lock", "a+") as f:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f.fileno(), fcntl.LOCK_UN)


def read_history(path: Path) -> pd.DataFrame:
    """The history table (empty with the columns when the file does not exist)."""
    if not path.is_file():
        return pd.DataFrame({c: pd.Series(dtype="object") for c in COLUMNS})
    try:
        return pd.read_parquet(path)
    except Exception as e:  # pyarrow raises several types for a damaged file
        raise FileFormatError(f"{path}: not a readable parquet file ({type(e).__name__}: "
                              f"{' '.join(str(e).split())[:200]}); move it away to start a "
                              "new history") from e


def append_rows(path: Path, rows: Iterable[Mapping[str, Any]]) -> int:
    """Append ``rows`` (dicts with ``COLUMNS``) atomically; returns the table's new length."""
    new = pd.DataFrame([{c: r.get(c) for c in COLUMNS} for r in rows], columns=list(COLUMNS))
    new["value"] = new["value"].astype(float)
    with locked(path):
        old = read_history(path)
        table = new if old.empty else pd.concat([old, new], ignore_index=True)
        table["dirty"] = table["dirty"].astype("boolean")
        fd, tmp = tempfile.mkstemp(prefix=".history.", suffix=".parquet", dir=path.parent)
        os.close(fd)
        try:
            table.to_parquet(tmp, index=False)
            with open(tmp, "rb") as f:
                os.fsync(f.fileno())
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    return len(table)


def rows_of_run(manifest: Mapping[str, Any], metrics: Mapping[tuple[str, str], Mapping[str, Any]]
                ) -> list[dict[str, Any]]:
    """History rows of one run: ``metrics[(dataset, method)]`` = entry with the metric values
    plus ``segmentor``, ``source``, ``descriptor``."""
    base = {"run_id": manifest["run_id"], "utc": manifest["started_utc"],
            "commit": manifest["code"]["commit"], "dirty": manifest["code"]["dirty"],
            "experiment": manifest["experiment"]["name"],
            "overrides": " ".join(manifest["experiment"].get("overrides", [])),
            "status": manifest["status"]}
    rows = []
    for (ds, method), m in sorted(metrics.items()):
        for k in METRICS:
            if m.get(k) is None:
                continue
            rows.append({**base, "dataset": ds, "method": method, "segmentor": m["segmentor"],
                         "source": m["source"], "descriptor": m["descriptor"], "metric": k,
                         "value": float(m[k])})
    return rows
