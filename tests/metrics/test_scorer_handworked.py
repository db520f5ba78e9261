"""Hand-built detection cases whose AP is worked out by hand (COCO 101-point AP).

Notation: per category, the non-ignored GT count ``npig``, detections ranked by score as
TP/FP; precision ``p_i = TP_i / i``, made monotone from the right; the AP at one IoU threshold
is the mean over the 101 recall thresholds r = 0, 0.01, ..., 1 of the envelope precision at
the first rank whose recall >= r (0 where recall never reaches r). AP = mean over IoU
thresholds, then over categories with npig > 0. Every case runs on both evaluators.
"""

from __future__ import annotations

import pytest

from pipeline.metrics.scorer import score_results

EVALUATORS = ["pycocotools", "faster", "numpy"]


def gt_dict(images, anns, cat_ids=(1, 2, 3)):
    """images: [(scene_id, im_id)]; anns: [(image index, cat, bbox, area, ignore)]."""
    ims = [{"id": i + 1, "scene_id": s, "im_id": m, "width": 640, "height": 480}
           for i, (s, m) in enumerate(images)]
    out = []
    for k, (ii, cat, bb, area, ign) in enumerate(anns):
        out.append({"id": k + 1, "image_id": ii + 1, "category_id": cat, "bbox": list(bb),
                    "area": area, "iscrowd": 0, "ignore": ign})
    return {"images": ims, "annotations": out,
            "categories": [{"id": c, "name": str(c)} for c in cat_ids]}


def det(scene, im, cat, bb, score, time=0.1):
    return {"scene_id": scene, "image_id": im, "category_id": cat, "bbox": list(map(float, bb)),
            "score": float(score), "time": time}


A = (10, 10, 100, 100)  # GT areas are given separately (visible pixels)
B = (300, 200, 80, 60)
C = (400, 50, 50, 50)
FAR = (600, 400, 30, 30)

# AP for TP, FP, TP over 2 GT: envelope 1.0 for r <= 0.5 (51 thresholds), 2/3 after (50).
AP_TP_FP_TP = (51 * 1.0 + 50 * (2 / 3)) / 101


@pytest.fixture(params=EVALUATORS)
def ev(request):
    return request.param


def test_perfect_detections_give_one(ev):
    gt = gt_dict([(1, 0), (1, 1)], [(0, 1, A, 9000, False), (0, 2, B, 4000, False),
                                    (1, 1, C, 2000, False)])
    recs = [det(1, 0, 1, A, 0.9), det(1, 0, 2, B, 0.8), det(1, 1, 1, C, 0.7, time=0.3)]
    s = score_results(gt, recs, ev)
    for k in ("AP", "AP50", "AP75", "AR1", "AR10", "AR100"):
        assert s.stats[k] == pytest.approx(1.0, abs=1e-12), k
    assert s.stats["AP_small"] == -1.0  # no GT below 32^2 px
    assert s.average_time_per_image == pytest.approx(0.2)
    assert [o.AP for o in s.per_object] == [pytest.approx(1.0), pytest.approx(1.0), -1.0]


