"""A capacity plan for the real night: measured per-unit costs times the real BOP-H3 sizes.

CPU: each stage instance of a DAG run (``dag_timings.json``: stage name -> wall seconds) over
the units it had (the experiment's dataset configs: objects, sequences, test images; what a
unit is per stage: ``conf/plan/<plan>.yaml`` ``units``). One run gives seconds per unit: with
its stages' reports (``loop_seconds``: the run's checkout) the units' loop per unit and the
rest of the wall as a fixed part; without them its fixed start-up counted per unit, an upper
bound. Runs at two or more sizes give a fixed part and a slope (least squares). ``check_plan``
holds the plan against a run measured at its sizes. GPU: the report files of
``gpu.reports`` (seconds / n_done per object or sequence; the match reports' time split per
image). Memory and disk: the template
descriptors (the descriptor's shape), the proposals held per image, and the measured run's
bytes on disk per unit where its outputs are there.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pipeline.layout import Layout
from pipeline.utils.files import FileFormatError, read_json

UNIT_KINDS = ("object", "sequence", "image", "sequence+image", "run")


def stage_kind(name: str) -> tuple[str, str | None]:
    """``propose@synth_hopev2-classical`` -> (``propose``, ``synth_hopev2``); ``leaderboard``
    -> (``leaderboard``, None)."""
    kind, _, rest = name.partition("@")
    return kind, (rest.split("-")[0] if rest else None)


def unit_count(sizes: Mapping[str, int], unit: str) -> int:
    """The number of units of kind ``unit`` in a dataset of ``sizes`` (object, sequence,
    image counts)."""
    if unit == "run":
        return 1
    if unit == "sequence+image":
        return int(sizes["sequence"]) + int(sizes["image"])
    if unit not in UNIT_KINDS:
        raise ValueError(f"plan units: unknown unit {unit!r}: expected one of {UNIT_KINDS}")
    return int(sizes[unit])


def fit_costs(runs: Sequence[tuple], units: Mapping[str, str]) -> dict[str, dict[str, Any]]:
    """Per stage instance: ``{"fixed", "per_unit", "unit", "dataset", "points", "split"}`` from
    runs of ``(stage seconds, {dataset: sizes})`` or ``(stage seconds, sizes, loop seconds)``.
    One size: with the stage's loop seconds (its ``report.json``: the units' loop, start-up and
    imports left out), fixed = wall - loop and the loop per unit (``split`` "report"); without,
    fixed 0 and the whole wall per unit (an upper bound). Two or more sizes: the least-squares
    line through (units, wall seconds), held non-negative (a falling line is noise over a fixed
    cost: the mean, slope 0; a negative intercept: through 0)."""
    points: dict[str, list[tuple[int, float]]] = {}
    meta: dict[str, tuple[str, str | None]] = {}
    loops: dict[str, float] = {}
    for run in runs:
        stages, sizes = run[0], run[1]
        loop = run[2] if len(run) > 2 else {}
        for name, sec in stages.items():
            kind, ds = stage_kind(name)
            if kind not in units:
                continue
            if ds is not None and ds not in sizes:
                continue  # a dataset the experiment does not size (another experiment's)
            n = unit_count(sizes[ds], units[kind]) if ds is not None else 1
            points.setdefault(name, []).append((n, float(sec)))
            meta[name] = (units[kind], ds)
            if name in loop and 0.0 < float(loop[name]) <= float(sec):
                loops[name] = float(loop[name])
    out = {}
    for name, pts in points.items():
        n = np.array([p[0] for p in pts], float)
        s = np.array([p[1] for p in pts], float)
        one_size = len(set(n.tolist())) < 2
        if one_size and name in loops and len(pts) == 1:
            split = "report"
            fixed, slope = float(s[0] - loops[name]), loops[name] / max(float(n[0]), 1.0)
        elif one_size:
            split = "wall"
            fixed, slope = 0.0, float(s.mean() / max(n.mean(), 1.0))
        else:
            split = "fit"
            slope, fixed = (float(v) for v in np.polyfit(n, s, 1))
            if slope < 0:  # noise over a fixed cost (the box's load): no cost per unit
                fixed, slope = float(s.mean()), 0.0
            elif fixed < 0:  # through the origin instead
                fixed, slope = 0.0, float((n * s).sum() / (n * n).sum())
        out[name] = {"fixed": fixed, "per_unit": slope, "unit": meta[name][0],
                     "dataset": meta[name][1], "points": len(pts), "split": split}
    return out


def loop_seconds(timings: Path, stages: Sequence[str]) -> dict[str, float]:
    """The seconds of each stage's units' loop (its ``report.json`` ``seconds``: process
    start, imports and set-up before the loop left out) of the run that wrote ``timings``,
    where that file is the ``dag_timings.json`` of a checkout's ``outputs`` root (a copy
    elsewhere, such as ``assets/``, has no reports of its own: ``{}``; the checkout's
    ``dvc.yaml`` and ``experiment.yaml`` name each stage's outs: the report
    lies in the first out that is a folder holding one, or beside the first file out that has
    one: match's results folder, score's scores folder; the data stage's seconds are in the
    ``timings.json`` beside its report); a stage without a report there, with resumed units (the
    loop did not run them) or without seconds is left out.
    ``{}`` where ``checkout`` holds no DAG."""
    from pipeline.engine.dag import plain_stages

    timings = timings.resolve()
    checkout = timings.parent.parent
    if timings != Layout.at(checkout / "outputs").records.dag_timings().resolve():
        return {}
    if not ((checkout / "dvc.yaml").is_file() and (checkout / "experiment.yaml").is_file()):
        return {}
    try:
        outs = {st.name: st.outs for st in plain_stages(checkout / "dvc.yaml")}
    except (ValueError, KeyError, OSError):
        return {}  # another version's DAG: no split, the one-size rule holds
    out = {}
    for name in stages:
        found = [f for o in outs.get(name, []) for f in
                 ((checkout / o / "report.json"), (checkout / o).parent / "report.json")
                 if f.is_file()]
        if not found:
            continue
        d = read_json(found[0], "stage report")
        if not isinstance(d, dict) or d.get("n_resumed"):
            continue
        if "seconds" not in d and (found[0].parent / "timings.json").is_file():
            # the data stage keeps its seconds out of the dataset's report (its bytes stay
            # those of the config), in timings.json beside it
            d = read_json(found[0].parent / "timings.json", "stage timings")
        if isinstance(d, dict) and isinstance(d.get("seconds"), (int, float)):
            out[name] = float(d["seconds"])
    return out


def _report(folder: Path, name: str) -> dict[str, Any]:
    path = folder / name
    d = read_json(path, "GPU report")
    if not isinstance(d, dict) or "seconds" not in d:
        raise FileFormatError(f"{path}: a stage report needs 'seconds' (and n_done)")
    return d


def gpu_costs(plan: Mapping[str, Any], repo: Path) -> dict[str, Any]:
    """``{"per_unit": {stage: s / unit}, "per_image": {segmenter: {propose, descriptor,
    matching}}, "measured_objects"}`` read from the report files ``plan["gpu"]`` names."""
    g = plan["gpu"]
    folder = repo / str(g["reports"])
    per_unit = {}
    for stage, f in g["per_unit"].items():
        d = _report(folder, f)
        n = int(d.get("n_done") or 0)
        if n < 1:
            raise FileFormatError(f"{folder / f}: n_done is {n}: no unit was measured")
        per_unit[stage] = float(d["seconds"]) / n
    per_image = {}
    for seg, f in g["per_image"].items():
        split = _report(folder, f).get("mean_time_split_s")
        if not isinstance(split, dict) or not {"segmenter", "descriptor",
                                                "matching"} <= set(split):
            raise FileFormatError(f"{folder / f}: no mean_time_split_s with segmenter, "
                                  f"descriptor and matching")
        per_image[seg] = {k: float(split[k]) for k in ("segmenter", "descriptor", "matching")}
    return {"per_unit": per_unit, "per_image": per_image,
            "measured_objects": int(g["measured_objects"])}


def descriptor_bytes(plan: Mapping[str, Any]) -> int:
    """Bytes of one object's template descriptors: cls float32 [D], patches float16 [P, D],
    valid bool [P] per template (``pipeline.formats.descriptors``)."""
    d = plan["descriptor"]
    D, P, T = int(d["dim"]), int(d["patches"]), int(d["templates"])
    return T * (4 * D + 2 * P * D + P)


def resident_descriptor_bytes(plan: Mapping[str, Any]) -> int:
    """Bytes of one object's template descriptors the match stage holds for a whole run: cls
    float32 [D] and valid bool [P] a template (``pipeline.matching.bank``: the patch tokens
    are read by template into its cache)."""
    d = plan["descriptor"]
    return int(d["templates"]) * (4 * int(d["dim"]) + int(d["patches"]))


def template_cache_bytes(plan: Mapping[str, Any]) -> int:
    """The match stage's patch-token cache: the plan's ``template_cache_mb``, else
    ``conf/matching/default.yaml``'s (``matching.template_cache_mb``)."""
    mb = plan.get("template_cache_mb")
    if mb is None:
        from pipeline.config import load_config

        mb = load_config().matching.template_cache_mb
    return int(float(mb) * 1e6)


