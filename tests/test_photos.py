"""``python -m stages.photos``: a folder of plain photos (the tiny demo dataset's test images
stripped to their rgb/ files alone) -> the same detections the propose + match stages give on
the dataset, a picture per image, a results file the toolkit's name rules parse, and the
leaderboard untouched."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from pipeline.bop import io
from pipeline.layout import Layout
from stages import photos
from tests.faults.conftest import BOP, DS, fresh_copy, infer, tiny  # noqa: F401 (fixture)
from tests.test_bop_names import toolkit_parse

ARGS = ["templates.source=cad", "descriptor=classical", "segmentor=classical",
        "matching.fixed_time=-1"]


def _strip(root: Path, dest: Path) -> dict[str, tuple[int, int]]:
    """Copy every test image (rgb/ files alone) into ``dest`` as ``<scene>_<im>.png``."""
    dest.mkdir()
    where = {}
    for p in sorted(root.glob("test/*/rgb/*.png")):
        name = f"{p.parent.parent.name}_{p.name}"
        shutil.copy(p, dest / name)
        where[name] = (int(p.parent.parent.name), int(p.stem))
    return where


@pytest.fixture(scope="module")
def run(tiny, tmp_path_factory):  # noqa: F811
    base = tmp_path_factory.mktemp("photos")
    d = fresh_copy(tiny, base)
    got = infer(d["out"], stages=("propose", "match"))
    where = _strip(d["root"], base / "my photos")
    board = d["out"] / "leaderboard.md"
    board.write_text("| the leaderboard |\n")
    rc = photos.main([str(base / "my photos"), "--objects", DS, "--name", "mine",
                      f"outputs_root={d['out']}", *ARGS])
    return d, got, where, rc, Layout.at(d["out"]).photos("mine")


@pytest.mark.slow  # the photos stages on real photos
def test_photos_give_the_stages_detections(run):
    d, got, where, rc, out = run
    assert rc == 0
    (res,) = out.glob("*-photos.json")
    assert toolkit_parse(res.name) == ("cnos-classical", BOP, "photos", None)
    recs = json.loads(res.read_text())
    images = json.loads((out / "images.json").read_text())["images"]
    assert [im["image_id"] for im in images] == list(range(len(where)))
    image_id = {where[Path(im["file"]).name]: im["image_id"] for im in images}
    # the propose + match stages on the dataset itself: the same records, image for image
    want = sorted([dict(r, scene_id=1, image_id=image_id[(r["scene_id"], r["image_id"])])
                   for r in got["results"]],
                  key=lambda r: (r["image_id"], -r["score"], r["category_id"],
                                 tuple(r["bbox"])))
    assert len(recs) > 0 and recs == want
    rep = json.loads((out / "report.json").read_text())
    assert rep["n_images"] == len(where) and rep["n_detections"] == len(recs)
    assert rep["objects"] == DS and rep["source"] == "cad"


@pytest.mark.slow  # the photos stages on real photos (shared run)
def test_a_picture_per_photo_with_the_boxes(run):
    d, _, where, _, out = run
    recs = json.loads(next(out.glob("*-photos.json")).read_text())
    names = sorted(where)
    pics = sorted(p.name for p in (out / "pictures").iterdir())
    assert pics == names  # <file stem>.png
    for k, n in enumerate(names):
        photo = io.read_image(Path(d["out"]) / "my photos" / n)
        pic = io.read_image(out / "pictures" / n)
        assert pic.shape == photo.shape
        changed = bool(np.any(pic != photo))
        assert changed == any(r["image_id"] == k for r in recs), n  # boxes drawn where found


@pytest.mark.slow  # the photos stages on real photos (shared run)
def test_the_leaderboard_is_untouched(run):
    d, *_ = run
    assert (d["out"] / "leaderboard.md").read_text() == "| the leaderboard |\n"


def test_bad_input_is_one_line(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert photos.main([str(tmp_path / "empty"), "--objects", DS,
                        f"outputs_root={tmp_path}"]) == 2
    assert "no image in" in capsys.readouterr().err
    (tmp_path / "p").mkdir()
    io.write_image(tmp_path / "p" / "a.png", np.zeros((8, 8, 3), np.uint8))
    assert photos.main([str(tmp_path / "p"), "--objects", DS,
                        f"outputs_root={tmp_path}"]) == 2
    err = capsys.readouterr().err
    assert "no template descriptors of synth_hopev2" in err and "describe_templates" in err
    (tmp_path / "K.json").write_text(json.dumps({"fx": 0, "fy": 1, "cx": 2, "cy": 3}))
    assert photos.main([str(tmp_path / "p"), "--objects", DS, "--intrinsics",
                        str(tmp_path / "K.json"), f"outputs_root={tmp_path}"]) == 2
    assert "fx, fy > 0" in capsys.readouterr().err
