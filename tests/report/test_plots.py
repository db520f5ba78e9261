"""Score plots are written as decodable PNGs, also for degenerate inputs."""

from __future__ import annotations

import cv2
import numpy as np

from pipeline.report.plots import plot_per_object_ap, plot_pr_curve


def test_plots(tmp_path):
    p = plot_per_object_ap([1, 2, 3], [0.5, -1.0, 0.25], [0.8, -1.0, 0.5], tmp_path / "a.png")
    assert cv2.imread(str(p)).shape[2] == 3
    r = np.linspace(0, 1, 101)
    p = plot_pr_curve(r, 1 - r, (1 - r) / 2, tmp_path / "b.png", "t")
    assert cv2.imread(str(p)) is not None
    # nothing to draw: still a valid image
    p = plot_per_object_ap([1], [-1.0], [-1.0], tmp_path / "c.png")
    assert cv2.imread(str(p)) is not None
    p = plot_pr_curve(r, -np.ones(101), -np.ones(101), tmp_path / "d.png")
    assert cv2.imread(str(p)) is not None
    assert sorted(f.name for f in tmp_path.iterdir()) == ["a.png", "b.png", "c.png", "d.png"]