def folder_bytes(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file()) if path.is_dir() else 0


def measured_disk(layout: Layout, ds: str, sizes: Mapping[str, int], segmentors: Sequence[str],
                  sources: Sequence[str]) -> dict[str, tuple[float, str]]:
    """Bytes per unit the measured run wrote per stage (0 where its outputs are absent)."""
    n_obj, n_seq, n_img = (max(int(sizes[k]), 1) for k in ("object", "sequence", "image"))
    art = layout.artifacts(ds)
    out = {"onboard_masks": (folder_bytes(art.onboarding_masks) / n_seq, "sequence"),
           "fit_gaussians": (folder_bytes(art.gaussians) / n_obj, "object"),
           "render_templates": (sum(folder_bytes(layout.artifacts(ds, source=s).templates)
                                    for s in sources) / n_obj, "object"),
           "propose": (sum(folder_bytes(layout.artifacts(ds, segmentor=s).proposals)
                           for s in segmentors) / n_img, "image"),
           "match": (folder_bytes(art.results_dir) / n_img, "image")}
    return out


def _real_sizes(sizes: Mapping[str, Mapping[str, Any]], real_cfg: Mapping[str, Any]
                ) -> tuple[dict[str, dict[str, int | None]], list[str]]:
    """Per measured dataset its real object, sequence and image counts (plan ``real``; None:
    images unknown), and a line per dataset whose test images are unknown."""
    unknown: list[str] = []
    real: dict[str, dict[str, int | None]] = {}
    for ds, s in sizes.items():
        r = real_cfg.get(s["bop"])
        if r is None:
            raise ValueError(f"no real size for BOP dataset {s['bop']!r} (plan 'real' "
                             f"names {sorted(real_cfg)})")
        imgs = r.get("test_images")
        if imgs is None:
            unknown.append(f"{s['bop']}: test images unknown: its per-image stages are left "
                           f"out of the night")
        real[ds] = {"object": int(r["objects"]),
                    "sequence": int(r["objects"]) * int(r["sequences_per_object"]),
                    "image": None if imgs is None else int(imgs)}
    return real, unknown


