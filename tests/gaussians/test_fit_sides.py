"""Which onboarding sequences an object's fit uses: those the GT-free mask check passed, then
each one alone when a fit fails (pipeline.gaussians.onboard.side_attempts / mask_checks)."""

from __future__ import annotations

from pipeline.gaussians.onboard import mask_checks, side_attempts
from pipeline.utils.files import write_json


def test_flagged_sequence_is_left_out_first():
    checks = {"up": {"score": 0.3, "flagged": True}, "down": {"score": 0.95, "flagged": False}}
    assert side_attempts(("up", "down"), checks) == [("down",), ("up",)]


def test_no_check_or_all_passing_fits_both_then_each_alone_best_first():
    assert side_attempts(("up", "down"), {}) == [("up", "down"), ("up",), ("down",)]
    checks = {"up": {"score": 0.8, "flagged": False}, "down": {"score": 0.9, "flagged": False}}
    assert side_attempts(("up", "down"), checks) == [("up", "down"), ("down",), ("up",)]


def test_all_flagged_still_tries_everything():
    checks = {"up": {"score": 0.2, "flagged": True}, "down": {"score": 0.4, "flagged": True}}
    assert side_attempts(("up", "down"), checks) == [("up", "down"), ("down",), ("up",)]
    assert side_attempts(("up",), checks) == [("up",)]


def test_mask_checks_read_the_onboard_masks_records(tmp_path):
    write_json(tmp_path / "obj_000003_up" / "iou.json",
               {"quality": {"score": 0.5, "flagged": True, "reason": "r"}})
    write_json(tmp_path / "obj_000003_down" / "iou.json", {"mean_iou": 0.9})
    assert mask_checks(tmp_path, 3, ("up", "down")) == {
        "up": {"score": 0.5, "flagged": True, "reason": "r"}}
    assert mask_checks(None, 3, ("up", "down")) == {}
