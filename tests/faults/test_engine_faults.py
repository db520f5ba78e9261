"""Sub-unit faults in the engine: skipped items are recorded, persisted, resumed, counted."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pipeline.engine import run_units, skip_item
from pipeline.engine.unit_record import SKIP_DIR
from pipeline.metrics.evaluate import problems_of_reports
from pipeline.utils.files import FileFormatError, write_json


def _scene_work(out: Path, bad: dict[str, set[int]], calls: list[str]):
    """A unit = a 'scene' of 3 'images'; images listed in ``bad`` raise and are skipped."""

    def work(key: str) -> None:
        calls.append(key)
        done = []
        for im in range(3):
            try:
                if im in bad.get(key, set()):
                    raise FileFormatError(f"image {out / key / f'{im:06d}.png'} could not be "
                                          "decoded")
                done.append(im)
            except FileFormatError as e:
                skip_item(f"im_{im:06d}", e)
        write_json(out / f"{key}.json", {"images": done})

    return work


def test_skipped_items_are_reported_persisted_and_resumed(tmp_path: Path):
    calls: list[str] = []
    work = _scene_work(tmp_path, {"scene_000001": {1}}, calls)
    done = lambda k: (tmp_path / f"{k}.json").is_file()  # noqa: E731
    rep = run_units("propose", ["scene_000001", "scene_000002"], work, is_done=done,
                    progress=False, record_dir=tmp_path)
    assert rep.ok and rep.done == ["scene_000001", "scene_000002"]
    assert [(s.unit, s.item, s.error) for s in rep.skipped] == [
        ("scene_000001", "im_000001", "FileFormatError")]
    assert "000001.png could not be decoded" in rep.skipped[0].message
    d = rep.to_dict()
    # backward compatible keys, plus the skipped items and their reasons
    assert d["n_failed"] == 0 and d["n_done"] == 2 and d["n_skipped"] == 1
    assert d["skipped_by_reason"] == {"FileFormatError": 1}
    assert d["skipped"][0]["unit"] == "scene_000001" and d["skipped"][0]["item"] == "im_000001"
    # the rest of the scene was done
    assert json.loads((tmp_path / "scene_000001.json").read_text())["images"] == [0, 2]
    # re-run: nothing redone, the skip is still reported (read back from the unit's record)
    calls.clear()
    rep2 = run_units("propose", ["scene_000001", "scene_000002"], work, is_done=done,
                     progress=False, record_dir=tmp_path)
    assert calls == [] and rep2.resumed == ["scene_000001", "scene_000002"]
    assert rep2.to_dict()["skipped"] == d["skipped"]


def test_unit_killed_after_a_skip_starts_from_a_clean_record(tmp_path: Path):
    # a run killed inside scene_000001 left its skip record but no output: the unit is redone
    # and its old record does not add to the new one
    rec = tmp_path / SKIP_DIR / "scene_000001.json"
    write_json(rec, [{"unit": "scene_000001", "item": "im_000000", "error": "X",
                      "message": "stale"}])
    calls: list[str] = []
    rep = run_units("propose", ["scene_000001"], _scene_work(tmp_path, {}, calls),
                    is_done=lambda k: (tmp_path / f"{k}.json").is_file(), progress=False,
                    record_dir=tmp_path)
    assert calls == ["scene_000001"] and rep.skipped == [] and not rec.exists()


def test_failed_unit_does_not_count_its_skips_twice(tmp_path: Path):
    def work(key: str) -> None:
        skip_item("im_000000", ValueError("bad image"))
        raise FileFormatError(f"{tmp_path / 'scene_gt.json'} is not valid JSON")

    rep = run_units("match", ["scene_000001"], work, progress=False, record_dir=tmp_path)
    assert rep.skipped == [] and rep.failed[0].error == "FileFormatError"
    assert "scene_gt.json is not valid JSON" in rep.failed[0].message
    assert not (tmp_path / SKIP_DIR / "scene_000001.json").exists()


def test_skip_item_outside_run_units_is_an_error():
    with pytest.raises(RuntimeError, match="outside run_units"):
        skip_item("im_000000", "x")


def test_score_counts_skipped_items_with_failed_units(tmp_path: Path):
    rep = run_units("propose", ["scene_000001", "scene_000002"],
                    _scene_work(tmp_path / "w", {"scene_000002": {0, 2}}, []), progress=False)
    write_json(tmp_path / "ds" / "proposals" / "classical" / "report.json", rep.to_dict())
    write_json(tmp_path / "ds" / "results" / "m" / "report.json",  # an old-style report
               {"stage": "match", "n_failed": 1})
    probs = problems_of_reports([tmp_path / "ds" / "proposals" / "classical" / "report.json",
                                 tmp_path / "ds" / "results" / "m" / "report.json"])
    assert {k: v["failed_units"] + v["skipped_items"] for k, v in probs.items()} == {
        "propose": 2, "match": 1}
    assert probs["propose"] == {"failed_units": 0, "skipped_items": 2,
                                "skipped_by_reason": {"FileFormatError": 2}}
    assert probs["match"]["failed_units"] == 1 and probs["match"]["skipped_items"] == 0
