"""``ScoreSettings``: ``cfg.score`` typed and checked once, in the score stage's
``make_work``; ``score_run`` takes them, not the whole config."""

from __future__ import annotations

import inspect

import pytest
from omegaconf import OmegaConf

from pipeline.config import ConfigError, load_config
from pipeline.metrics.cocoeval_bop import NumpyEvaluator
from pipeline.metrics.score_run import ScoreSettings, score_evaluator, score_run


def test_settings_are_the_yaml_values():
    sc = load_config([]).score
    s = ScoreSettings.from_config(sc)
    assert s.iou_thresholds == tuple(sc.iou_thresholds) and s.max_dets == (1, 10, 100)
    assert (s.visib_gt_min, s.time_tolerance_s) == (sc.visib_gt_min, sc.time_tolerance_s)
    assert isinstance(score_evaluator(sc), NumpyEvaluator)
    assert "cfg" not in inspect.signature(score_run).parameters


@pytest.mark.parametrize(("key", "value", "message"), [
    ("iou_thresholds", [0.5, 1.5], r"score\.iou_thresholds=\[0\.5, 1\.5\]"),
    ("max_dets", [0, 100], r"score\.max_dets=\[0, 100\]"),
    ("visib_gt_min", "high", r"score\.visib_gt_min='high'"),
    ("evaluator", "other", r"score\.evaluator='other'")])
def test_a_bad_setting_is_one_error_naming_the_key_and_the_value(key, value, message):
    sc = OmegaConf.merge(load_config([]).score, {key: value})
    with pytest.raises(ConfigError, match=message):
        ScoreSettings.from_config(sc)
        score_evaluator(sc)


def test_a_missing_key_is_named():
    sc = OmegaConf.to_container(load_config([]).score)
    del sc["time_tolerance_s"]
    with pytest.raises(ConfigError, match=r"score\.time_tolerance_s is missing"):
        ScoreSettings.from_config(sc)
