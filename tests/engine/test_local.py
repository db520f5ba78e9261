from pathlib import Path

import pytest

from pipeline.engine import run_units
from pipeline.utils.files import write_json


def test_run_units_records_failures_and_goes_on(tmp_path: Path):
    def work(key: str) -> None:
        if key == "b":
            raise ValueError("bad unit b")
        write_json(tmp_path / f"{key}.json", {"key": key})

    report = run_units("demo", ["a", "b", "c"], work, progress=False)
    assert report.done == ["a", "c"]
    assert [f.key for f in report.failed] == ["b"]
    assert report.failed[0].error == "ValueError"
    assert "bad unit b" in report.failed[0].message
    d = report.to_dict()
    assert d["n_done"] == 2 and d["n_failed"] == 1 and not report.ok


def test_run_units_resumes_without_redoing_finished_units(tmp_path: Path):
    calls: list[str] = []

    def work(key: str) -> None:
        calls.append(key)
        write_json(tmp_path / f"{key}.json", {"key": key})

    def is_done(key: str) -> bool:
        return (tmp_path / f"{key}.json").exists()

    write_json(tmp_path / "a.json", {"key": "a"})  # finished by an earlier, interrupted run
    report = run_units("demo", ["a", "b"], work, is_done=is_done, progress=False)
    assert calls == ["b"]
    assert report.resumed == ["a"] and report.done == ["b"]


def test_fail_fast_reraises():
    def work(key: str) -> None:
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        run_units("demo", ["a"], work, fail_fast=True, progress=False)


def test_exit_code_fails_the_stage_only_when_strict_or_nothing_finished():
    from pipeline.engine import RunReport, UnitFailure

    fail = UnitFailure("b", "ValueError", "bad")
    assert RunReport("s", done=["a"]).exit_code() == 0
    assert RunReport("s", done=["a"], failed=[fail]).exit_code() == 0  # the DAG goes on
    assert RunReport("s", resumed=["a"], failed=[fail]).exit_code() == 0
    assert RunReport("s", done=["a"], failed=[fail]).exit_code(strict=True) == 1
    assert RunReport("s", failed=[fail]).exit_code() == 1  # nothing for later stages


def test_workers_get_the_longest_units_first_and_report_in_key_order(tmp_path: Path,
                                                                     monkeypatch):
    """cost= hands pending units to the pool longest first (ties in key order); finished
    units are not handed out again; without cost, key order."""
    import pipeline.engine.pool as pool
    from pipeline.engine import RunReport

    handed = []

    def fake_pool(stage, keys, pending, factory, workers, **kw):
        handed.append(list(pending))
        return RunReport(stage=stage, done=list(keys))

    monkeypatch.setattr(pool, "run_units_pool", fake_pool)
    size = {"a": 1, "b": 5, "c": 3, "d": 5, "e": 0}
    done = {"c"}
    kw = dict(workers=2, factory=("x:y", []), is_done=lambda k: k in done)
    run_units("s", list(size), lambda k: None, cost=size.get, **kw)
    run_units("s", list(size), lambda k: None, **kw)
    assert handed == [["b", "d", "a", "e"], ["a", "b", "d", "e"]]
