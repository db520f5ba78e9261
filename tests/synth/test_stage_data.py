"""The `data` stage: build, resume marker, summary outputs, refusal of real datasets."""

import json
from pathlib import Path

from stages import data as stage


def test_data_stage_builds_summarises_and_skips(tmp_path, capsys):
    args = ["dataset=synth_handal", "dataset.synth.size=tiny", f"outputs_root={tmp_path}",
            "engine.progress=false", "dataset.synth.workers=1"]
    assert stage.main(args) == 0
    root = tmp_path / "bop" / "synth_handal"
    marker = json.loads((root / ".complete.json").read_text())
    assert marker["size"] == "tiny" and len(marker["synth_hash"]) == 16
    assert not (root / ".building.json").exists()
    s = json.loads((root / "summary" / "summary.json").read_text())
    assert s["objects"] == 6 and s["test_images"] == 4 and s["images_without_objects"] == 2
    assert sum(s["visib_hist"]["counts"]) == s["instances"] > 0
    assert (root / "summary" / "contact_sheet.png").stat().st_size > 1000
    out = capsys.readouterr().out
    assert "visib_fract histogram" in out and "onboarding frames" in out
    # second run: the marker matches, nothing is rebuilt
    mtime = (root / "test" / "000001" / "scene_gt.json").stat().st_mtime_ns
    assert stage.main(args) == 0
    assert (root / "test" / "000001" / "scene_gt.json").stat().st_mtime_ns == mtime
    # another synth config: the old build is removed, not mixed with the new one
    assert stage.main(args + ["dataset.synth.seed=5"]) == 0
    assert json.loads((root / ".complete.json").read_text())["synth_hash"] != marker["synth_hash"]


def test_data_stage_refuses_real_datasets(tmp_path, caplog):
    assert stage.main(["dataset=hopev2", f"outputs_root={tmp_path}"]) == 2
    assert "real dataset" in caplog.text
    assert not Path(tmp_path, "bop").exists()
