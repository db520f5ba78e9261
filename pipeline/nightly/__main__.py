"""The nightly job: one experiment's DAG end to end, its run record, history, regression check
and report.

    python -m pipeline.nightly --experiment demo [--set KEY=VALUE ...] [--baseline RUN_ID]
        [--fail-on-regression] [--no-report] [-- DVC REPRO ARGS]
    python -m pipeline.nightly --report-only [--baseline RUN_ID] [--fail-on-regression]

1. writes ``experiment.yaml`` (the DAG's matrix) from ``conf/experiment/<name>.yaml``;
2. opens ``outputs/runs/<utc>_<commit>/manifest.json`` as ``running`` (records that an earlier
   run left ``running`` with its process gone become ``interrupted``);
3. runs ``dvc repro`` with a progress line per stage and an ETA (``pipeline.report.dag_run``),
   sampling each stage's wall time and peak memory; Ctrl-C or SIGTERM stops dvc and records
   the run ``interrupted``, a failing stage records it ``failed`` (exit status dvc's);
4. complete: copies the scores, results and GT beside the manifest, appends the run to
   ``outputs/history.parquet``, checks it against the previous complete run of the same
   experiment (or ``--baseline``): per dataset and method the AP difference with its 95%
   paired bootstrap interval over the test images, time per image against a ratio
   (``pipeline.nightly.regress``; margin, ratio and resamples from the experiment's
   ``regression`` block), and writes ``outputs/nightly.{html,md}``;
5. ``--fail-on-regression``: exit 1 when a row is flagged, naming each one.
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import sys
import time
from pathlib import Path
from typing import Any

from pipeline.layout import Layout
from pipeline.nightly import record
from pipeline.nightly.experiment import ExperimentError, load_experiment, write_vars
from pipeline.utils.files import FileFormatError, read_json, write_json

REPO = Path(__file__).resolve().parents[2]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m pipeline.nightly",
                                description=__doc__.split("\n\n")[0])
    p.add_argument("--experiment", default="demo", help="conf/experiment/<name>.yaml")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="KEY=VALUE", help="change an experiment setting for this run")
    p.add_argument("--outputs-root", type=Path, default=Path("outputs"))
    p.add_argument("--baseline", default=None,
                   help="run id to check against (default: the previous complete run of the "
                        "same experiment)")
    p.add_argument("--fail-on-regression", action="store_true",
                   help="exit 1 when the regression check flags a row")
    p.add_argument("--report-only", action="store_true",
                   help="no DAG run: check the latest complete run, rewrite the report")
    p.add_argument("--no-report", action="store_true", help="skip nightly.{html,md}")
    p.add_argument("dvc_args", nargs="*", help="passed to dvc repro (after --)")
    return p


def _on_sigterm(signum, frame):  # noqa: ARG001
    raise KeyboardInterrupt


def _metrics_of(entries: list[dict[str, Any]], run_dir: Path) -> dict[tuple[str, str], dict]:
    from pipeline.report.leaderboard import scores_time

    out = {}
    for e in entries:
        if "scores" not in e:
            continue
        p = run_dir / e["scores"]
        s = read_json(p, "scores file")
        out[(e["dataset"], e["method"])] = {
            "segmentor": e["segmentor"], "source": e["source"], "descriptor": e["descriptor"],
            "AP": s.get("AP"), "AP50": s.get("AP50"), "AP75": s.get("AP75"),
            "AR100": s.get("AR100"), "s_per_image": scores_time(s, p, run_dir),
            "failures": int(sum((s.get("pipeline_failures") or {}).values()))}
    return out


def run(args: argparse.Namespace) -> int:
    from pipeline.report.dag_run import run_dag

    exp = load_experiment(args.experiment, args.overrides)
    write_vars(exp)
    outputs = args.outputs_root
    layout = Layout.at(outputs)
    runs_root = layout.runs()
    runs_root.mkdir(parents=True, exist_ok=True)
    for r in record.mark_stale_runs(runs_root):
        print(f"nightly: run {r} was left running by a process that is gone: recorded as "
              "interrupted")
    code = record.code_version(REPO)
    t0 = time.time()
    run_id = f"{record.utc_stamp(t0)}_{code['commit'][:10]}"
    run_dir = runs_root / run_id
    k = 1
    while run_dir.exists():
        k += 1
        run_dir = runs_root / f"{run_id}-{k}"
    run_id = run_dir.name
    man: dict[str, Any] = {
        "run_id": run_id, "status": "running", "started_utc": record.utc_stamp(t0),
        "pid": os.getpid(), "host": socket.gethostname(), "command": sys.argv,
        "code": code,
        "experiment": {"name": exp["name"], "overrides": exp["overrides"],
                       "file_sha256": record.sha256_file(
                           REPO / "conf" / "experiment" / f"{exp['name']}.yaml"),
                       "resolved": {k: v for k, v in exp.items() if k != "overrides"}},
        "python": sys.version.split()[0], "packages": record.package_versions(),
        "device": record.device_info()}
    mpath = run_dir / record.MANIFEST
    write_json(mpath, man)
    print(f"nightly: run {run_id} (experiment {exp['name']}"
          + (f", {' '.join(exp['overrides'])}" if exp["overrides"] else "") + ")", flush=True)
    old = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        res = run_dag(list(args.dvc_args), timings=layout.dag_timings(), jobs=exp["jobs"])
    finally:
        signal.signal(signal.SIGTERM, old)
    cmds = record.stage_commands(Path.cwd())  # the DAG dvc ran
    configs = record.stage_configs({s: cmds[s] for s in res.plan if s in cmds})
    cache_p = runs_root / ".sha256_cache.json"
    try:
        cache = read_json(cache_p, "checksum cache") if cache_p.is_file() else {}
    except FileFormatError:
        cache = {}
    man["checkpoints"] = record.checkpoints(configs, bool(exp["checkpoints_sha256"]), cache)
    write_json(cache_p, cache)
    man["stages"] = {}
    codes = record.stage_code_digests(Path.cwd() / "experiment.yaml")  # what DVC compared
    for s in res.plan:
        st = ("failed" if s == res.failed_stage else "ran" if s in res.times
              else "unchanged" if s in res.unchanged else "not reached")
        c = configs.get(s, {})
        man["stages"][s] = {"status": st, "cmd": cmds.get(s),
                            "config_digest": c.get("config_digest"),
                            "code_digest": codes.get(s),
                            "wall_s": round(res.times[s], 2) if s in res.times else None,
                            "peak_rss_mb": res.peak_rss_mb.get(s),
                            **({"config_error": c["error"]} if "error" in c else {})}
    man["code_changed"] = record.changed_stages(man, record.last_with_code(runs_root, run_id))
    man["wall_s"] = round(res.total_s, 1)
    man["finished_utc"] = record.utc_stamp()
    man["datasets"] = record.dataset_records(exp, outputs)
    man["failures"] = {"dag": None if res.rc == 0 else {"stage": res.failed_stage,
                                                        "exit_status": res.rc}}
    if res.interrupted:
        man["status"] = "interrupted"
        write_json(mpath, man)
        print(f"nightly: run {run_id} interrupted: recorded in {mpath}", file=sys.stderr)
        return 130
    if res.rc != 0:
        man["status"] = "failed"
        write_json(mpath, man)
        print(f"nightly: run {run_id} failed in stage {res.failed_stage} (dvc exit "
              f"{res.rc}): recorded in {mpath}", file=sys.stderr)
        return res.rc
    entries = record.copy_run_outputs(exp, outputs, run_dir)
    man["scored"] = entries
    man["failures"]["scored"] = {f"{e['dataset']}/{e['method']}": e["pipeline_failures"]
                                 for e in entries
                                 if any((e.get("pipeline_failures") or {}).values())}
    missing = [e["missing"] for e in entries if "missing" in e]
    if missing:
        man["failures"]["missing_scores"] = missing
    man["status"] = "complete"
    from pipeline.nightly.history import append_rows, rows_of_run

    n = append_rows(layout.history(), rows_of_run(man, _metrics_of(entries, run_dir)))
    write_json(mpath, man)
    print(f"nightly: run {run_id} complete in {res.total_s / 60:.1f} min; history "
          f"{layout.history()} has {n} rows; record {mpath}", flush=True)
    return 0


def check_and_report(args: argparse.Namespace, exp_name: str | None) -> int:
    from pipeline.nightly.regress import check_latest, format_flags
    from pipeline.nightly.report import write_nightly_pages

    outputs = args.outputs_root
    check = check_latest(outputs, exp_name, args.baseline)
    if check is not None:
        print(check.summary())
    if not args.no_report:
        md, page = write_nightly_pages(outputs, check)
        print(f"nightly: report {page} (and {md.name})")
    flagged = check.flagged() if check is not None else []
    if flagged and args.fail_on_regression:
        print("nightly: regression: " + format_flags(flagged), file=sys.stderr)
        return 1
    return 0


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        exp_name = None
        if not args.report_only:
            rc = run(args)
            if rc != 0:
                return rc
            exp_name = args.experiment
        return check_and_report(args, exp_name)
    except (ExperimentError, FileFormatError) as e:
        print(f"nightly: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
