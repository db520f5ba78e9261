"""A run that does nothing changes nothing: re-running finished stages by hand leaves every
file of their outputs as it was (bytes and mtime), so ``dvc status`` stays clean."""

from pathlib import Path

import pytest

from .conftest import fresh_copy, infer


def _snapshot(root: Path) -> dict[str, tuple[int, bytes]]:
    return {str(p.relative_to(root)): (p.stat().st_mtime_ns, p.read_bytes())
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.mark.slow  # the stages twice on a copy of the tiny dataset
def test_rerun_on_finished_outputs_rewrites_no_file(tiny, tmp_path):
    d = fresh_copy(tiny, tmp_path)
    first = infer(d["out"])
    assert all(first[s]["rc"] == 0 for s in ("propose", "match", "score"))
    before = _snapshot(d["out"] / "synth_hopev2")
    infer(d["out"])
    after = _snapshot(d["out"] / "synth_hopev2")
    changed = sorted(k for k in before if before[k] != after.get(k))
    assert set(after) == set(before) and not changed, f"rewritten on a no-op run: {changed}"
