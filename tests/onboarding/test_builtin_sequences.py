"""The weight-free onboarding masks on sequences of the built-in datasets, as the demo builds
them: regressions that toy scenes do not show."""

from __future__ import annotations

import numpy as np
import pytest

from pipeline import layout
from pipeline.bop.dataset import BopDataset
from pipeline.config import load_config
from pipeline.masks import mask_iou
from pipeline.onboarding.masks import build_check, build_mask_method, estimate_checked
from pipeline.onboarding.sequence import load_sequence
from pipeline.synth.generate import make_work, resolve_size


def _checked_iou(tmp_path, dataset: str, obj_id: int, side: str, *overrides: str) -> float:
    """Mean mask IoU vs GT of one onboarding sequence of ``dataset`` (built alone under
    ``tmp_path``: the same bytes as in the whole dataset), through the stage's estimate_checked."""
    cfg = load_config([f"dataset={dataset}", *overrides])
    root = tmp_path / str(cfg.dataset.bop_name)
    work = make_work({"synth": resolve_size(cfg.dataset.synth), "root": str(root)})
    for key in (layout.SYNTH_MODELS, layout.synth_sequence_key(obj_id, side)):
        work(key)
    ds = BopDataset.from_config(load_config([f"dataset={dataset}", *overrides,
                                             f"dataset.root={root}"]).dataset)
    method = build_mask_method(cfg.onboard_masks, "cpu")
    seq = load_sequence(ds.onboarding(obj_id, side), obj_id, side, max_frames=method.max_frames)
    est, _, _ = estimate_checked(seq, method, int(cfg.seed), build_check(cfg.mask_check))
    return float(np.mean([mask_iou(m, g) for m, g in zip(est.masks, seq.gt_masks, strict=True)]))


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_handal_screwdriver_upside_down_keeps_its_seed_hull(tmp_path):
    """synth_handal's screwdriver, down side: a strict seed hull (seed.miss_frac 0.25 as the
    default) stood on 6% of the desk footprint, under footprint.min_hull_cover, so the masks
    came from the footprint slab and missed the object (mean IoU 0.02 against 0.98). On the
    exact renders (``effects.clean``), where the seed hull alone decides: with the capture
    effects the first estimate misses it whatever the rule and a retry finds it (0.92)."""
    assert _checked_iou(tmp_path, "synth_handal", 2, "down",
                        "dataset.synth.effects.clean=true") >= 0.95
