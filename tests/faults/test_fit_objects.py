"""An object with no onboarding frames, or with all-empty masks: the fit fails only that
object's unit, naming the object and its folders; the other objects fit, templates, descriptors
and matching go on without it, and the scores count it once."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from stages import describe_templates, fit_gaussians, match, propose, render_templates, score
from tests.faults.conftest import BOP, DS, TEMPLATE_OVERRIDES, fresh_copy, infer, load, overrides
from tests.faults.test_fit_nonfinite import FIT

STATIC = [*FIT, *TEMPLATE_OVERRIDES, "matching.fixed_time=-1", "score.plots=false",
          "score.write_leaderboard=false"]


def no_frames(seq) -> None:
    """The sequence folder is there, its frames are not."""
    for sub in ("rgb", "depth", "mask", "mask_visib"):
        for p in (seq / sub).glob("*.png"):
            p.unlink()
    for name in ("scene_camera", "scene_gt", "scene_gt_info"):
        (seq / f"{name}.json").write_text("{}")


def empty_masks(seq) -> None:
    for p in (seq / "mask_visib").glob("*.png"):
        m = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
        cv2.imwrite(str(p), np.zeros_like(m))


@pytest.mark.slow  # fits every object of the tiny dataset
def test_unfittable_objects_fail_alone_and_the_rest_goes_on(tiny, tmp_path):
    d = fresh_copy(tiny, tmp_path)  # with the CAD template descriptors (for the end)
    onb = d["root"] / "onboarding_static"
    for side in ("up", "down"):
        no_frames(onb / f"obj_000001_{side}")
        empty_masks(onb / f"obj_000002_{side}")
    args = overrides(d["out"], *STATIC)
    out = d["out"] / DS

    fit_gaussians.main(args)  # (exit code: engine.strict's business; the report counts)
    rep = load(out / "gaussians" / "report.json")
    assert rep["done"] == [f"obj_{o:06d}" for o in (3, 4, 5, 6)]
    fails = {f["key"]: f for f in rep["failed"]}
    assert sorted(fails) == ["obj_000001", "obj_000002"]
    for key, what in (("obj_000001", "no frames"), ("obj_000002", "3 of 3 frames with a smaller "
                                                                    "mask")):
        f = fails[key]
        assert f["error"] == "ObjectFitError"  # every attempt (up + down, then each alone) failed
        assert f"object {int(key[4:])}: no onboarding frame with a mask" in f["message"]
        for side in ("up", "down"):
            assert f"{onb / f'{key}_{side}'}: {what}" in f["message"]
        assert not (out / "gaussians" / f"{key}.ply").exists()
    assert load(out / "gaussians" / "metrics.json")["n_objects"] == 4

    # templates and descriptors go on without them; nothing fails a second time
    assert render_templates.main(args) == 0
    rep = load(out / "templates" / "static" / "report.json")
    assert rep["n_failed"] == 0 and len(rep["done"]) == 4
    assert sorted(rep["left_out_upstream"]["units"]) == ["obj_000001", "obj_000002"]
    assert "no onboarding frame" in rep["left_out_upstream"]["units"]["obj_000001"]
    assert describe_templates.main(args) == 0
    rep = load(out / "descriptors" / "classical" / "static" / "report.json")
    assert rep["n_failed"] == 0 and len(rep["done"]) == 4

    assert propose.main(args) == 0 and match.main(args) == 0
    results = load(out / "results" / f"gfreedet-classical_{BOP}-test.json")
    assert results and {r["category_id"] for r in results} <= {3, 4, 5, 6}
    assert score.main(args) == 0
    sc = json.loads((out / "scores" / "classical" / "scores.json").read_text())
    assert {k: v for k, v in sc["pipeline_failures"].items() if v} == {"fit_gaussians": 2}
    assert sc["pipeline_problems"]["fit_gaussians"]["failed_units"] == 2
    # the GT of objects 1 and 2 is still scored (missed), not dropped
    rows = (out / "scores" / "classical" / "per_object_ap.csv").read_text().splitlines()[1:]
    per_obj = {int(r.split(",")[0]): r.split(",") for r in rows}
    assert per_obj[2][5] == "1" and per_obj[2][7] == "0"  # n_gt 1, n_det 0

    # the CAD baseline does not use the Gaussians: their failures are not its to count
    cad = infer(d["out"], stages=("match", "score"))
    assert cad["score"]["rc"] == 0 and "fit_gaussians" not in cad["scores"]["pipeline_failures"]
