"""Results-file validation as the BOP toolkit does it, with clear errors."""

from __future__ import annotations

import gzip
import json

import pytest

from pipeline.metrics.results import (
    ResultsFormatError,
    average_time_per_image,
    load_results_json,
    parse_result_filename,
    validate_results,
)
from pipeline.utils.files import FileFormatError


def rec(**kw):
    r = {"scene_id": 1, "image_id": 0, "category_id": 3, "score": 0.5,
         "bbox": [1.0, 2.0, 3.0, 4.0], "time": 0.25}
    r.update(kw)
    return r


def test_valid_records_give_per_image_times():
    times, ok = validate_results([rec(), rec(image_id=1, time=0.75), rec(time=0.2505)])
    assert ok and times == {(1, 0): 0.25, (1, 1): 0.75}
    assert average_time_per_image(times, ok) == pytest.approx(0.5)


@pytest.mark.parametrize("bad, words", [
    (rec(score=1), "score must be a float"),
    (rec(scene_id=1.0), "scene_id must be an int"),
    (rec(image_id="3"), "image_id must be an int"),
    (rec(category_id=True), "category_id must be an int"),
    ({k: v for k, v in rec().items() if k != "score"}, "score key missing"),
    ({k: v for k, v in rec().items() if k != "bbox"}, "bbox key missing"),
    (rec(bbox=(1, 2, 3, 4)), "bbox must be a list"),
    (rec(bbox=[1, 2, 3]), "bbox must be 4 finite numbers"),
    (rec(bbox=[1, 2, -3, 4]), "w, h >= 0"),
    (rec(score=float("nan")), "score must be finite"),
    (rec(time="0.1"), "time must be a finite float or int"),
    ([1, 2], "not a JSON object"),
])
def test_malformed_record_is_named(bad, words):
    with pytest.raises(ResultsFormatError) as e:
        validate_results([rec(), bad, rec()], "x.json")
    msg = str(e.value)
    assert "x.json" in msg and "record 1" in msg and words in msg


def test_error_lists_the_first_bad_records_only():
    recs = [rec(score=1) for _ in range(50)]
    with pytest.raises(ResultsFormatError) as e:
        validate_results(recs)
    msg = str(e.value)
    assert "50 of 50 records" in msg and "record 9:" in msg and "record 10:" not in msg
    assert isinstance(e.value, FileFormatError)


def test_inconsistent_time_of_an_image_is_an_error():
    with pytest.raises(ResultsFormatError, match=r"scene 1 image 0: time 0.3 != 0.25"):
        validate_results([rec(), rec(time=0.3)])
    # within the tolerance (1 ms) is fine; the tolerance is configurable
    validate_results([rec(), rec(time=0.2509)])
    with pytest.raises(ResultsFormatError):
        validate_results([rec(), rec(time=0.2509)], time_tolerance_s=1e-4)


def test_empty_and_non_list_files_are_errors():
    with pytest.raises(ResultsFormatError, match="empty results"):
        validate_results([])
    with pytest.raises(ResultsFormatError, match="expected a JSON list"):
        validate_results({"a": 1})


def test_missing_or_negative_time_makes_times_unavailable():
    r = rec()
    del r["time"]
    times, ok = validate_results([rec(image_id=1), r])
    assert not ok and average_time_per_image(times, ok) == -1.0
    times, ok = validate_results([rec(time=-1.0)])
    assert not ok and average_time_per_image(times, ok) == -1.0


def test_file_name_convention():
    n = parse_result_filename("/x/gfreedet-sam_hopev2-test.json")
    assert (n.method, n.dataset, n.split, n.split_type) == ("gfreedet-sam", "hopev2", "test",
                                                             None)
    n = parse_result_filename("cnos_hot3d-test-quest3.json.gz")
    assert (n.dataset, n.split, n.split_type) == ("hot3d", "test", "quest3")
    n = parse_result_filename("gfreedet-classical_synth_hopev2-test.json")
    assert (n.method, n.dataset, n.split) == ("gfreedet-classical", "synth_hopev2", "test")
    for bad in ("results.json", "method_hopev2.json", "m_hopev2-test.csv", "hopev2-test.json"):
        with pytest.raises(ResultsFormatError, match="METHOD_DATASET-SPLIT"):
            parse_result_filename(bad)


def test_load_json_and_gzip(tmp_path):
    p = tmp_path / "m_d-test.json"
    p.write_text(json.dumps([rec()]))
    assert load_results_json(p) == [rec()]
    g = tmp_path / "m_d-test.json.gz"
    with gzip.open(g, "wt") as f:
        json.dump([rec()], f)
    assert load_results_json(g) == [rec()]
    bad = tmp_path / "m_e-test.json"
    bad.write_text("[{")
    with pytest.raises(ResultsFormatError, match=str(bad)):
        load_results_json(bad)
    with pytest.raises(ResultsFormatError, match="not found"):
        load_results_json(tmp_path / "none_x-test.json")