def _cpu_plan(runs, units: Mapping[str, Any], real: Mapping[str, Mapping[str, int | None]]
              ) -> dict[str, Any]:
    """Each measured stage instance at the real size: rows, seconds per stage kind, hours,
    and the kind the night is bound by."""
    def real_units(ds: str | None, unit: str) -> int | None:
        if ds is None or unit == "run":
            return 1
        r = real[ds]
        if unit in ("image", "sequence+image") and r["image"] is None:
            return None
        return unit_count(r, unit)

    costs = fit_costs(runs, units)
    rows, total = [], 0.0
    for name, c in sorted(costs.items()):
        n = real_units(c["dataset"], c["unit"])
        if n is None:
            continue
        sec = c["fixed"] + c["per_unit"] * n
        total += sec
        rows.append({"stage": name, "unit": c["unit"], "units": n, "fixed_s": c["fixed"],
                     "s_per_unit": c["per_unit"], "seconds": sec, "split": c["split"]})
    by_kind: dict[str, float] = {}
    for r in rows:
        k = stage_kind(r["stage"])[0]
        by_kind[k] = by_kind.get(k, 0.0) + r["seconds"]
    return {"rows": rows, "by_kind": by_kind, "hours": total / 3600,
            "bound": max(by_kind, key=by_kind.get) if by_kind else None, "runs": len(runs),
            "from_reports": sum(c.get("split") == "report" for c in costs.values())}


