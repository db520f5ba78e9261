"""The GT-free check of onboarding masks (pipeline.onboarding.quality): exact masks of the toy
scene pass, masks that leak onto the desk or lose the object in some views are flagged."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pipeline.config import load_config
from pipeline.onboarding.masks import build_check
from pipeline.onboarding.quality import mask_quality
from tests.onboarding.toy_scene import render_sequence


@pytest.fixture(scope="module")
def toy():
    seq, _ = render_sequence(n_frames=16, width=160, height=120, seed=3)
    return seq


@pytest.fixture(scope="module")
def check():
    return build_check(load_config([]).mask_check)


def _score(seq, masks, check):
    return mask_quality(seq.images, masks, seq.cameras, seq.R, seq.t_mm, check)


def test_exact_masks_pass(toy, check):
    q = _score(toy, toy.gt_masks, check)
    assert not q["flagged"] and q["reason"] is None
    assert q["score"] >= check.threshold, q
    assert len(q["frame_consistency"]) == len(toy.gt_masks)
    assert 0.0 <= q["separability"] <= 1.0


def test_masks_leaking_onto_the_desk_are_flagged(toy, check):
    rng = np.random.default_rng(0)
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (31, 31))
    bad = []
    for i, m in enumerate(toy.gt_masks):  # every other frame spills far onto the desk
        if i % 2:
            m = cv2.dilate(m.astype(np.uint8), k) > 0
            m = np.roll(m, int(rng.integers(-15, 15)), axis=1)
        bad.append(m)
    q = _score(toy, bad, check)
    assert q["flagged"] and "outside the hull of the other views" in q["reason"], q
    assert q["inside"] < 0.9 and q["min_inside"] <= q["inside"]
    good = _score(toy, toy.gt_masks, check)
    fc = np.array(q["frame_consistency"])
    assert fc[1::2].mean() < fc[0::2].mean() < good["consistency"] + 1e-6


def test_masks_that_lose_the_object_are_flagged(toy, check):
    bad = [m if i % 3 else np.zeros_like(m) for i, m in enumerate(toy.gt_masks)]
    shrunk = [cv2.erode(m.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0 if i % 2 else m
              for i, m in enumerate(bad)]
    q = _score(toy, shrunk, check)
    assert q["flagged"], q


def test_mostly_empty_masks_say_so(toy, check):
    masks = [np.zeros_like(m) for m in toy.gt_masks]
    q = _score(toy, masks, check)
    assert q["flagged"] and q["score"] == 0.0 and "empty" in q["reason"]
    assert q["inside"] == 0.0 and q["area_cv"] is None  # the same keys as a scored set


class _Fixed:
    """A mask method giving fixed masks (or no hull), with its own alternatives."""

    method, max_frames = "fixed", None

    def __init__(self, masks, alts=()):
        self.masks, self.alts, self.calls = masks, list(alts), 0

    def estimate(self, seq, seed=0):
        from pipeline.onboarding.grabcut_hull import MaskEstimate, NoObjectFoundError

        self.calls += 1
        if self.masks is None:
            raise NoObjectFoundError("visual hull is empty")
        return MaskEstimate([m.copy() for m in self.masks], {})

    def alternatives(self):
        return self.alts


def test_flagged_masks_are_estimated_again_and_the_best_kept(toy, check):
    from pipeline.onboarding.masks import estimate_checked

    empty = [np.zeros_like(m) for m in toy.gt_masks]
    good = _Fixed(toy.gt_masks)
    never = _Fixed(toy.gt_masks)
    est, q, retries = estimate_checked(toy, _Fixed(empty, [_Fixed(None), good, never]), 0,
                                       check)
    assert not q["flagged"]
    assert all(np.array_equal(a, b) for a, b in zip(est.masks, toy.gt_masks, strict=True))
    assert [r["retry"] for r in retries] == [0, 1, 2] and retries[1]["error"]
    assert [r["kept"] for r in retries] == [False, False, True] and never.calls == 0
    assert retries[0]["mean_iou"] < 0.1 and retries[2]["mean_iou"] == 1.0  # (record only)
    # a sequence that passes is not estimated again
    alt = _Fixed(empty)
    est, q, retries = estimate_checked(toy, _Fixed(toy.gt_masks, [alt]), 0, check)
    assert retries == [] and alt.calls == 0
    # nothing found by any setting: the error of the first
    from pipeline.onboarding.grabcut_hull import NoObjectFoundError

    with pytest.raises(NoObjectFoundError, match="empty"):
        estimate_checked(toy, _Fixed(None, [_Fixed(None)]), 0, check)


def test_masks_that_take_in_the_whole_desk_are_estimated_again(toy, check):
    """Every mask the whole image (a desk of the object's colours taken in: synth_hard seed
    11's tea can with capture effects, IoU 0.35-0.42 in every frame): they agree with each
    other, so the score passes (here with the threshold at 0.9: on this toy they score 0.974),
    but each runs along the image border and every frame is flagged. The sequence is flagged
    and estimated again (before, only a score under the threshold was), and the retry the
    check passes is kept."""
    from pipeline.onboarding.masks import estimate_checked

    check = build_check(load_config(["mask_check.threshold=0.9"]).mask_check)
    whole = [np.ones_like(m) for m in toy.gt_masks]
    q = _score(toy, whole, check)
    assert q["score"] >= check.threshold and q["flagged"], (q["score"], q["reason"])
    assert len(q["flagged_frames"]) == len(whole)
    good = _Fixed(toy.gt_masks)
    est, q, retries = estimate_checked(toy, _Fixed(whole, [good]), 0, check)
    assert good.calls == 1 and not q["flagged"]
    assert [r["kept"] for r in retries] == [False, True]
    assert all(np.array_equal(a, b) for a, b in zip(est.masks, toy.gt_masks, strict=True))


def test_flagged_masks_with_no_good_frame_come_after_those_with_some(toy, check):
    """No attempt passes: masks with every frame flagged (the whole image, which agree with
    each other and score high) lose to masks with some frames good (two whole-image frames
    among exact ones, which spoil their neighbours' cover too) and a lower score
    (synth_hopev2's can on a desk of its colours with capture effects: IoU 0.43 had been kept
    over 0.89, the scores 0.988 and 0.941)."""
    from pipeline.onboarding.masks import estimate_checked

    check = build_check(load_config(["mask_check.threshold=0.9", "mask_check.min_good_share=0.75",
                                     "mask_check.clip_below=0"]).mask_check)  # (no clip: it
    whole = [np.ones_like(m) for m in toy.gt_masks]  # would cut the two frames to the hull)
    half = [np.ones_like(g) if i in (0, 8) else g for i, g in enumerate(toy.gt_masks)]
    qw, qh = _score(toy, whole, check), _score(toy, half, check)
    assert qw["flagged"] and qh["flagged"], (qw["reason"], qh["reason"])
    assert len(qh["flagged_frames"]) < len(qw["flagged_frames"]) == len(whole)
    assert qw["score"] > qh["score"]  # the score alone would keep the whole image
    third = _Fixed(whole)
    est, q, retries = estimate_checked(toy, _Fixed(whole, [_Fixed(half), third]), 0, check)
    assert [r["kept"] for r in retries] == [False, True, False] and third.calls == 1
    assert all(np.array_equal(a, b) for a, b in zip(est.masks, half, strict=True))


def test_grabcut_hull_alternatives_merge_the_retry_settings():
    from pipeline.onboarding.masks import build_mask_method

    m = build_mask_method(load_config([]).onboard_masks)
    alts = m.alternatives()
    assert len(alts) == len(m.retry) >= 1
    # a stricter seed hull first, then lower desk-difference thresholds; no retries of their own
    assert alts[0].options.seed.miss_frac < m.options.seed.miss_frac
    assert alts[1].options.seed.tau < m.options.seed.tau
    assert all(a.alternatives() == [] for a in alts)
    bad = build_mask_method(load_config(["onboard_masks.retry=[{seed: {nope: 1}}]"]).onboard_masks)
    with pytest.raises(Exception, match="nope"):
        bad.alternatives()


def test_outside_px_measures_a_leak_along_the_boundary_not_per_area(check):
    """The area spread depends on the object's shape (a one-pixel rim in every other frame
    swings a thin tool's mask area far more than a wide can's); ``outside_px``, the outside
    area over the mask's boundary length, is the width of what sticks out in working pixels,
    whatever the shape: near 0 for such a rim, the leak's width for a leak."""
    k3 = np.ones((3, 3), np.uint8)
    k31 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (31, 31))
    got = {}
    for name, half in (("thin", (6.0, 6.0, 60.0)), ("wide", (40.0, 40.0, 40.0))):
        seq, _ = render_sequence(n_frames=12, width=160, height=120, seed=3, shape="cylinder",
                                 half_mm=half, offset_mm=(0.0, 0.0, 0.0))
        rim = [cv2.dilate(m.astype(np.uint8), k3) > 0 if i % 2 else m
               for i, m in enumerate(seq.gt_masks)]
        leak = [cv2.dilate(m.astype(np.uint8), k31) > 0 if i % 2 else m
                for i, m in enumerate(seq.gt_masks)]
        got[name] = [_score(seq, m, check) for m in (seq.gt_masks, rim, leak)]
    for name, (exact, rim, leak) in got.items():
        assert exact["outside_px"] < 0.1 and rim["outside_px"] < 0.1, (name, exact, rim)
        assert leak["outside_px"] > 2.0 and leak["max_outside_px"] >= leak["outside_px"]
        assert leak["flagged"], (name, leak)
    assert got["thin"][1]["area_cv"] > 2 * got["wide"][1]["area_cv"]
    assert abs(got["thin"][2]["outside_px"] - got["wide"][2]["outside_px"]) < 1.0


