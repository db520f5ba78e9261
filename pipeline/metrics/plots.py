"""Score plots as PNG files: per-object AP bars and precision-recall curves.

``dvc plots`` renders the CSVs of the score stage itself (``per_object_ap.csv``,
``pr_curve.csv``); these PNGs are the same data for a reader without DVC. Matplotlib runs
on the Agg backend (no display); files are written atomically.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pipeline.utils.files import atomic_write


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display), for every figure the pipeline draws."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def plot_per_object_ap(
    obj_ids: Sequence[int],  # [K]
    ap: Sequence[float],  # [K] AP in [0, 1], -1 = no GT (not drawn)
    ap50: Sequence[float],  # [K]
    path: str | Path,
    title: str = "",
) -> Path:
    """Bars of AP (IoU .50:.95) and AP50 per object id; objects without GT are left out."""
    plt = pyplot()
    ids = np.asarray(obj_ids)
    a, a50 = np.asarray(ap, float), np.asarray(ap50, float)
    keep = a > -1
    ids, a, a50 = ids[keep], a[keep], a50[keep]
    fig, ax = plt.subplots(figsize=(max(4.0, 0.35 * len(ids) + 1.5), 3.2), dpi=100)
    x = np.arange(len(ids))
    ax.bar(x - 0.2, 100 * a50, 0.4, label="AP50", color="#9ecae1")
    ax.bar(x + 0.2, 100 * a, 0.4, label="AP", color="#3182bd")
    ax.set_xticks(x, [str(i) for i in ids], fontsize=7)
    ax.set_xlabel("object id")
    ax.set_ylabel("AP (%)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(title or "per-object AP", fontsize=9)
    if not len(ids):
        ax.text(0.5, 0.5, "no object with GT", ha="center", va="center", transform=ax.transAxes)
    fig.tight_layout()
    out = atomic_write(path, lambda tmp: fig.savefig(tmp, format="png"))
    plt.close(fig)
    return out


def plot_pr_curve(
    recall: Sequence[float],  # [R] recall thresholds
    precision_iou50: Sequence[float],  # [R], -1 = undefined
    precision_mean: Sequence[float],  # [R]
    path: str | Path,
    title: str = "",
) -> Path:
    """Precision vs recall at IoU 0.5 and averaged over IoU .50:.95 (mean over objects)."""
    plt = pyplot()
    r = np.asarray(recall, float)
    fig, ax = plt.subplots(figsize=(4.2, 3.4), dpi=100)
    drawn = 0
    for p, label, style in ((precision_iou50, "IoU 0.50", "-"),
                            (precision_mean, "IoU .50:.95", "--")):
        p = np.asarray(p, float)
        if np.all(p < 0):
            continue
        ax.plot(r, np.where(p < 0, np.nan, p), style, label=label)
        drawn += 1
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.grid(alpha=0.3)
    if drawn:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no object with GT", ha="center", va="center", transform=ax.transAxes)
    ax.set_title(title or "precision-recall", fontsize=9)
    fig.tight_layout()
    out = atomic_write(path, lambda tmp: fig.savefig(tmp, format="png"))
    plt.close(fig)
    return out