def _gpu_plan(plan: Mapping[str, Any], repo: Path, n_sources: int,
              real: Mapping[str, Mapping[str, int | None]], gpus: int) -> dict[str, Any]:
    """Per segmentor: one H100's per-unit costs, the real units spread over 1 and ``gpus``
    GPUs (engine=ray), hours per stage and the stage it is bound by."""
    g = gpu_costs(plan, repo)
    gpu: dict[str, dict[str, Any]] = {}
    for seg, split in g["per_image"].items():
        stages: dict[str, list[tuple[float, int]]] = {}  # kind -> [(s / unit, units)]
        for r in real.values():
            add = stages.setdefault
            add("onboard_masks", []).append((g["per_unit"]["onboard_masks"], r["sequence"]))
            add("fit_gaussians", []).append((g["per_unit"]["fit_gaussians"], r["object"]))
            for k in ("render_static_templates", "render_cad_templates"):
                add(k, []).append((g["per_unit"][k], r["object"]))
            add("describe_templates", []).append(
                (g["per_unit"]["describe_templates"], r["object"] * n_sources))
            if r["image"] is None:
                continue
            add("propose", []).append((split["segmenter"], r["image"]))
            matching = split["matching"] * r["object"] / g["measured_objects"]
            add("match", []).append(((split["descriptor"] + matching), r["image"] * n_sources))
        hours = {}
        for n_gpu in (1, gpus):
            hours[n_gpu] = {k: sum(s * math.ceil(u / n_gpu) for s, u in v) / 3600
                            for k, v in stages.items()}
        gpu[seg] = {"hours": hours, "bound": max(hours[1], key=hours[1].get),
                    "total_1": sum(hours[1].values()), f"total_{gpus}": sum(
                        hours[gpus].values())}
    return gpu


def _memory_plan(plan: Mapping[str, Any], real: Mapping[str, Mapping[str, int | None]]
                 ) -> dict[str, dict[str, int]]:
    """Per dataset the bytes the largest holders keep in memory at the real size: one
    object's descriptors in describe_templates; in match the resident global descriptors, the
    patch-token cache (``matching.template_cache_mb``) and one image's proposal masks."""
    per_obj, cache = descriptor_bytes(plan), template_cache_bytes(plan)
    resident = resident_descriptor_bytes(plan)
    patch_obj = per_obj - resident
    mem = {}
    for ds, r in real.items():
        mem[ds] = {
            "describe_templates: one object's descriptors": per_obj,
            "match: global descriptors + patch validity of the dataset (resident)":
                resident * r["object"],
            "match: template patch tokens held (the cache, matching.template_cache_mb; "
            f"the dataset's {_gb(patch_obj * r['object'])} read by template)":
                min(cache, patch_obj * r["object"]),
            "match: proposal masks of one image": int(plan["proposals_per_image"]) * int(
                plan["proposal_mask_bytes"]),
        }
    return mem