def test_one_frame_that_leaks_is_cut_to_the_hull_of_the_others(toy, check):
    """One frame's mask runs far onto the desk among exact ones (synth_hard obj 7 upside down:
    one frame at IoU 0.77 flagged a sequence at 0.98): the consensus clip cuts that frame to
    the others' hull, leaves the exact frames as they are, and the score passes again."""
    from pipeline.masks import mask_iou
    from pipeline.onboarding.quality import consensus_clip

    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (41, 41))
    masks = list(toy.gt_masks)
    masks[5] = cv2.dilate(masks[5].astype(np.uint8), k) > 0
    sils: list = []
    q = mask_quality(toy.images, masks, toy.cameras, toy.R, toy.t_mm, check, silhouettes=sils)
    assert q["frame_inside"][5] < check.clip_below <= min(
        p for i, p in enumerate(q["frame_inside"]) if i != 5)
    clipped, frames = consensus_clip(masks, sils, q, check)
    assert frames == [5]
    assert all(clipped[i] is masks[i] for i in range(len(masks)) if i != 5)
    before, after = mask_iou(masks[5], toy.gt_masks[5]), mask_iou(clipped[5], toy.gt_masks[5])
    # the clip takes the leak back to the others' hull, which is looser than the object (an
    # exact mask's IoU with it is that frame's consistency)
    hull_iou = _score(toy, toy.gt_masks, check)["frame_consistency"][5]
    assert before < 0.3 and after >= hull_iou - 0.05, (before, after, hull_iou)
    q2 = _score(toy, clipped, check)
    assert q2["score"] > q["score"] and not q2["flagged"], (q["score"], q2["score"])
    # a leak in more frames than clip_max_share is the sequence's: left for the check to flag
    many = [cv2.dilate(m.astype(np.uint8), k) > 0 if i % 2 else m
            for i, m in enumerate(toy.gt_masks)]
    sils2: list = []
    q3 = mask_quality(toy.images, many, toy.cameras, toy.R, toy.t_mm, check, silhouettes=sils2)
    assert sum(p < check.clip_below for p in q3["frame_inside"]) > check.clip_max_share * 16
    assert consensus_clip(many, sils2, q3, check) == (many, [])
    # off: nothing clipped
    off = build_check(load_config(["mask_check.clip_below=0"]).mask_check)
    assert consensus_clip(masks, sils, q, off) == (masks, [])


