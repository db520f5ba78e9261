import numpy as np
import pytest

from pipeline.bop.camera import Camera
from pipeline.render.viewpoints import icosphere, look_at_poses


@pytest.mark.parametrize(("level", "n"), [(0, 42), (1, 162), (2, 642)])
def test_icosphere_counts_match_cnos_levels(level, n):
    v = icosphere(level)
    assert v.shape == (n, 3)
    assert np.allclose(np.linalg.norm(v, axis=1), 1.0)
    assert len(np.unique(np.round(v, 9), axis=0)) == n
    # near-uniform: every vertex has a neighbour at about the same distance
    d = np.linalg.norm(v[:, None] - v[None], axis=-1) + 10 * np.eye(n)
    nn = d.min(1)
    assert nn.max() / nn.min() < 1.3


def test_look_at_poses_centre_the_object_and_keep_up_up():
    dirs = icosphere(1)
    centre = np.array([5.0, -3.0, 10.0])
    R, t = look_at_poses(dirs, centre, 400.0, np.array([0.0, 0.0, 1.0]))
    assert np.allclose(R @ R.transpose(0, 2, 1), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(R), 1.0)
    cam = Camera("pinhole", 200.0, 200.0, 111.5, 111.5, 224, 224)
    for i in range(len(R)):
        pc = R[i] @ centre + t[i]
        assert np.allclose(pc, [0, 0, 400.0])  # the centre is on the optical axis
        uv, _ = cam.project(pc[None])
        assert np.allclose(uv, [[111.5, 111.5]])
        if abs(dirs[i, 2]) < 1 - 1e-6:
            # object +z points up in the image: its image direction has negative v
            up_c = R[i] @ np.array([0.0, 0.0, 1.0])
            assert up_c[1] < 0 and abs(up_c[0]) < 1e-9


def test_poles_are_handled_deterministically():
    R, t = look_at_poses(np.array([[0.0, 0, 1], [0.0, 0, -1]]), np.zeros(3), 100.0)
    assert np.isfinite(R).all() and np.allclose(np.linalg.det(R), 1.0)
    assert np.allclose(R[0, 2], [0, 0, -1]) and np.allclose(R[1, 2], [0, 0, 1])
    R2, _ = look_at_poses(np.array([[0.0, 0, 1]]), np.zeros(3), 100.0)
    assert np.array_equal(R2[0], R[0])