def _disk_plan(exp: Mapping[str, Any], sizes: Mapping[str, Mapping[str, Any]],
               real: Mapping[str, Mapping[str, int | None]], per_obj: int,
               layout: Layout | None, disk_sizes: Mapping[str, Mapping[str, Any]] | None
               ) -> dict[str, dict[str, float]]:
    """Per dataset the bytes of its template descriptors at the real size and, with
    ``layout``, each stage's measured bytes per unit times the real units."""
    n_sources = len(exp["sources"])
    disk = {}
    for ds, s in sizes.items():
        r = real[ds]
        rows = {"describe_templates (ViT-L)": per_obj * r["object"] * n_sources}
        if layout is not None:
            on_disk = (disk_sizes or sizes).get(ds, s)
            for k, (b, unit) in measured_disk(layout, ds, on_disk, exp["segmentors"],
                                              exp["sources"]).items():
                n = r[unit]
                if b > 0 and n is not None:
                    rows[f"{k} (measured {b / 1e3:.1f} kB / {unit})"] = b * n
        disk[ds] = rows
    return disk


def make_plan(exp: Mapping[str, Any], plan: Mapping[str, Any],
              runs: Sequence[tuple[Mapping[str, float], Mapping[str, Mapping[str, int]]]],
              sizes: Mapping[str, Mapping[str, Any]], repo: Path, gpus: int = 8,
              layout: Layout | None = None,
              disk_sizes: Mapping[str, Mapping[str, Any]] | None = None) -> dict[str, Any]:
    """The plan of experiment ``exp`` at the real sizes of ``plan["real"]``; ``sizes``: the
    measured run's ``{dataset: {"bop", "object", "sequence", "image"}}``; ``disk_sizes``: the
    sizes of the run whose outputs ``layout`` holds (default ``sizes``)."""
    real, unknown = _real_sizes(sizes, plan["real"])
    cpu = _cpu_plan(runs, plan["units"], real)
    gpu = _gpu_plan(plan, repo, len(exp["sources"]), real, gpus)
    per_obj = descriptor_bytes(plan)
    mem = _memory_plan(plan, real)
    return {"experiment": exp["name"], "title": str(plan.get("title", "the real BOP-H3 sizes")),
            "gpus": gpus, "unknown": unknown, "real": real,
            "cpu": cpu, "gpu": gpu, "memory": mem,
            "disk": _disk_plan(exp, sizes, real, per_obj, layout, disk_sizes)}


def check_plan(p: Mapping[str, Any], measured: Mapping[str, float],
               units: Mapping[str, str], tolerance: float = 0.2) -> dict[str, Any]:
    """The plan's CPU seconds per stage kind against a run measured at the plan's sizes
    (``measured``: its DAG timings, stage -> wall s): per kind and in all, predicted,
    measured, their ratio and whether it is within ``tolerance``."""
    got: dict[str, float] = {}
    for name, sec in measured.items():
        kind = stage_kind(name)[0]
        if kind in units:
            got[kind] = got.get(kind, 0.0) + float(sec)
    pred = p["cpu"]["by_kind"]
    rows = []
    for kind in sorted(set(pred) | set(got), key=lambda k: -got.get(k, 0.0)):
        a, b = pred.get(kind), got.get(kind)
        ratio = a / b if a is not None and b else None
        rows.append({"kind": kind, "predicted_s": a, "measured_s": b, "ratio": ratio,
                     "within": ratio is not None and abs(ratio - 1) <= tolerance})
    a, b = sum(pred.values()), sum(got.values())
    return {"rows": rows, "predicted_s": a, "measured_s": b, "ratio": a / b if b else None,
            "tolerance": tolerance, "within": bool(b) and abs(a / b - 1) <= tolerance}


def format_check(c: Mapping[str, Any]) -> str:
    """The plan against a measured run as a text table."""
    def f(v, spec):
        return "-" if v is None else format(v, spec)

    out = ["", f"the plan against the measured run (serial stage seconds; within "
               f"{100 * c['tolerance']:.0f}%: yes / no)",
           f"  {'stage':26s} {'predicted s':>11s} {'measured s':>11s} {'ratio':>6s}"]
    for r in c["rows"]:
        out.append(f"  {r['kind']:26s} {f(r['predicted_s'], '11.0f')} "
                   f"{f(r['measured_s'], '11.0f')} {f(r['ratio'], '6.2f')}  "
                   f"{'yes' if r['within'] else 'no'}")
    out.append(f"  {'all':26s} {c['predicted_s']:11.0f} {c['measured_s']:11.0f} "
               f"{f(c['ratio'], '6.2f')}  {'yes' if c['within'] else 'no'}")
    return "\n".join(out)


