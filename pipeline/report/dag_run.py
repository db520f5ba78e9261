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
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

from pipeline.utils.files import write_json

RUNNING = re.compile(r"^Running stage '([^']+)'")
UNCHANGED = re.compile(r"^Stage '([^']+)' didn't change, skipping")
TIMINGS = Path("outputs") / "dag_timings.json"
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


def main(argv: list[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    plan = planned_stages(args)
    previous: dict[str, float] = {}
    for source in (TIMINGS, REFERENCE):  # this checkout's last run, else the reference run
        if source.is_file():
            try:
                previous = json.loads(source.read_text()).get("stages", {})
            except (json.JSONDecodeError, AttributeError):
                previous = {}
            if previous:
                break
    print(f"dag_run: {len(plan)} stages in the DAG", flush=True)
    t_start = time.perf_counter()
    times: dict[str, float] = {}
    current, t_cur = None, t_start
    seen: set[str] = set()

    def close(now: float) -> None:
        nonlocal current
        if current is not None:
            times[current] = now - t_cur
            current = None

    def eta(now: float) -> str:
        left = [s for s in plan if s not in seen]
        if not left:
            return "0:00"
        known = [previous[s] for s in left if s in previous]
        if len(known) == len(left):
            return _fmt(sum(known))
        mean = (now - t_start) / max(len(times) + (current is not None), 1)
        return f"~{_fmt(mean * len(left))}"

    proc = subprocess.Popen(["dvc", "repro", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, bufsize=1)
    assert proc.stdout is not None
    for line in proc.stdout:
        now = time.perf_counter()
        m = RUNNING.match(line)
        u = UNCHANGED.match(line)
        if m:
            close(now)
            current, t_cur = m.group(1), now
            seen.add(current)
            print(f"[{len(seen)}/{len(plan)}] {current}  elapsed {_fmt(now - t_start)}, "
                  f"ETA {eta(now)}", flush=True)
        elif u:
            close(now)
            seen.add(u.group(1))
        sys.stdout.write(line)
        sys.stdout.flush()
    rc = proc.wait()
    end = time.perf_counter()
    close(end)
    total = end - t_start
    print("\nWhere the time went:\n" + timing_table(times, total), flush=True)
    if times:
        merged = {**previous, **{k: round(v, 2) for k, v in times.items()}}
        write_json(TIMINGS, {"total_seconds_last_run": round(total, 2), "exit_status": rc,
                             "stages": merged})
    return rc


if __name__ == "__main__":
    sys.exit(main())
