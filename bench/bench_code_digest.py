"""What following the code costs: the code digest of each stage (``pipeline.engine.code``).

    python bench/bench_code_digest.py [--repeats 5]

Per stage module of the DAG, the median time of its digest (import closure + parsed-code
digest of every module in it) cold (no cache: what the first start after a code change pays
for the files that changed) and warm (the content cache under the outputs root: what every
other stage start pays); and the time ``python -m pipeline.nightly.experiment demo`` spends
on the digests of the demo DAG's 52 stages (the part of a no-op ``make demo`` rerun that is
new). Prints a table; writes bench/results/bench_code_digest.json.
"""

from __future__ import annotations

import argparse
import copy
import json
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pipeline.engine.code import Analyser, group_targets, stage_builds, stage_code  # noqa: E402
from pipeline.nightly.experiment import (  # noqa: E402
    STAGE_MODULES,
    add_code,
    dag_vars,
    group_choices,
    load_experiment,
)


def _median_ms(f, repeats: int, cpu: bool = False) -> float:
    """Median wall (``cpu``: process CPU) milliseconds of ``f()``."""
    clock = time.process_time if cpu else time.perf_counter
    out = []
    for _ in range(repeats):
        t = clock()
        f()
        out.append((clock() - t) * 1e3)
    return statistics.median(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    args = p.parse_args(argv)
    exp = load_experiment("demo")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "code.json"
        for module in sorted(set(STAGE_MODULES.values())):
            choices = group_choices(exp, {"seg": exp["segmentors"][0]})
            names = sorted({t for g in stage_builds(module) for t in group_targets(g, choices[g])})
            n = len(stage_code(module, names).files)
            cold = _median_ms(lambda m=module, t=names: stage_code(m, t, Analyser()), args.repeats)

            def warm(m=module, t=names):
                a = Analyser(cache)
                stage_code(m, t, a)
                a.save()

            warm()
            rows.append({"stage module": module, "modules": n, "cold_ms": round(cold, 1),
                         "warm_ms": round(_median_ms(warm, args.repeats), 1),
                         "warm_cpu_ms": round(_median_ms(warm, args.repeats, cpu=True), 1)})
        vars_ = dag_vars(exp)  # (warms the cache under outputs/)
        dag_ms = _median_ms(lambda: dag_vars(exp), args.repeats)
        code_ms = _median_ms(lambda: add_code(copy.deepcopy(vars_), exp), args.repeats)
        code_cpu_ms = _median_ms(lambda: add_code(copy.deepcopy(vars_), exp), args.repeats,
                                 cpu=True)
    print(f"{'stage module':34s} {'modules':>7s} {'cold ms':>8s} {'warm ms':>8s} "
          f"{'warm CPU ms':>11s}")
    for r in rows:
        print(f"{r['stage module']:34s} {r['modules']:7d} {r['cold_ms']:8.1f} "
              f"{r['warm_ms']:8.1f} {r['warm_cpu_ms']:11.1f}")
    print(f"experiment.yaml's vars of the demo DAG: {dag_ms:.0f} ms, of which the 52 stage "
          f"digests (warm cache) {code_ms:.0f} ms ({code_cpu_ms:.0f} ms CPU)")
    out = ROOT / "bench" / "results" / "bench_code_digest.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"machine": platform.platform(), "processor": platform.processor(),
                               "repeats": args.repeats, "stages": rows,
                               "dag_vars_demo_ms": round(dag_ms, 1),
                               "add_code_demo_ms": round(code_ms, 1),
                               "add_code_demo_cpu_ms": round(code_cpu_ms, 1)}, indent=2) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
