"""Nothing outside the outputs root is written or deleted, nothing outside the dataset root is
read (issue 28, part 1).

- a ``paths.*`` setting or a name (``dataset.name``) that leads outside ``outputs_root`` is
  refused in one line, exit 2, before anything is touched: a user's folder named by
  ``paths.proposals=DIR`` keeps its files (it was emptied as "outputs of unknown config"),
  ``paths.proposals=..`` does not empty the folder above the outputs;
- a stage empties only a folder its marker says a stage made: a folder under the outputs
  root with other files and no marker is refused, never emptied;
- an image or mask that is a symlink to a file outside the dataset root is refused, naming
  the file (it was read silently);
- ``dataset_index`` lists a root with two ``-> ..`` links (it looped for ever).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.faults.conftest import DS, fresh_copy, load, overrides

REPO = Path(__file__).resolve().parents[2]


def _user_folder(path: Path) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    (path / "thesis.tex").write_text("years of work\n")
    (path / "data").mkdir(exist_ok=True)
    (path / "data" / "a.csv").write_text("1,2\n")
    return path


def _files(path: Path) -> list[str]:
    return sorted(p.relative_to(path).as_posix() for p in path.rglob("*"))


def _propose(out: Path, *extra: str) -> int:
    from stages import propose

    return propose.main(overrides(out, "segmentor=oracle", *extra))


@pytest.mark.parametrize("where", ["absolute", "dotdot", "up_two"])
def test_a_paths_setting_outside_the_outputs_root_is_refused(tiny, tmp_path, capsys, where):
    d = fresh_copy(tiny, tmp_path / "o", with_descriptors=False)
    out = d["out"]
    user = {"absolute": tmp_path / "mine", "dotdot": tmp_path,
            "up_two": tmp_path.parent / "x"}[where]
    _user_folder(user)
    before = _files(user)
    value = {"absolute": str(user), "dotdot": "..", "up_two": "../../x"}[where]
    rc = _propose(out, f"paths.proposals={value}")
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2
    assert len(err) == 1 and "paths.proposals" in err[0] and "outside" in err[0], err
    assert _files(user) == before  # nothing deleted, nothing written
    assert (user / "thesis.tex").read_text() == "years of work\n"


def test_a_dataset_name_outside_the_outputs_root_is_refused(tmp_path, capsys):
    from stages import data

    out = tmp_path / "o"
    rc = data.main(overrides(out, "dataset.name=../../escape_ds"))
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "dataset.name" in err[0], err
    assert not (tmp_path.parent / "escape_ds").exists()
    assert not (out.parent.parent / "escape_ds").exists()
    assert not out.exists()  # refused before anything was made


def test_a_synthetic_dataset_root_outside_the_outputs_root_is_refused(tmp_path, capsys):
    from stages import data

    rc = data.main(overrides(tmp_path / "o", f"dataset.root={tmp_path / 'elsewhere'}"))
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "dataset.root" in err[0], err
    assert not (tmp_path / "elsewhere").exists()


def test_an_outputs_root_holding_the_checkout_is_refused(capsys):
    from stages import propose

    rc = propose.main(overrides(REPO, "segmentor=oracle"))
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "holds the checkout" in err[0], err


def test_a_folder_without_a_stage_marker_is_never_emptied(tiny, tmp_path, capsys):
    d = fresh_copy(tiny, tmp_path / "o", with_descriptors=False)
    out = d["out"]
    user = _user_folder(out / DS / "mine")  # under the outputs root, but not a stage's
    before = _files(user)
    rc = _propose(out, f"paths.proposals='{DS}/mine'")
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "did not make" in err[0] and str(user) in err[0], err
    assert _files(user) == before
    # the stage's own folder made under another config is still emptied and redone
    assert _propose(out) == 0
    folder = out / DS / "proposals" / "oracle"
    (folder / "stray.txt").write_text("left by an older config\n")
    assert _propose(out, "segmentor.min_visib_fract=0.2") == 0
    assert not (folder / "stray.txt").exists()


def test_an_image_linked_out_of_the_dataset_is_refused_by_name(tiny, tmp_path):
    d = fresh_copy(tiny, tmp_path / "o", with_descriptors=False)
    root = d["root"]
    img = sorted((root / "test" / "000001" / "rgb").glob("*.png"))[0]
    outside = tmp_path / "outside.png"
    outside.write_bytes(img.read_bytes())
    img.unlink()
    img.symlink_to(outside)
    assert _propose(d["out"]) == 0  # the rest of the scene goes on
    rep = load(d["out"] / DS / "proposals" / "oracle" / "report.json")
    skipped = [s for s in rep["skipped"] if "outside the dataset root" in s["message"]]
    assert len(skipped) == 1 and str(img) in skipped[0]["message"], rep["skipped"]


def test_a_mask_linked_out_of_the_dataset_is_refused_by_name(tiny, tmp_path):
    from pipeline.bop.dataset import BopDataset
    from pipeline.utils.files import FileFormatError

    d = fresh_copy(tiny, tmp_path / "o", with_descriptors=False)
    mask = sorted((d["root"] / "test" / "000001" / "mask_visib").glob("*.png"))[0]
    outside = tmp_path / "outside_mask.png"
    outside.write_bytes(mask.read_bytes())
    mask.unlink()
    mask.symlink_to(outside)
    im_id, gt_id = (int(x) for x in mask.stem.split("_"))
    ds = BopDataset(d["root"])
    with pytest.raises(FileFormatError, match="outside the dataset root") as e:
        ds.read_mask(1, im_id, gt_id)
    assert str(mask) in str(e.value)
    # a link that stays inside the root is read as before
    inner = d["root"] / "inner_mask.png"
    inner.write_bytes(outside.read_bytes())
    mask.unlink()
    mask.symlink_to(inner)
    assert ds.read_mask(1, im_id, gt_id).any()


def test_dataset_index_follows_no_symlink_loop(tmp_path):
    root = tmp_path / "ds"
    (root / "test" / "000001").mkdir(parents=True)
    (root / "test" / "000001" / "scene_gt.json").write_text("{}")
    os.symlink("..", root / "test" / "up")
    os.symlink("..", root / "test" / "000001" / "up")
    os.symlink(tmp_path, root / "out")  # out of the root: not entered
    code = ("import json, sys; from pipeline.nightly.dataset_index import file_list_digest; "
            "print(json.dumps(file_list_digest(sys.argv[1])))")
    try:
        r = subprocess.run([sys.executable, "-c", code, str(root)], capture_output=True,
                           text=True, timeout=60, cwd=REPO,
                           env={**os.environ, "PYTHONPATH": str(REPO)})
    except subprocess.TimeoutExpired:
        pytest.fail("file_list_digest did not end within 60 s on a root with two '-> ..' links")
    assert r.returncode == 0, r.stderr[-2000:]
    import json

    info = json.loads(r.stdout)
    assert info["n_files"] == 4  # the file and the three links, listed once each


def test_a_stage_folder_linked_out_of_the_outputs_root_is_refused(tmp_path):
    from pipeline.engine.lock import release
    from pipeline.engine.state import STAGE_CONFIG, ForeignFolderError, open_stage_dir

    out = tmp_path / "outputs"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / STAGE_CONFIG).write_text('{"digest": "old"}')  # even one a stage made
    (elsewhere / "kept.txt").write_text("x")
    (out / DS / "proposals").mkdir(parents=True)
    (out / DS / "proposals" / "oracle").symlink_to(elsewhere)
    with pytest.raises(ForeignFolderError, match="outside the outputs root"):
        open_stage_dir(out / DS / "proposals" / "oracle", {"a": 1}, root=out)
    assert (elsewhere / "kept.txt").is_file()
    # inside the root, a folder a stage made under another config is emptied
    own = out / DS / "proposals" / "classical"
    open_stage_dir(own, {"a": 1}, root=out)
    (own / "part.parquet").write_text("x")
    open_stage_dir(own, {"a": 2}, root=out)
    assert not (own / "part.parquet").exists()
    release(own)