def test_false_positive_ranked_above_true_positive(ev):
    # one GT; FP (0.9) then TP (0.8): precision 0, 1/2 -> envelope 1/2 everywhere.
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    s = score_results(gt, [det(1, 0, 1, FAR, 0.9), det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(0.5, abs=1e-12)
    # the same detections with the TP first: AP 1 (the trailing FP is after full recall)
    s = score_results(gt, [det(1, 0, 1, FAR, 0.7), det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    # two GT: TP, FP, TP
    gt2 = gt_dict([(1, 0)], [(0, 1, A, 9000, False), (0, 1, B, 4000, False)])
    s = score_results(gt2, [det(1, 0, 1, A, 0.9), det(1, 0, 1, FAR, 0.8),
                            det(1, 0, 1, B, 0.7)], ev)
    assert s.stats["AP"] == pytest.approx(AP_TP_FP_TP, abs=1e-12)


def test_detection_on_ignored_instance_is_neither_tp_nor_fp(ev):
    # GT a (visible) and b (visib_fract < 0.1: ignore). Only a is detected -> AP 1: missing b
    # costs nothing. Stock pycocotools would count b: recall 1/2 -> AP 51/101.
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False), (0, 1, B, 300, True)])
    s = score_results(gt, [det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    # A detection on b ranked above a's: matched to an ignored GT -> ignored, AP still 1.
    s = score_results(gt, [det(1, 0, 1, B, 0.95), det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    assert s.per_object[0].n_gt == 1 and s.per_object[0].n_gt_ignored == 1
    # A second detection on b: b is not a crowd region, it is matched once; the duplicate
    # is a FP ranked above a's TP -> AP 1/2 (as the BOP fork of cocoapi scores it).
    s = score_results(gt, [det(1, 0, 1, B, 0.95), det(1, 0, 1, B, 0.9),
                           det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(0.5, abs=1e-12)


def test_object_with_only_ignored_gt_drops_out_of_the_mean(ev):
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False), (0, 2, B, 300, True)])
    s = score_results(gt, [det(1, 0, 1, A, 0.8), det(1, 0, 2, FAR, 0.9)], ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    assert s.per_object[1].AP == -1.0


def test_duplicates(ev):
    # one GT, exact duplicate below the TP: TP, FP -> AP 1 (the FP comes after full recall)
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    s = score_results(gt, [det(1, 0, 1, A, 0.9), det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    assert s.stats["AR1"] == pytest.approx(1.0, abs=1e-12)
    # two GT, a duplicate of the first between the TPs: TP, FP, TP
    gt2 = gt_dict([(1, 0)], [(0, 1, A, 9000, False), (0, 1, B, 4000, False)])
    s = score_results(gt2, [det(1, 0, 1, A, 0.9), det(1, 0, 1, A, 0.85),
                            det(1, 0, 1, B, 0.7)], ev)
    assert s.stats["AP"] == pytest.approx(AP_TP_FP_TP, abs=1e-12)
    # AR1: at most one detection per image and category -> 1 of 2 GT found
    assert s.stats["AR1"] == pytest.approx(0.5, abs=1e-12)


def test_image_without_gt(ev):
    # image 1 has no GT at all: a detection there is a FP of its category.
    gt = gt_dict([(1, 0), (1, 1)], [(0, 1, A, 9000, False)])
    s = score_results(gt, [det(1, 1, 1, A, 0.9), det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(0.5, abs=1e-12)
    s = score_results(gt, [det(1, 1, 1, A, 0.7), det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    assert s.n_images == 2


def test_object_with_gt_but_no_detections(ev):
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False), (0, 2, B, 4000, False)])
    s = score_results(gt, [det(1, 0, 1, A, 0.8)], ev)
    assert s.stats["AP"] == pytest.approx(0.5, abs=1e-12)  # (1 + 0) / 2
    assert s.per_object[1].AP == 0.0 and s.per_object[1].n_det == 0


def test_detections_of_objects_absent_from_gt(ev):
    # object 3 is a dataset object without GT in these images: its detections are not
    # scored at all (precision -1, out of the mean); 99 is no object of the dataset.
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    recs = [det(1, 0, 3, B, 0.99), det(1, 0, 99, C, 0.98), det(1, 0, 1, A, 0.5)]
    s = score_results(gt, recs, ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    assert s.n_unknown_category == 1
    assert s.per_object[2].AP == -1.0 and s.per_object[2].n_det == 1


def test_iou_thresholds_partial_match(ev):
    # box of IoU 0.72 with the GT: TP at 0.50 ... 0.70 (5 of 10 thresholds), FP above.
    gt = gt_dict([(1, 0)], [(0, 1, (0, 0, 100, 100), 9000, False)])
    s = score_results(gt, [det(1, 0, 1, (0, 0, 100, 72), 0.8)], ev)
    assert s.stats["AP50"] == pytest.approx(1.0, abs=1e-12)
    assert s.stats["AP75"] == pytest.approx(0.0, abs=1e-12)
    assert s.stats["AP"] == pytest.approx(0.5, abs=1e-12)


def test_max_dets_per_image_and_category(ev):
    # 99 FPs above the TP: the TP is the 100th -> kept, precision 1/100 -> AP 0.01.
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    fps = [det(1, 0, 1, (500 + i % 10, 300 + i // 10, 5, 5), 0.9 - i * 1e-3) for i in range(99)]
    s = score_results(gt, [*fps, det(1, 0, 1, A, 0.5)], ev)
    assert s.stats["AP"] == pytest.approx(0.01, abs=1e-12)
    # one more FP above: the TP is the 101st and is cut -> AP 0.
    s = score_results(gt, [*fps, det(1, 0, 1, FAR, 0.95), det(1, 0, 1, A, 0.5)], ev)
    assert s.stats["AP"] == pytest.approx(0.0, abs=1e-12)
    # the cut is per category: 100 FPs of object 2 do not push object 1's TP out.
    gt2 = gt_dict([(1, 0)], [(0, 1, A, 9000, False), (0, 2, B, 4000, False)])
    fps2 = [det(1, 0, 2, (500 + i % 10, 300 + i // 10, 5, 5), 0.9) for i in range(100)]
    s = score_results(gt2, [*fps2, det(1, 0, 1, A, 0.5)], ev)
    assert s.per_object[0].AP == pytest.approx(1.0, abs=1e-12)
    assert s.per_object[1].AP == pytest.approx(0.0, abs=1e-12)


def test_area_ranges_use_visible_area_of_gt_and_box_area_of_detections(ev):
    # GT area = visible pixels (500 -> small) although its amodal box is 100x100.
    gt = gt_dict([(1, 0)], [(0, 1, A, 500, False), (0, 2, B, 4000, False)])
    s = score_results(gt, [det(1, 0, 1, A, 0.9), det(1, 0, 2, B, 0.8)], ev)
    assert s.stats["AP_small"] == pytest.approx(1.0, abs=1e-12)
    assert s.stats["AP_medium"] == pytest.approx(1.0, abs=1e-12)
    assert s.stats["AP_large"] == -1.0


def test_non_target_images_and_empty_boxes_are_dropped_but_timed(ev):
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    recs = [det(1, 0, 1, A, 0.8, time=0.2), det(1, 5, 1, A, 0.9, time=0.6),
            det(2, 0, 1, A, 0.9, time=0.4), {**det(1, 0, 1, A, 0.99, time=0.2), "bbox": []}]
    s = score_results(gt, recs, ev)
    assert s.stats["AP"] == pytest.approx(1.0, abs=1e-12)
    assert (s.n_scored, s.n_dropped_not_target, s.n_dropped_empty_bbox) == (1, 2, 1)
    # the toolkit averages the time over every image of the file, targets or not
    assert s.average_time_per_image == pytest.approx(0.4)


def test_no_detection_on_target_images_gives_minus_one(ev):
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    s = score_results(gt, [det(3, 0, 1, A, 0.8)], ev)
    assert all(v == -1.0 for v in s.stats.values())
    assert s.average_time_per_image == -1.0


def test_missing_or_negative_time_gives_minus_one(ev):
    gt = gt_dict([(1, 0), (1, 1)], [(0, 1, A, 9000, False)])
    r0 = det(1, 0, 1, A, 0.8)
    r1 = det(1, 1, 1, B, 0.7)
    del r1["time"]
    assert score_results(gt, [r0, r1], ev).average_time_per_image == -1.0
    r1["time"] = -1
    assert score_results(gt, [r0, r1], ev).average_time_per_image == -1.0
    r1["time"] = 3  # an int time is allowed
    assert score_results(gt, [r0, r1], ev).average_time_per_image == pytest.approx(1.55)


def test_score_ties_follow_record_order(ev):
    # equal scores: mergesort keeps the file order, FP first -> 1/2; TP first -> 1.
    gt = gt_dict([(1, 0)], [(0, 1, A, 9000, False)])
    assert score_results(gt, [det(1, 0, 1, FAR, 0.5), det(1, 0, 1, A, 0.5)],
                         ev).stats["AP"] == pytest.approx(0.5, abs=1e-12)
    assert score_results(gt, [det(1, 0, 1, A, 0.5), det(1, 0, 1, FAR, 0.5)],
                         ev).stats["AP"] == pytest.approx(1.0, abs=1e-12)
