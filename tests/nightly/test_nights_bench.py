"""``bench/bench_nights.py`` copies one complete run record night after night and times the
nightly's bookkeeping (history, regression check, pages) at the sizes asked (issue 37, part 2:
the history's time after many nights), here on a run record built as the nightly writes one."""

from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd

from tests.bench_script import ROOT, load_script
from tests.nightly.test_regression_bench import DS, METHOD, SETTINGS, _gt, _results


def test_nights_bench_times_each_part_and_the_history_grows(tmp_path):
    rp = load_script("bench/bench_regression_power.py")
    n = 20
    runs = tmp_path / "src" / "runs"
    rp.write_run(runs, "20000101T000000Z_src", "x", {**SETTINGS, "datasets": [DS]}, DS,
                 METHOD, _gt(n), _results(tmp_path / "res" / f"{METHOD}_{DS}-test.json", n))
    src = next(runs.iterdir())
    out = tmp_path / "nights.json"
    r = subprocess.run([sys.executable, str(ROOT / "bench" / "bench_nights.py"), "--run",
                        str(src), "--at", "1,4", "--work", str(tmp_path / "work"), "--out",
                        str(out)], capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    got = json.loads(out.read_text())
    assert [row["nights"] for row in got["rows"]] == [1, 4]
    for row in got["rows"]:
        assert all(row[p] >= 0 for p in ("read_manifests", "sync_history", "check_latest",
                                         "nightly_pages"))
    hist = pd.read_parquet(tmp_path / "work" / "outputs" / "history.parquet")
    assert hist["run_id"].nunique() == 4  # every night's rows, none twice
    assert got["rows"][1]["history_rows"] == 4 * got["rows"][0]["history_rows"]
    assert (tmp_path / "work" / "outputs" / "nightly.md").is_file()
    assert "growth" in r.stdout


def test_nights_bench_refuses_a_run_that_is_not_complete(tmp_path):
    d = tmp_path / "run"
    d.mkdir()
    (d / "manifest.json").write_text(json.dumps({"run_id": "x", "status": "running"}))
    r = subprocess.run([sys.executable, str(ROOT / "bench" / "bench_nights.py"), "--run",
                        str(d), "--work", str(tmp_path / "w")], capture_output=True, text=True,
                       cwd=ROOT, timeout=300)
    assert r.returncode == 2 and "not a complete run" in r.stderr


def test_a_year_of_runs_gets_a_readable_axis(tmp_path):
    """A history plot labels at most about a dozen runs, the newest always among them: the
    365 labels of a year of nights took 37 s a page to draw."""
    from pipeline.nightly.report import MAX_TICKS, plot_dataset, run_ticks

    assert run_ticks(5) == [0, 1, 2, 3, 4] and run_ticks(0) == []
    for n in (13, 30, 365, 1000):
        t = run_ticks(n)
        assert t[0] == 0 and t[-1] == n - 1 and len(t) <= MAX_TICKS + 1
        assert t == sorted(set(t))
    runs = [f"2026{d // 28 + 1:02d}{d % 28 + 1:02d}T020000Z_x" for d in range(365)]
    hist = pd.DataFrame([{"run_id": r, "dataset": "synth_hopev2", "method": "cnos-oracle",
                          "metric": m, "value": v} for r in runs
                         for m, v in (("AP", 0.6), ("s_per_image", 0.02))])
    png = plot_dataset(hist, "synth_hopev2", tmp_path / "p.png")
    assert png.stat().st_size > 0
