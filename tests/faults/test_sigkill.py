"""A stage killed with SIGKILL mid-run: the re-run resumes the units that were finished (not
redone: same files, same times) and ends with exactly the output of an uninterrupted run."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from stages import propose
from tests.faults.conftest import DS, fresh_copy, load, overrides

REPO = Path(__file__).resolve().parents[2]
N_SCENES = 12  # copies of the two tiny scenes: enough units that the kill lands mid-run


def more_scenes(root: Path) -> None:
    """Scenes 3..N_SCENES as copies of scenes 1 and 2 (same images, so the same proposals)."""
    targets = json.loads((root / "test_targets_bop24.json").read_text())
    for sid in range(3, N_SCENES + 1):
        src = 1 + (sid - 1) % 2
        shutil.copytree(root / "test" / f"{src:06d}", root / "test" / f"{sid:06d}")
        targets += [{"scene_id": sid, "im_id": t["im_id"]} for t in targets
                    if t["scene_id"] == src]
    (root / "test_targets_bop24.json").write_text(json.dumps(targets))


def table(path: Path, scene_id: int | None = None) -> pd.DataFrame:
    df = pd.read_parquet(path).drop(columns=["time_s"])  # seconds differ run to run
    if scene_id is not None:
        df["scene_id"] = scene_id
    return df.reset_index(drop=True)


def test_sigkilled_propose_resumes_and_ends_as_an_uninterrupted_run(tiny, baseline, tmp_path):
    d = fresh_copy(tiny, tmp_path, with_descriptors=False)
    more_scenes(d["root"])
    pdir = d["out"] / DS / "proposals" / "classical"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "stages.propose", *overrides(d["out"])],
                            cwd=REPO, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while not list(pdir.glob("scene_*.parquet")):
            assert proc.poll() is None, "propose ended before its first unit"
            assert time.monotonic() < deadline, "no unit finished within 60 s"
            time.sleep(0.002)
        proc.send_signal(signal.SIGKILL)
    finally:
        proc.wait(10)
    assert proc.returncode == -signal.SIGKILL
    before = {p.name: p.stat().st_mtime_ns for p in pdir.glob("scene_*.parquet")}
    assert 1 <= len(before) < N_SCENES  # killed mid-run
    assert not (pdir / "report.json").exists()  # the killed run wrote no report

    assert propose.main(overrides(d["out"])) == 0
    rep = load(pdir / "report.json")
    assert sorted(f"{k}.parquet" for k in rep["resumed"]) == sorted(before)
    assert len(rep["done"]) == N_SCENES - len(before) and rep["n_failed"] == 0
    after = {p.name: p.stat().st_mtime_ns for p in pdir.glob("scene_*.parquet")}
    assert {k: after[k] for k in before} == before  # finished units were not redone
    assert len(after) == N_SCENES
    # the same proposals as an uninterrupted run (scene k is a copy of scene 1 or 2)
    base = baseline["dir"]["out"] / DS / "proposals" / "classical"
    for sid in range(1, N_SCENES + 1):
        src = 1 + (sid - 1) % 2
        pd.testing.assert_frame_equal(table(pdir / f"scene_{sid:06d}.parquet"),
                                      table(base / f"scene_{src:06d}.parquet", sid))
