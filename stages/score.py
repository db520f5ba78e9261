"""Stage ``score``: BOP results JSON + dataset GT -> BOP scores, per-object AP, PR curves,
and the leaderboard across every scored dataset x segmenter.

    python -m stages.score dataset=synth_hopev2 segmentor=classical

Reads ``outputs/<ds>/results/<method>_<ds>-<split>.json`` (``method`` as the match stage names
it: ``gfreedet-<seg>``, ``cnos-<seg>`` for CAD templates) and the GT of
``cfg.dataset.root`` (split, modalities, targets file of the dataset config), in the raw
pixels of the mask files as the toolkit reads them. A split without any GT (the test split of
a real dataset: its GT is private) is said so in one line and skipped (exit 0). Writes
``outputs/<ds>/scores/<run>/`` with ``run = <seg>`` (static templates) or ``<seg>-<source>``:
``scores.json`` (BOP field names; ``pipeline_failures`` = failed work units + skipped items
(images a finished unit left out) per stage from the dataset's ``report.json`` files,
``pipeline_problems`` the same split by kind and reason), ``per_object_ap.csv``, ``pr_curve.csv``,
``per_object_ap.png``, ``pr_curve.png``, ``report.json``. The COCO GT of the targets is kept
in ``scores/gt_cache/`` (keyed by the settings and the annotation files' stamps) so that
scoring the next segmenter does not re-read every mask. Then re-renders
``outputs/leaderboard.{md,html}`` and prints a short AP report.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

from pipeline.bop.dataset import BopDataset
from pipeline.cli import entry
from pipeline.config import CONF_DIR, dataset_out_dir, load_config
from pipeline.engine import run_units, stage_main, write_report
from pipeline.engine.lock import lock_dir
from pipeline.matching.naming import method_name, results_file_name
from pipeline.metrics.evaluate import (
    collect_pipeline_problems,
    format_report,
    score_results_file,
    write_scores,
)
from pipeline.report.leaderboard import write_leaderboard
from pipeline.report.plots import plot_per_object_ap, plot_pr_curve
from pipeline.utils.files import FileFormatError, read_json

log = logging.getLogger("stages.score")


def run_name(seg: str, source: str) -> str:
    """Folder of one scored run under ``scores/``: ``<seg>``, or ``<seg>-<source>``."""
    return seg if source == "static" else f"{seg}-{source}"


def _reasons(errors: list[dict]) -> dict[str, int]:
    out: dict[str, int] = {}
    for e in errors:
        out[e["error"]] = out.get(e["error"], 0) + 1
    return dict(sorted(out.items()))


def _not_used_upstream(root: Path, source: str) -> tuple[str, ...]:
    """Upstream stage folders whose failures did not reach these results: the Gaussian fit and
    the onboarding masks for CAD templates; the estimated masks when the fit used the
    dataset's shipped ones (``masks`` of ``gaussians/metrics.json``)."""
    if source != "static":
        return ("gaussians", "onboarding_masks")
    fit = root / "gaussians" / "metrics.json"
    try:
        masks = read_json(fit, "fit metrics").get("masks", "estimated") if fit.is_file() \
            else "estimated"
    except FileFormatError:
        masks = "estimated"
    return () if masks == "estimated" else ("onboarding_masks",)


@stage_main("score")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    sc = cfg.score
    root = dataset_out_dir(cfg)
    seg, source, ds_name = cfg.segmentor.name, cfg.templates.source, cfg.dataset.name
    method = method_name(cfg)
    results_path = root / "results" / results_file_name(cfg)
    out = root / "scores" / run_name(seg, source)
    state: dict = {}
    try:
        gt_less = not BopDataset.from_config(cfg.dataset).has_gt()
    except FileFormatError:
        gt_less = False  # the unit below reports the missing folder or file
    if gt_less:  # a test split of a real dataset: its GT is private to the BOP server
        print(f"score: {ds_name} split {cfg.dataset.split} has no GT (no scene_gt*.json in any "
              f"scene): not scored; the results file {results_path} is the product "
              f"(python -m stages.submission)")
        return 0
    lock_dir(out, float(cfg.engine.get("lock_wait_s", 0)))  # one scoring of this run at a time

    def work(_key: str) -> None:
        ds = BopDataset.from_config(cfg.dataset)
        scores = score_results_file(
            ds, results_path, cfg.dataset.targets_file, float(sc.visib_gt_min), str(sc.evaluator),
            list(sc.iou_thresholds), list(sc.max_dets), float(sc.time_tolerance_s),
            gt_cache_dir=root / "scores" / "gt_cache" if sc.gt_cache else None,
            skip_broken_gt=bool(sc.get("skip_broken_gt", False)))
        problems = collect_pipeline_problems(root, {
            "proposals": [seg], "results": [method], "templates": [source],
            "descriptors": [cfg.descriptor.name, source]},
            exclude=_not_used_upstream(root, source))
        if scores.gt_errors:  # target images whose GT files are broken: not scored
            problems["score"] = {"failed_units": 0, "skipped_items": len(scores.gt_errors),
                                 "skipped_by_reason": _reasons(scores.gt_errors)}
        failures = {k: v["failed_units"] + v["skipped_items"] for k, v in problems.items()}
        meta = {"dataset": ds_name, "method": method, "segmentor": seg, "source": source,
                "descriptor": cfg.descriptor.name, "split": cfg.dataset.split,
                "targets": cfg.dataset.targets_file, "results_file": str(results_path)}
        write_scores(out, scores, meta, failures, pipeline_problems=problems)
        if sc.plots:
            title = f"{method} on {ds_name}"
            plot_per_object_ap([o.obj_id for o in scores.per_object],
                               [o.AP for o in scores.per_object],
                               [o.AP50 for o in scores.per_object], out / "per_object_ap.png",
                               f"per-object AP: {title}")
            plot_pr_curve(scores.recall_thresholds, scores.precision_iou50,
                          scores.precision_mean, out / "pr_curve.png", f"PR: {title}")
        state["scores"], state["failures"] = scores, failures

    report = run_units("score", [f"{ds_name}/{run_name(seg, source)}"], work,
                       fail_fast=bool(cfg.engine.fail_fast), progress=False)
    write_report(out / "report.json", report.to_dict(), report)
    md = html = None
    if sc.write_leaderboard:
        ref = Path(sc.reference_md)
        if not ref.is_absolute():
            ref = CONF_DIR.parent / ref
        md, html = write_leaderboard(cfg.outputs_root, ref)
    if "scores" not in state:
        for f in report.failed:
            msg = " | ".join(x.strip() for x in f.message.splitlines() if x.strip())
            print(f"score {f.key} failed: {f.error}: {msg}", file=sys.stderr)
        return 1
    print(format_report(state["scores"], f"{method} on {ds_name}"))
    if any(state["failures"].values()):
        print("failed units / skipped items of earlier stages: " + ", ".join(
            f"{k} {v}" for k, v in state["failures"].items() if v))
    print(f"scores: {out / 'scores.json'}" + (f" | leaderboard: {md} , {html}" if md else ""))
    return 0


if __name__ == "__main__":
    entry(__name__, main)
