"""Stage ``fit_gaussians``: one Gaussian object per object from its static onboarding frames.

    python -m stages.fit_gaussians dataset=synth_hopev2 fit=demo renderer=torch \
        device=cpu

Writes ``outputs/<ds>/gaussians/obj_XXXXXX.ply`` (3DGS layout) and ``obj_XXXXXX.json`` (fit
metrics: held-out masked PSNR, alpha IoU, seconds, Gaussian count) per object, then
``metrics.json`` (all objects) and ``report.json``. Work units = objects; an object whose
``.json`` exists is skipped (resume). ``templates.source=cad`` needs no fit: the stage does nothing.
"""

from __future__ import annotations

import logging

from omegaconf import OmegaConf

from pipeline.cli import entry
from pipeline.config import dataset_out_dir, load_config
from pipeline.engine import (
    Finishing,
    open_stage_dir,
    run_units,
    stage_main,
    unit_options,
    write_report,
)
from pipeline.gaussians.onboard import onboard_object
from pipeline.utils.files import read_json, write_json

log = logging.getLogger("stages.fit_gaussians")


def make_work(cfg):
    """``work(key)`` fitting one object (also built in each engine worker)."""
    from pipeline.bop.dataset import BopDataset

    ds = BopDataset.from_config(cfg.dataset)
    out = dataset_out_dir(cfg) / "gaussians"

    def work(key: str) -> None:
        onboard_object(ds, int(key[4:]), cfg, out)

    return work


@stage_main("fit_gaussians")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    if cfg.templates.source != "static":
        log.info("templates.source=%s: no Gaussian fit needed", cfg.templates.source)
        return 0
    from pipeline.bop.dataset import BopDataset

    ds = BopDataset.from_config(cfg.dataset)
    out = open_stage_dir(dataset_out_dir(cfg) / "gaussians",
                         {"fit": {k: v for k, v in
                                         OmegaConf.to_container(cfg.fit).items()
                                         if k != "log_every"},  # logging only
                          "renderer": cfg.renderer.backend, "seed": cfg.seed,
                          "dataset": cfg.dataset.name}, cfg.engine)
    keys = [f"obj_{o:06d}" for o in ds.obj_ids()]
    report = run_units("fit_gaussians", keys, make_work(cfg),
                       is_done=lambda k: (out / f"{k}.json").is_file()
                       and (out / f"{k}.ply").is_file(), record_dir=out, **unit_options(cfg),
                       workers=int(cfg.engine.get("workers", 1)),
                       factory=("stages.fit_gaussians:make_work", argv))
    per_obj = {k: read_json(out / f"{k}.json") for k in keys if (out / f"{k}.json").is_file()}
    vals = list(per_obj.values())

    def mean(name: str) -> float | None:
        xs = [v[name] for v in vals if v.get(name) is not None]
        return round(sum(xs) / len(xs), 4) if xs else None

    fin = Finishing("fit_gaussians")
    with fin(str(out / "metrics.json")):
        write_metrics(out, cfg, vals, per_obj, mean)
    rep = report.to_dict()
    rep.update(fin.report())
    write_report(out / "report.json", rep, report)
    log.info("fit_gaussians %s: %d objects, mean held-out PSNR %s dB, IoU %s, %d failed",
             cfg.dataset.name, len(vals), mean("psnr_masked"), mean("iou"), len(report.failed))
    return fin.exit_code(report.exit_code(bool(cfg.engine.get("strict", False))))


def write_metrics(out, cfg, vals, per_obj, mean) -> None:
    write_json(out / "metrics.json", {
        "n_objects": len(vals), "masks": str(cfg.fit.masks),
        "psnr_masked_mean": mean("psnr_masked"),
        "iou_mean": mean("iou"), "fit_seconds_mean": mean("fit_seconds"),
        "n_gaussians_mean": mean("n_gaussians"),
        "objects": {k: {m: v.get(m) for m in ("psnr_masked", "iou", "fit_seconds",
                                                "n_gaussians", "n_train", "n_heldout")}
                    for k, v in per_obj.items()}})


if __name__ == "__main__":
    entry(__name__, main)
