"""The regression check says when it cannot decide, and a run with failures is no baseline
(issue 28, part 3): the ``ci`` experiment's 4 images gave a 16-point drop the interval
[-48.2, +0.0] and no flag, and a run with failed units became the next baseline."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

import pytest

from pipeline.nightly.regress import check_latest, check_runs
from pipeline.utils.files import FileFormatError

DS, METHOD = "synth_x", "gfreedet-classical"
BOX, FAR = [10.0, 10.0, 20.0, 20.0], [100.0, 100.0, 20.0, 20.0]
SETTINGS = {"margin_ap": 0.01, "time_ratio": 3.0, "n_boot": 500, "level": 0.95, "seed": 0}


def _run(runs: Path, run_id: str, n_images: int, missed: int, failures: int = 0) -> dict:
    """A complete run folder: one object per image, found in all but the first ``missed``."""
    d = runs / run_id
    (d / "gt").mkdir(parents=True)
    (d / "results").mkdir()
    (d / DS / "scores" / "classical").mkdir(parents=True)
    gt = {"images": [{"id": i + 1, "scene_id": 1, "im_id": i} for i in range(n_images)],
          "annotations": [{"id": i + 1, "image_id": i + 1, "category_id": 1, "bbox": BOX,
                           "area": 400.0, "iscrowd": 0, "ignore": False}
                          for i in range(n_images)],
          "categories": [{"id": 1, "name": "1"}]}
    res = [{"scene_id": 1, "image_id": i, "category_id": 1, "bbox": FAR if i < missed else BOX,
            "score": 0.9, "time": -1} for i in range(n_images)]
    (d / "gt" / f"{DS}.json.gz").write_bytes(gzip.compress(json.dumps(gt).encode()))
    name = f"{METHOD}_{DS}-test.json"
    (d / "results" / f"{name}.gz").write_bytes(gzip.compress(json.dumps(res).encode()))
    ap = 1.0 - missed / n_images
    (d / DS / "scores" / "classical" / "scores.json").write_text(json.dumps(
        {"AP": ap, "pipeline_failures": {"match": failures}}))
    entry = {"dataset": DS, "method": METHOD, "segmentor": "classical", "source": "static",
             "descriptor": "classical", "run": "classical", "split": "test",
             "scores": f"{DS}/scores/classical/scores.json", "results": f"results/{name}.gz",
             "pipeline_failures": {"match": failures}}
    man = {"run_id": run_id, "status": "complete", "started_utc": run_id,
           "experiment": {"name": "ci", "overrides": [], "resolved": {"regression": SETTINGS}},
           "scored": [entry],
           "failures": {"dag": None, "scored": ({f"{DS}/{METHOD}": {"match": failures}}
                                                if failures else {})}}
    (d / "manifest.json").write_text(json.dumps(man))
    return {**man, "_dir": str(d)}


def test_too_few_images_is_undecided_not_ok(tmp_path):
    base = _run(tmp_path, "r1", 4, missed=0)
    run = _run(tmp_path, "r2", 4, missed=1)  # a quarter of the images lost: a big drop
    row = check_runs(run, base, SETTINGS).rows[0]
    assert row.delta < -0.15 and row.hi >= 0  # the interval reaches zero: never flagged
    assert not row.flag_ap
    assert row.undecided and "too few" in row.note
    chk = check_runs(run, base, SETTINGS)
    assert chk.failing() == chk.rows  # --fail-on-regression fails on it
    assert "UNDECIDED" in chk.summary() and " ok " not in chk.summary()


def test_enough_images_flag_a_drop_and_pass_no_change(tmp_path):
    base = _run(tmp_path, "r1", 40, missed=0)
    worse = _run(tmp_path, "r2", 40, missed=20)
    same = _run(tmp_path, "r3", 40, missed=0)
    row = check_runs(worse, base, SETTINGS).rows[0]
    assert row.flag_ap and row.hi < 0 and not row.undecided
    row = check_runs(same, base, SETTINGS).rows[0]
    assert not row.flag_ap and not row.undecided and row.delta == 0
    assert check_runs(same, base, SETTINGS).failing() == []


def test_a_run_with_failures_is_no_baseline(tmp_path):
    outputs = tmp_path / "outputs"
    runs = outputs / "runs"
    _run(runs, "20260101T000001Z_a", 40, missed=0)
    _run(runs, "20260101T000002Z_b", 40, missed=30, failures=3)  # failed units: no bar
    _run(runs, "20260101T000003Z_c", 40, missed=20)
    chk = check_latest(outputs, "ci")
    assert chk.baseline_id == "20260101T000001Z_a"
    assert chk.rows[0].flag_ap  # against the clean run, the drop shows
    with pytest.raises(FileFormatError, match="no baseline: its stages failed"):
        check_latest(outputs, "ci", baseline="20260101T000002Z_b")