def test_each_frame_is_scored_and_a_bad_one_flagged_alone(toy, check):
    """Per frame: a mask that leaks onto the desk (outside the other frames' hull) and one
    that lost the object's lower half (covering less of that hull than the other frames do)
    score far under every exact frame and are flagged, and the sequence passes, its fit then
    leaving out the flagged frames only. (On this coarse 16-frame toy the exact masks' cover
    ratios reach down to 0.8, so a few exact frames sit under ``frame_threshold`` too: those
    are the only other frames flagged. The sequence score's rule is off here: one frame this
    far out drags it under the threshold, where the stage first cuts it to the others' hull,
    ``consensus_clip``.)"""
    check = build_check(load_config(["mask_check.threshold=0",
                                     "mask_check.drop_below=0"]).mask_check)
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (31, 31))
    masks = list(toy.gt_masks)
    masks[3] = cv2.dilate(masks[3].astype(np.uint8), k) > 0
    ys = np.flatnonzero(masks[9].any(1))
    masks[9] = masks[9].copy()
    masks[9][(ys[0] + ys[-1]) // 2:] = False
    q = _score(toy, masks, check)
    exact = _score(toy, toy.gt_masks, check)
    assert {3, 9} <= set(q["flagged_frames"]), q["frame_score"]
    assert set(q["flagged_frames"]) - {3, 9} <= set(exact["flagged_frames"]), q["frame_score"]
    assert max(q["frame_score"][3], q["frame_score"][9]) < 0.6 < 0.8 < min(exact["frame_score"])
    assert not q["flagged"] and q["reason"] is None
    assert q["frame_inside"][3] < check.frame_threshold <= q["frame_inside"][9]
    assert len(q["frame_score"]) == len(q["frame_cover"]) == len(masks) == q["n_frames"]
    assert not exact["flagged"] and len(exact["flagged_frames"]) <= len(masks) // 4


def test_a_sequence_is_left_out_when_too_few_good_frames_remain_or_its_score_is_low(toy,
                                                                                     check):
    """Every fourth frame lost (empty masks): those frames are flagged; with the score rules
    off (``threshold`` and ``drop_below`` 0) the sequence stays while its good frames reach
    ``min_good_share`` of them, and is flagged (naming the count) once they fall one short; with
    the default ``drop_below`` its score (a quarter of the masks inside nothing) flags it
    anyway."""
    n = len(toy.gt_masks)
    half = [m if i % 4 else np.zeros_like(m) for i, m in enumerate(toy.gt_masks)]

    def cfg(share):
        return build_check(load_config([f"mask_check.min_good_share={share}",
                                        "mask_check.threshold=0",
                                        "mask_check.drop_below=0"]).mask_check)

    q = _score(toy, half, cfg(0.25))
    assert set(range(0, n, 4)) <= set(q["flagged_frames"]) and not q["flagged"], q["reason"]
    good = n - len(q["flagged_frames"])
    assert good >= n // 2
    assert not _score(toy, half, cfg(good / n))["flagged"]
    q = _score(toy, half, cfg((good + 1) / n))
    assert q["flagged"] and f"{n - good} of {n} frames" in q["reason"], q["reason"]
    assert "score" not in q["reason"].split(":")[0]
    q = _score(toy, half, check)
    assert q["score"] < check.drop_below and q["flagged"]
    assert f"score {q['score']:.3f} < {check.drop_below}" in q["reason"], q["reason"]


def test_a_score_between_drop_below_and_the_threshold_retries_but_keeps_the_sequence(toy):
    """A sequence scoring under ``threshold`` is estimated again; still under it after the
    retries, but not under ``drop_below``, it is not left out as a whole: only the frames the
    check flags are (synth_hard seed 11 with capture effects: sequences at mean IoU 0.89-0.93
    scored 0.954-0.974 and took their good frames out of the fit with them)."""
    from pipeline.onboarding.masks import estimate_checked

    masks = list(toy.gt_masks)
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (31, 31))
    masks[3] = cv2.dilate(masks[3].astype(np.uint8), k) > 0  # one frame leaks onto the desk
    base = build_check(load_config(["mask_check.clip_below=0"]).mask_check)
    score = _score(toy, masks, base)["score"]
    assert score < base.threshold, score
    band = build_check(load_config(["mask_check.clip_below=0",
                                    f"mask_check.drop_below={score - 0.01:.4f}"]).mask_check)
    same = _Fixed(masks)
    est, q, retries = estimate_checked(toy, _Fixed(masks, [same]), 0, band)
    assert same.calls == 1 and len(retries) == 2  # retried: under the threshold
    assert not q["flagged"] and q["reason"] is None and 3 in q["flagged_frames"]
    drop = build_check(load_config(["mask_check.clip_below=0",
                                    f"mask_check.drop_below={score + 0.01:.4f}"]).mask_check)
    q = _score(toy, masks, drop)
    assert q["flagged"] and f"score {q['score']:.3f} < " in q["reason"], q["reason"]


