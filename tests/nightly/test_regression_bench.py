"""``bench/bench_regression_power.py`` gives the nightly check's two verdicts on a constructed
case: an unchanged rerun reads PASS, one object of three dropped reads REGRESSION (issue 37,
part 3); and its ``drop`` removes exactly the proposals of the named objects."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.bench_script import load_script

DS, METHOD = "synth_x", "cnos-oracle"
SETTINGS = {"regression": {"margin_ap": 0.01, "time_ratio": 1.5, "n_boot": 300, "level": 0.95,
                           "seed": 0}}
BOXES = {1: [10.0, 10.0, 40.0, 40.0], 2: [100.0, 10.0, 40.0, 40.0], 3: [10.0, 100.0, 40.0, 40.0]}


@pytest.fixture(scope="module")
def bench():
    return load_script("bench/bench_regression_power.py")


def _gt(n_images: int) -> dict:
    anns = [{"id": 3 * i + k, "image_id": i + 1, "category_id": k, "bbox": BOXES[k],
             "area": 1600.0, "iscrowd": 0, "ignore": False}
            for i in range(n_images) for k in BOXES]
    return {"images": [{"id": i + 1, "scene_id": 1, "im_id": i} for i in range(n_images)],
            "annotations": anns, "categories": [{"id": k, "name": str(k)} for k in BOXES]}


def _results(path: Path, n_images: int, drop: int | None = None, first: int | None = None
             ) -> Path:
    """Every object found, object 1 missed in every fifth image; ``drop``: not that object
    (in the ``first`` images only, when given)."""
    recs = [{"scene_id": 1, "image_id": i, "category_id": k,
             "bbox": [200.0, 200.0, 40.0, 40.0] if (k == 1 and i % 5 == 0) else BOXES[k],
             "score": 0.5 + 0.01 * (i % 7), "time": 0.2}
            for i in range(n_images) for k in BOXES
            if k != drop or (first is not None and i >= first)]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(recs))
    return path


def test_rerun_passes_and_a_dropped_object_is_a_regression(bench, tmp_path):
    n = 60
    gt = _gt(n)
    base = _results(tmp_path / "a" / f"{METHOD}_{DS}-test.json", n)
    rerun = _results(tmp_path / "b" / f"{METHOD}_{DS}-test.json", n)
    dropped = _results(tmp_path / "c" / f"{METHOD}_{DS}-test.json", n, drop=3)
    same = bench.check_case(tmp_path / "work", "rerun", DS, METHOD, gt, base, rerun, "x",
                            SETTINGS)
    assert same["verdict"] == "PASS" and same["delta"] == 0 and same["n_images"] == n
    assert same["time_ratio"] == pytest.approx(1.0) and not same["slower"]
    worse = bench.check_case(tmp_path / "work", "drop", DS, METHOD, gt, base, dropped, "x",
                             SETTINGS)
    assert worse["verdict"] == "REGRESSION" and "REGRESSION" in worse["summary"]
    assert worse["delta"] == pytest.approx(-1 / 3)  # object 3 (AP 1.0) of three: lost
    assert worse["hi"] < 0
    from pipeline.nightly.__main__ import main  # the nightly command on the same folders

    common = ["--report-only", "--fail-on-regression", "--no-report", "--outputs-root"]
    assert main([*common, str(tmp_path / "work" / "rerun")]) == 0
    assert main([*common, str(tmp_path / "work" / "drop")]) == 1
    table = bench.format_table([same, worse])
    assert "| rerun |" in table and "PASS" in table and "REGRESSION" in table


def test_a_few_images_read_undecided_not_pass(bench, tmp_path):
    n = 4  # object 2 lost in one image of four: a big drop that resamples without it hide
    gt = _gt(n)
    base = _results(tmp_path / "a" / f"{METHOD}_{DS}-test.json", n)
    run = _results(tmp_path / "b" / f"{METHOD}_{DS}-test.json", n, drop=2, first=1)
    assert bench.check_case(tmp_path / "w", "few", DS, METHOD, gt, base, run, "x",
                            SETTINGS)["verdict"] == "UNDECIDED"


class _Gt:
    """``BopDataset.gt`` of one image: two instances, objects 5 and 7."""

    def gt(self, scene_id: int, im_id: int):
        from pipeline.bop.dataset import GtInstance

        assert (scene_id, im_id) == (1, 0)
        return [GtInstance(0, 5, None, None, {"bbox_visib": [0, 0, 10, 10]}),
                GtInstance(1, 7, None, None, {"bbox_visib": [50, 50, 20, 20]})]


def test_drop_removes_the_named_objects_proposals(bench, tmp_path):
    import pyarrow as pa
    import pyarrow.parquet as pq

    src = tmp_path / "props"
    src.mkdir()
    pq.write_table(pa.table({"scene_id": [1, 1, 1], "im_id": [0, 0, 0],
                             "bbox_x": [0.0, 50.0, 200.0], "bbox_y": [0.0, 50.0, 200.0],
                             "bbox_w": [11.0, 21.0, 5.0], "bbox_h": [11.0, 21.0, 5.0]}),
                   src / "scene_000001.parquet")
    (src / "report.json").write_text("{}")
    dst = tmp_path / "copy"
    n = bench.drop_proposals(src, dst, _Gt(), {7})
    assert n == {"kept": 2, "dropped": 1}
    assert pq.read_table(dst / "scene_000001.parquet").column("bbox_x").to_pylist() == [0.0,
                                                                                        200.0]
    assert (dst / "report.json").is_file()
    assert pq.read_table(src / "scene_000001.parquet").num_rows == 3  # the source untouched
    with pytest.raises(bench.FileFormatError, match="exists"):
        bench.drop_proposals(src, dst, _Gt(), {7})
