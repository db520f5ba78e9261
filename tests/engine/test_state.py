from pathlib import Path

from omegaconf import OmegaConf

from pipeline.engine.state import config_digest, open_stage_dir


def test_same_config_keeps_outputs_other_config_discards_them(tmp_path: Path):
    d = open_stage_dir(tmp_path / "stage", {"a": 1, "b": [1, 2]})
    (d / "unit.json").write_text("{}")
    open_stage_dir(tmp_path / "stage", OmegaConf.create({"b": [1, 2], "a": 1}))
    assert (d / "unit.json").exists()  # same values, other key order: resumed
    open_stage_dir(tmp_path / "stage", {"a": 2, "b": [1, 2]})
    assert not (d / "unit.json").exists()  # changed value: stale outputs dropped


def test_digest_is_order_independent():
    assert config_digest({"x": 1, "y": 2}) == config_digest({"y": 2, "x": 1})
    assert config_digest({"x": 1}) != config_digest({"x": 2})
