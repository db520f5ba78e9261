"""The run record's code digests: per stage from the DAG's vars, and which stages a commit
changed (``pipeline.nightly.record``)."""

from __future__ import annotations

import json

from pipeline.nightly import record
from pipeline.nightly.experiment import load_experiment, write_vars


def test_every_stage_of_the_dag_gets_its_code_digest(tmp_path):
    vars_path = write_vars(load_experiment("demo"), tmp_path / "experiment.yaml")
    codes = record.stage_code_digests(vars_path)
    assert {"propose@synth_hopev2-classical", "onboard_masks@synth_hopev2",
            "describe_templates@synth_hopev2-source0", "leaderboard",
            "match@synth_hot3d-oracle-source1"} <= set(codes)
    assert len(codes) == 52 and all(len(d) == 64 for d in codes.values())  # the demo's DAG
    # a segmenter is part of its propose stage's code, not of the others'
    assert codes["propose@synth_hopev2-classical"] != codes["propose@synth_hopev2-oracle"]
    assert codes["match@synth_hopev2-classical-source0"] == \
        codes["match@synth_hopev2-oracle-source0"]


def _manifest(run_id: str, commit: str, digests: dict) -> dict:
    return {"run_id": run_id, "code": {"commit": commit},
            "stages": {s: {"code_digest": d} for s, d in digests.items()}}


def test_history_tells_which_stages_a_commit_changed(tmp_path):
    runs = [_manifest("20261219T010000Z_aaa", "a" * 40, {"propose@x": "1", "match@x": "2"}),
            _manifest("20261219T020000Z_bbb", "b" * 40, {"propose@x": "1", "match@x": "2"}),
            _manifest("20261219T030000Z_ccc", "c" * 40, {"propose@x": "9", "match@x": "2",
                                                         "score@x": "3"})]
    for m in runs:
        (tmp_path / m["run_id"]).mkdir()
        (tmp_path / m["run_id"] / record.MANIFEST).write_text(json.dumps(m))
    hist = record.code_history(tmp_path)
    assert [h["stages"] for h in hist] == [[], [], ["propose@x", "score@x"]]
    assert hist[2]["since"] == "20261219T020000Z_bbb" and hist[0]["since"] is None
    assert record.last_with_code(tmp_path, "20261219T030000Z_ccc")["run_id"] == runs[1]["run_id"]
    assert record.changed_stages(runs[2], None)["stages"] == []
