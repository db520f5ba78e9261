"""Run the DVC DAG with a progress line per stage, an ETA, and where the time went.

    python -m pipeline.report.dag_run [dvc repro arguments]      # what `make demo` runs

Runs ``dvc repro`` (arguments passed through), echoes its output, and marks every stage it
starts (``Running stage 'x'``) with ``[k/N] elapsed, ETA``: N counts the stages of
``dvc stage list`` (``dvc repro --dry`` stops at the first stage whose inputs do not exist
yet), k those started or found unchanged so far; the ETA sums the wall times of the previous
run (``outputs/dag_timings.json``; on a first run ``assets/dag_timings_2cores.json``, a clean
``make demo`` on 2 cores) for the stages still to come, else extrapolates the mean. At the
end it prints each stage's wall time (sorted, with its share), the total, and writes
``outputs/dag_timings.json``. The exit status is dvc's.

``run_dag`` is the same run as a function (what ``python -m pipeline.nightly`` calls): it also
samples the resident memory of dvc's process tree (every 0.25 s, summed over the processes:
a stage with ``engine.workers=2`` counts both workers) and returns per stage its wall time,
peak memory and whether it ran, was unchanged or failed.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from pipeline.layout import Layout
from pipeline.utils.files import write_json

RUNNING = re.compile(r"^Running stage '([^']+)'")
UNCHANGED = re.compile(r"^Stage '([^']+)' didn't change, skipping")
TIMINGS = Layout.at("outputs").dag_timings()
# the stage times of a clean `make demo` on 2 cores, for the ETA of a first run
REFERENCE = Path(__file__).resolve().parents[2] / "assets" / "dag_timings_2cores.json"


def planned_stages(args: list[str]) -> list[str]:
    """Every stage ``dvc repro`` may visit: all of ``dvc stage list`` without targets, else
    those ``dvc repro --dry`` names."""
    if not [a for a in args if not a.startswith("-")]:
        r = subprocess.run(["dvc", "stage", "list", "--name-only"], capture_output=True,
                           text=True)
        if r.returncode == 0:
            return [ln.strip() for ln in r.stdout.splitlines() if ln.strip()]
    r = subprocess.run(["dvc", "repro", "--dry", *args], capture_output=True, text=True)
    return [m.group(1) for line in r.stdout.splitlines() if (m := RUNNING.match(line))]


def _fmt(s: float) -> str:
    s = int(round(s))
    return f"{s // 60}:{s % 60:02d}"


def timing_table(times: dict[str, float], total: float) -> str:
    """Stages by wall time, longest first, grouped by stage name (``match@...``)."""
    groups: dict[str, list[float]] = {}
    for name, t in times.items():
        groups.setdefault(name.split("@")[0], []).append(t)
    lines = [f"{'stage':<28} {'runs':>4} {'wall':>7} {'share':>6}"]
    for g, ts in sorted(groups.items(), key=lambda kv: -sum(kv[1])):
        lines.append(f"{g:<28} {len(ts):>4} {_fmt(sum(ts)):>7} "
                     f"{100 * sum(ts) / max(total, 1e-9):>5.0f}%")
    lines.append(f"{'total (dvc repro)':<28} {len(times):>4} {_fmt(total):>7}")
    return "\n".join(lines)


@dataclass
class DagResult:
    rc: int
    total_s: float
    times: dict[str, float] = field(default_factory=dict)  # stage -> wall seconds (ran)
    peak_rss_mb: dict[str, float] = field(default_factory=dict)  # stage -> sampled peak
    unchanged: list[str] = field(default_factory=list)
    failed_stage: str | None = None
    plan: list[str] = field(default_factory=list)
    interrupted: bool = False


class _MemorySampler(threading.Thread):
    """Peak resident memory of a process and its descendants, attributed to ``self.stage``."""

    def __init__(self, pid: int, period_s: float = 0.25):
        super().__init__(daemon=True)
        self.pid, self.period_s = pid, period_s
        self.stage: str | None = None
        self.peaks: dict[str, float] = {}
        self._stop = threading.Event()

    def _rss(self) -> float:
        try:
            import psutil
        except ImportError:  # psutil comes with dvc; without it no memory is recorded
            return 0.0
        try:
            root = psutil.Process(self.pid)
            procs = [root, *root.children(recursive=True)]
        except psutil.Error:
            return 0.0
        total = 0
        for p in procs:
            try:
                total += p.memory_info().rss
            except psutil.Error:
                continue
        return total / 2**20

    def run(self) -> None:
        while not self._stop.wait(self.period_s):
            st = self.stage
            if st is not None:
                self.peaks[st] = max(self.peaks.get(st, 0.0), self._rss())

    def stop(self) -> None:
        self._stop.set()


def _signal_group(pid: int, sig: int) -> None:
    try:
        os.killpg(pid, sig)
    except ProcessLookupError:
        pass


def run_dag(args: list[str], timings: Path = TIMINGS, out=None) -> DagResult:
    """``dvc repro args`` with the progress lines, the timing table and ``dag_timings.json``
    (the module docstring); returns what happened per stage. A KeyboardInterrupt (Ctrl-C,
    or SIGTERM turned into one by the caller) stops dvc and returns ``interrupted``."""
    out = sys.stdout if out is None else out  # looked up per call (a replaced stdout too)
    plan = planned_stages(args)
    previous: dict[str, float] = {}
    own: dict[str, float] = {}  # this checkout's own last timings: kept in the file
    for source in (timings, REFERENCE):  # this checkout's last run, else the reference run
        if source.is_file():
            try:
                previous = json.loads(source.read_text()).get("stages", {})
            except (json.JSONDecodeError, AttributeError):
                previous = {}
            if previous:
                own = previous if source == timings else {}
                break
    print(f"dag_run: {len(plan)} stages in the DAG", file=out, flush=True)
    t_start = time.perf_counter()
    res = DagResult(rc=0, total_s=0.0, plan=plan)
    current, t_cur = None, t_start
    seen: set[str] = set()

    def close(now: float) -> None:
        nonlocal current
        if current is not None:
            res.times[current] = now - t_cur
            current = None

    def eta(now: float) -> str:
        left = [s for s in plan if s not in seen]
        if not left:
            return "0:00"
        known = [previous[s] for s in left if s in previous]
        if len(known) == len(left):
            return _fmt(sum(known))
        mean = (now - t_start) / max(len(res.times) + (current is not None), 1)
        return f"~{_fmt(mean * len(left))}"

    # its own process group: an interrupt reaches dvc *and* the stage it runs (dvc ignores
    # SIGINT while a stage runs, counting on the terminal to signal the whole group)
    proc = subprocess.Popen(["dvc", "repro", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, bufsize=1,
                            start_new_session=True)
    assert proc.stdout is not None
    sampler = _MemorySampler(proc.pid)
    sampler.start()
    try:
        for line in proc.stdout:
            now = time.perf_counter()
            m = RUNNING.match(line)
            u = UNCHANGED.match(line)
            if m:
                close(now)
                current, t_cur = m.group(1), now
                sampler.stage = current
                seen.add(current)
                print(f"[{len(seen)}/{len(plan)}] {current}  elapsed {_fmt(now - t_start)}, "
                      f"ETA {eta(now)}", file=out, flush=True)
            elif u:
                close(now)
                sampler.stage = None
                seen.add(u.group(1))
                res.unchanged.append(u.group(1))
            out.write(line)
            out.flush()
        res.rc = proc.wait()
    except KeyboardInterrupt:
        res.interrupted = True
        _signal_group(proc.pid, signal.SIGINT)  # the stage stops, then dvc
        try:
            res.rc = proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            _signal_group(proc.pid, signal.SIGKILL)
            res.rc = proc.wait()
    finally:
        sampler.stop()
    end = time.perf_counter()
    if res.rc != 0 and current is not None:
        res.failed_stage = current
    close(end)
    res.total_s = end - t_start
    res.peak_rss_mb = {k: round(v, 1) for k, v in sampler.peaks.items()}
    print("\nWhere the time went:\n" + timing_table(res.times, res.total_s), file=out,
          flush=True)
    if res.times:
        merged = {**own, **{k: round(v, 2) for k, v in res.times.items()}}
        write_json(timings, {"total_seconds_last_run": round(res.total_s, 2),
                             "exit_status": res.rc, "stages": merged})
    return res


def main(argv: list[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    return run_dag(args).rc


if __name__ == "__main__":
    sys.exit(main())
