"""Visual hull kernels against their slow references, and desk-model helpers."""

import numpy as np
from omegaconf import OmegaConf

from pipeline.bop.camera import Camera
from pipeline.onboarding.desk import masked_median, masked_median_reference
from pipeline.onboarding.geometry import Plane, estimate_up, intersect_plane
from pipeline.onboarding.hull import (
    VoxelHull,
    carve,
    carve_reference,
    carve_votes,
    largest_components,
    mask_distances,
    silhouette,
    silhouette_reference,
)
from tests.onboarding.toy_scene import render_sequence

HULL_CFG = OmegaConf.create({"tol_px": 1.0, "min_seen": 3, "min_seen_frac": 0.5,
                             "miss_frac": 0.1, "min_miss": 1, "below_tol": 0.5,
                             "min_component_frac": 0.2})


def _seq():
    seq, gts = render_sequence(n_frames=6, width=48, height=40, seed=1)
    return seq, gts


def test_carve_votes_match_reference():
    seq, gts = _seq()
    rng = np.random.default_rng(0)
    pts = rng.uniform(-60, 60, (150, 3))
    fast = carve_votes(pts, 6.0, mask_distances(gts), seq.cameras, seq.R, seq.t_mm, 1.0)
    slow = carve_reference(pts, 6.0, gts, seq.cameras, seq.R, seq.t_mm, 1.0)
    np.testing.assert_array_equal(fast[0], slow[0])
    # distances at the rounded pixel: the precise distance transform equals brute force
    np.testing.assert_array_equal(fast[1], slow[1])
    assert fast[1].max() == len(gts) and fast[1].min() < len(gts)  # the test discriminates


def test_hull_contains_object_and_silhouette_matches_reference():
    seq, gts = _seq()
    hull = carve(np.full(3, -80.0), np.full(3, 80.0), 24, gts, seq.cameras, seq.R, seq.t_mm,
                 None, HULL_CFG)
    assert 0 < hull.n < 24 ** 3 // 4
    for i in range(len(gts)):
        fast = silhouette(hull, seq.cameras[i], seq.R[i], seq.t_mm[i])
        slow = silhouette_reference(hull, seq.cameras[i], seq.R[i], seq.t_mm[i])
        np.testing.assert_array_equal(fast, slow)
        # the hull covers the true silhouette (a hull is a superset of the object)
        assert (fast & gts[i]).sum() >= 0.97 * gts[i].sum()


def test_largest_components():
    occ = np.zeros((8, 8, 8), bool)
    occ[1:4, 1:4, 1:4] = True  # 27 voxels
    occ[6, 6, 6] = True  # a stray voxel
    kept = largest_components(occ, 0.2)
    assert kept.sum() == 27 and not kept[6, 6, 6]


def test_extrusion_fills_columns_down():
    occ = np.zeros((3, 3, 5), bool)
    occ[1, 1, 3] = True
    idx = np.argwhere(occ)
    h = VoxelHull(idx * 2.0, 2.0, np.zeros(3), np.eye(3), occ)
    e = h.extruded()
    assert e.n == 4 and e.occupied[1, 1, :4].all() and not e.occupied[1, 1, 4]


def test_silhouette_of_rotated_grid_fisheye():
    cam = Camera("equidistant", 20.0, 20.0, 23.5, 19.5, 48, 40)
    basis = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))[0].T
    occ = np.random.default_rng(4).random((6, 5, 4)) > 0.5
    h = VoxelHull((np.argwhere(occ) * 5.0) @ basis + [-15, -12, -10], 5.0,
                  np.array([-15.0, -12, -10]), basis, occ)
    R, t = np.eye(3), np.array([0.0, 0.0, 120.0])
    np.testing.assert_array_equal(silhouette(h, cam, R, t), silhouette_reference(h, cam, R, t))


def test_masked_median_matches_reference():
    rng = np.random.default_rng(0)
    S = rng.integers(0, 255, (7, 5, 4, 3)).astype(np.float32)
    ok = rng.random((7, 5, 4)) > 0.4
    ok[:, 0, 0] = False
    med, cnt = masked_median(S, ok)
    np.testing.assert_array_equal(med, masked_median_reference(S, ok))
    np.testing.assert_array_equal(cnt, ok.sum(0))


def test_up_and_plane_intersection():
    seq, _ = _seq()
    up = estimate_up(seq.R, seq.t_mm, 0.02)
    assert abs(up @ [0, 0, 1.0]) > 0.999  # the toy object's z axis is the world's up
    p = Plane(up, -50.0)
    pts, hit = intersect_plane(np.array([0, 0, 100.0]), np.array([[0, 0, -1.0], [0, 0, 1.0]]), p)
    assert hit.tolist() == [True, False]
    np.testing.assert_allclose(pts[0] @ up, -50.0, atol=1e-9)