@pytest.mark.slow  # five GrabCut + hull runs on the toy sequence
def test_retries_share_the_sequence_desk_fit_and_get_the_same_masks(monkeypatch):
    """A retry changes the seed and GrabCut settings, not the desk's: it takes the desk plane,
    mosaics and samples of the attempt before it on the same sequence, and its masks are those
    of a retry that fits the desk again. Another sequence, or a retry that changes a desk
    setting, fits its own."""
    from pipeline.onboarding import grabcut_hull
    from pipeline.onboarding.masks import build_mask_method

    fits = []
    real = grabcut_hull.fit_desk_plane
    monkeypatch.setattr(grabcut_hull, "fit_desk_plane",
                        lambda *a, **k: fits.append(1) or real(*a, **k))
    seq, _ = render_sequence(n_frames=6, width=64, height=48, seed=1)
    cfg = load_config(["onboard_masks.retry=[{seed: {miss_frac: 0.25}}, "
                       "{desk: {ncc_window: 7}}]"]).onboard_masks
    m = build_mask_method(cfg)
    first = m.estimate(seq)
    shared, other_desk = m.alternatives()
    n = len(fits)
    a = shared.estimate(seq)
    assert len(fits) == n  # no new fit: the first attempt's
    assert a.info["plane_h_mm"] == first.info["plane_h_mm"]
    fresh = build_mask_method(cfg).alternatives()[0].estimate(seq)  # its own fit
    assert len(fits) > n
    assert all((x == y).all() for x, y in zip(a.masks, fresh.masks, strict=True))
    assert a.info == fresh.info
    n = len(fits)
    other_desk.estimate(seq)
    assert len(fits) > n  # a desk setting changed: fitted again
    n = len(fits)
    seq2, _ = render_sequence(n_frames=6, width=64, height=48, seed=1)
    shared.estimate(seq2)
    assert len(fits) > n  # another sequence (equal, not the same): fitted again
