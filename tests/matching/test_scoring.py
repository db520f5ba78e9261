"""Vectorised matching scores against the loop reference, and their edge cases."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pipeline.matching.scoring import TemplateBank, score_proposals, score_reference


def _unit(x: np.ndarray) -> np.ndarray:
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def _random_case(seed: int, n=7, d=16, dp=8, p=9, q=9, counts=(6, 2, 4)):
    rng = np.random.default_rng(seed)
    obj = np.concatenate([np.full(c, o) for o, c in zip((3, 8, 11), counts, strict=True)])
    rng.shuffle(obj)
    t = len(obj)
    tcls = _unit(rng.normal(size=(t, d)))
    tpat = _unit(rng.normal(size=(t, q, dp))).astype(np.float16).astype(np.float32)
    tval = rng.random((t, q)) > 0.3
    tval[0] = False  # a template with no valid patch
    qcls = _unit(rng.normal(size=(n, d)) + 2.0 * tcls[rng.integers(0, t, n)])
    qpat = _unit(rng.normal(size=(n, p, dp)))
    qval = rng.random((n, p)) > 0.4
    qval[0] = False  # a proposal with no valid patch
    return obj, tcls, tpat, tval, qcls, qpat, qval


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("visible_ratio", [False, True])
def test_scores_match_reference(seed, visible_ratio):
    obj, tcls, tpat, tval, qcls, qpat, qval = _random_case(seed)
    bank = TemplateBank.build(obj, np.arange(len(obj)), tcls, tpat, tval)
    ms = score_proposals(torch.from_numpy(qcls).float(), torch.from_numpy(qpat).float(),
                         torch.from_numpy(qval), bank, top_k=5, visible_ratio=visible_ratio,
                         chunk=3)
    r_obj, r_g, r_l, r_f, r_t = score_reference(qcls, qpat, qval, obj, tcls, tpat, tval, 5,
                                                visible_ratio)
    np.testing.assert_array_equal(ms.obj_id.numpy(), r_obj)
    np.testing.assert_array_equal(ms.best_template.numpy(), r_t)
    np.testing.assert_allclose(ms.global_score.numpy(), r_g, atol=1e-5)
    np.testing.assert_allclose(ms.local_score.numpy(), r_l, atol=1e-5)
    np.testing.assert_allclose(ms.score.numpy(), r_f, atol=1e-5)
    assert ms.local_score[0].item() == 0.0  # no valid proposal patch


def test_top_k_uses_all_templates_when_fewer():
    # object 8 has 2 templates < K = 5: its global score is the mean of both
    d = 4
    tcls = np.eye(d)[[0, 1, 2, 2, 2, 2, 2]].astype(np.float32)
    obj = np.array([8, 8, 5, 5, 5, 5, 5])
    q = np.array([[1.0, 1.0, 0.0, 0.0]]) / np.sqrt(2)
    pat = np.zeros((7, 1, d), np.float32)
    pat[:, 0, 0] = 1
    bank = TemplateBank.build(obj, np.arange(7), tcls, pat, np.ones((7, 1), bool))
    ms = score_proposals(torch.tensor(q).float(), torch.ones(1, 1, d) / 2, torch.ones(1, 1,
                         dtype=torch.bool), bank, top_k=5)
    assert ms.obj_id.item() == 8
    assert ms.global_score.item() == pytest.approx(1 / np.sqrt(2), abs=1e-6)
    assert ms.per_object[0, 0].item() == pytest.approx(0.0)  # object 5 (index 0): cos 0


def test_perfect_match_scores_one():
    rng = np.random.default_rng(0)
    tcls = _unit(rng.normal(size=(6, 8))).astype(np.float32)
    tpat = _unit(rng.normal(size=(6, 4, 8))).astype(np.float32)
    obj = np.array([1, 1, 1, 2, 2, 2])
    bank = TemplateBank.build(obj, np.arange(6), tcls, tpat, np.ones((6, 4), bool),
                              patch_dtype=torch.float32)
    ms = score_proposals(torch.from_numpy(np.repeat(tcls[4:5], 1, 0)),
                         torch.from_numpy(tpat[4:5]), torch.ones(1, 4, dtype=torch.bool), bank,
                         top_k=1)
    assert ms.obj_id.item() == 2 and ms.best_template.item() == 4
    assert ms.score.item() == pytest.approx(1.0, abs=1e-6)