def _gb(b: float) -> str:
    return f"{b / 1e9:.2f} GB" if b >= 1e8 else f"{b / 1e6:.1f} MB"


def format_plan(p: Mapping[str, Any]) -> str:
    """The plan as text tables."""
    out = [f"plan for experiment {p['experiment']} at {p['title']}"]
    out += [f"  {ds}: {r['object']} objects, {r['sequence']} onboarding sequences, "
            f"{r['image'] if r['image'] is not None else '?'} test images"
            for ds, r in p["real"].items()]
    out += [f"  WARNING {u}" for u in p["unknown"]]
    c = p["cpu"]
    fit = ("fixed + slope" if c["runs"] > 1 else
           f"one size: the fixed part from {c['from_reports']} stage reports, the rest wall / "
           f"units, start-up included" if c.get("from_reports") else
           "one size: wall / units, start-up included")
    out += ["", f"CPU (this box, from {c['runs']} measured run(s); {fit}): "
                f"{c['hours']:.2f} h serial, bound by {c['bound']}"]
    for k, s in sorted(c["by_kind"].items(), key=lambda kv: -kv[1]):
        out.append(f"  {k:26s} {s / 3600:8.2f} h")
    for seg, g in p["gpu"].items():
        n = p["gpus"]
        out += ["", f"GPU, segmenter {seg}: {g['total_1']:.2f} h on 1 H100, "
                    f"{g[f'total_{n}']:.2f} h on {n} (engine=ray), bound by {g['bound']}"]
        for k, h in sorted(g["hours"][1].items(), key=lambda kv: -kv[1]):
            out.append(f"  {k:26s} {h:8.3f} h  {g['hours'][n][k]:8.3f} h on {n}")
        out.append("  (data, score and leaderboard run on the CPU: the CPU table's)")
    out += ["", "memory (peak of the named part)"]
    for ds, m in p["memory"].items():
        out += [f"  {ds}: {k}: {_gb(b)}" for k, b in m.items()]
    out += ["", "disk"]
    for ds, m in p["disk"].items():
        out += [f"  {ds}: {k}: {_gb(b)}" for k, b in m.items()]
    return "\n".join(out)


def experiment_sizes(exp: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """``{dataset: {"bop", "object", "sequence", "image"}}`` of the experiment's synthetic
    datasets, from their configs (``dataset_overrides`` applied); a real dataset's counts are
    not in its config: ``ValueError`` naming it."""
    from pipeline.config import load_config
    from pipeline.synth.generate import resolve_size

    out = {}
    for ds in exp["datasets"]:
        d = load_config([f"dataset={ds}", *exp.get("dataset_overrides", [])]).dataset
        if d.kind != "synthetic":
            raise ValueError(f"dataset {ds} is a real dataset: its measured run's sizes "
                             f"are not in its config (plan a synthetic experiment)")
        s = resolve_size(d.synth)
        n = len(s["objects"])
        t = s["test"]
        out[ds] = {"bop": str(d.bop_name), "object": n, "sequence": 2 * n,
                   "image": int(t["scenes"]) * int(t["images_per_scene"])}
    return out


def read_timings(path: Path) -> tuple[dict[str, float], dict[str, dict[str, int]] | None]:
    """A ``dag_timings.json``: its ``stages`` (name -> seconds) and, where the file carries
    them (``bench/bench_scale.py`` writes them), the ``sizes`` of its run."""
    d = read_json(path, "DAG timings")
    if not isinstance(d, dict) or not isinstance(d.get("stages"), dict) or not d["stages"]:
        raise FileFormatError(f"{path}: no 'stages' mapping of stage name -> seconds")
    try:
        stages = {str(k): float(v) for k, v in d["stages"].items()}
    except (TypeError, ValueError) as e:
        raise FileFormatError(f"{path}: stages: a time that is no number ({e})") from e
    return stages, d.get("sizes")
