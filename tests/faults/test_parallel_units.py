"""engine.workers: the per-unit stages run their units in spawned processes with the same
outputs, byte for byte, and the same report as one process; a failing unit stays isolated."""

import json
import shutil
from pathlib import Path

from .conftest import DS, bop_dir, overrides

FIT = ["fit=demo", "fit.iterations=12", "fit.log_every=0",
       "templates.level=0"]


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != "report.json"}


def test_fit_and_masks_with_two_workers_equal_one(tiny, tmp_path):
    from stages import fit_gaussians, onboard_masks

    got = {}
    for w in (1, 2):
        out = tmp_path / f"w{w}"
        shutil.copytree(tiny["root"], bop_dir(out))
        args = overrides(out, *FIT, f"engine.workers={w}", "fit.masks=gt")
        # the tiny dataset's 3 frames a sequence are too few for a visual hull: every unit
        # fails, in both runs alike (the factory and the failure path of the workers)
        onboard_masks.main(args)
        masks = json.loads((out / DS / "onboarding_masks" / "report.json").read_text())
        assert fit_gaussians.main(args) == 0
        rep = json.loads((out / DS / "gaussians" / "report.json").read_text())
        got[w] = (masks["failed"], _files(out / DS / "gaussians"), rep["done"], rep["failed"])
    assert got[1][0] == got[2][0] and len(got[2][0]) == 12
    assert got[1][1].keys() == got[2][1].keys()
    diff = [k for k in got[1][1] if got[1][1][k] != got[2][1][k] and not k.endswith(".json")]
    assert not diff, f"Gaussian objects differ between 1 and 2 workers: {diff}"
    assert got[1][2] == got[2][2] and len(got[2][2]) == 6 and got[2][3] == []


def test_a_failing_unit_in_a_worker_is_reported_as_in_one_process(tiny, tmp_path):
    from stages import fit_gaussians

    out = tmp_path / "bad"
    shutil.copytree(tiny["root"], bop_dir(out))
    seq = bop_dir(out) / "onboarding_static" / "obj_000002_up"
    shutil.rmtree(seq)
    shutil.rmtree(seq.with_name("obj_000002_down"))
    assert fit_gaussians.main(overrides(out, *FIT, "engine.workers=2",
                                        "fit.masks=gt")) == 0
    rep = json.loads((out / DS / "gaussians" / "report.json").read_text())
    assert [f["key"] for f in rep["failed"]] == ["obj_000002"]
    assert rep["done"] == [f"obj_{i:06d}" for i in (1, 3, 4, 5, 6)]


def test_workers_die_with_a_killed_stage(tiny, tmp_path):
    """SIGKILL of the stage process takes its spawned workers with it."""
    import os
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "kill"
    shutil.copytree(tiny["root"], bop_dir(out))
    args = overrides(out, "fit=demo", "fit.iterations=100000",
                     "fit.masks=gt", "engine.workers=2")
    p = subprocess.Popen([sys.executable, "-m", "stages.fit_gaussians", *args],
                         cwd=Path(__file__).resolve().parents[2], stderr=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL)

    def children() -> list[int]:
        r = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True)
        return [int(x) for x in r.stdout.split()]

    deadline = time.time() + 120
    while len(children()) < 2 and time.time() < deadline:  # the pool's workers (+ tracker)
        time.sleep(0.5)
    kids = children()
    assert len(kids) >= 2
    time.sleep(15)  # the workers past their start (imports) and into their first unit
    os.kill(p.pid, signal.SIGKILL)
    p.wait()

    def alive() -> list[int]:
        return [k for k in kids if os.path.exists(f"/proc/{k}") and
                "spawn_main" in Path(f"/proc/{k}/cmdline").read_text(errors="ignore")]

    deadline = time.time() + 30  # a worker still starting ends when it reaches its init
    while alive() and time.time() < deadline:
        time.sleep(0.5)
    assert not alive(), f"workers still running 30 s after the stage was killed: {alive()}"
