"""Score plots: the bars and curves drawn where their values put them (read back from the
pixels of the PNG, in the axes' own frame), objects without GT left out, and degenerate inputs
drawing nothing but still writing an image."""

from __future__ import annotations

import cv2
import numpy as np

from pipeline.metrics.plots import plot_per_object_ap, plot_pr_curve

AP_BLUE, AP50_BLUE = (49, 130, 189), (158, 202, 225)  # the bar colours of plot_per_object_ap
C0, C1 = (31, 119, 180), (255, 127, 14)  # matplotlib's first two line colours


def _rgb(path) -> np.ndarray:
    im = cv2.imread(str(path))
    assert im is not None and im.ndim == 3, path
    return im[:, :, ::-1].astype(int)


def _axes_box(im: np.ndarray) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) pixel of the axes frame: the long dark rows and columns."""
    dark = im.max(axis=2) < 100
    rows = np.flatnonzero(dark.sum(1) > 0.5 * im.shape[1])
    cols = np.flatnonzero(dark.sum(0) > 0.5 * im.shape[0])
    assert len(rows) >= 2 and len(cols) >= 2, "no axes frame found"
    return int(cols[0]), int(rows[0]), int(cols[-1]), int(rows[-1])


def _bars(im: np.ndarray, colour) -> list[tuple[int, int, int, int]]:
    """(x, y, w, h) of the solid areas of ``colour`` bigger than a legend swatch, left to right."""
    m = np.all(im == colour, axis=2).astype(np.uint8)
    n, _, st, _ = cv2.connectedComponentsWithStats(m)
    return sorted(tuple(int(v) for v in st[i, :4]) for i in range(1, n)
                  if st[i, cv2.CC_STAT_AREA] > 500)


def _near(im: np.ndarray, colour, tol: int = 40) -> np.ndarray:
    return np.abs(im - np.array(colour)).sum(2) < tol


def test_per_object_bars_have_the_heights_of_their_ap(tmp_path):
    p = plot_per_object_ap([1, 2, 3], [0.5, -1.0, 0.25], [0.8, -1.0, 0.5], tmp_path / "a.png")
    im = _rgb(p)
    left, top, right, bottom = _axes_box(im)
    ap, ap50 = _bars(im, AP_BLUE), _bars(im, AP50_BLUE)
    assert len(ap) == len(ap50) == 2  # objects 1 and 3; object 2 has no GT: no bar
    px_per_pct = (bottom - top) / 100.0  # y axis 0..100 %
    for bars, values in ((ap, [50, 25]), (ap50, [80, 50])):
        for (x, y, w, h), v in zip(bars, values, strict=True):
            assert abs((y + h) - bottom) <= 1  # standing on the x axis
            assert abs(h - v * px_per_pct) <= 2, (h, v * px_per_pct)
            assert left < x and x + w <= right
    # per object: AP50 on the left, AP on the right, side by side; the two objects in
    # neighbouring slots (no empty slot kept for object 2)
    for (x50, _, w50, _), (x, _, _, _) in zip(ap50, ap, strict=True):
        assert abs(x50 + w50 - x) <= 1
    group = ap[0][0] + ap[0][2] - ap50[0][0]
    assert ap50[1][0] - (ap[0][0] + ap[0][2]) < group / 2


def test_pr_curves_follow_their_precision(tmp_path):
    r = np.linspace(0, 1, 101)
    im = _rgb(plot_pr_curve(r, 1 - r, (1 - r) / 2, tmp_path / "b.png", "t"))
    left, top, right, bottom = _axes_box(im)
    for colour, precision in ((C0, lambda q: 1 - q), (C1, lambda q: (1 - q) / 2)):
        ys, xs = np.nonzero(_near(im, colour))
        k = xs < left + 0.6 * (right - left)  # the legend sits in the upper right
        assert k.sum() > 100, colour
        q = (xs[k] - left) / (right - left)  # recall 0..1 across the axes
        expected = bottom - precision(q) / 1.02 * (bottom - top)  # y axis 0..1.02
        assert np.abs(ys[k] - expected).max() <= 2.0, colour
        assert (xs[k] - left).min() <= 3  # starts at recall 0


def test_undefined_values_draw_nothing_but_still_write_an_image(tmp_path):
    im = _rgb(plot_per_object_ap([1], [-1.0], [-1.0], tmp_path / "c.png"))
    assert _bars(im, AP_BLUE) == [] and _bars(im, AP50_BLUE) == []
    _axes_box(im)
    r = np.linspace(0, 1, 101)
    im = _rgb(plot_pr_curve(r, -np.ones(101), -np.ones(101), tmp_path / "d.png"))
    assert not _near(im, C0).any() and not _near(im, C1).any()
    # a curve undefined at some recalls is drawn where it is defined only
    p50 = np.where(r <= 0.5, 1 - r, -1.0)
    im = _rgb(plot_pr_curve(r, p50, -np.ones(101), tmp_path / "e.png"))
    left, _, right, _ = _axes_box(im)
    xs = np.nonzero(_near(im, C0))[1]
    body = xs[xs < left + 0.6 * (right - left)]
    assert body.max() <= left + 0.5 * (right - left) + 2 and not _near(im, C1).any()
    assert sorted(f.name for f in tmp_path.iterdir()) == ["c.png", "d.png", "e.png"]
