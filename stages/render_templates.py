"""Stage ``render_templates``: 162 RGB-D(+mask) templates per object with their poses.

    python -m stages.render_templates dataset=synth_hopev2 onboarding=static_demo renderer=torch
    python -m stages.render_templates dataset=synth_hopev2 onboarding=cad

``onboarding.source=static`` renders the Gaussian objects of ``outputs/<ds>/gaussians/``
(``renderer.backend``); ``cad`` ray-casts the dataset's ``models/obj_XXXXXX.ply``. Writes
``outputs/<ds>/templates/<source>/obj_XXXXXX/{rgb,depth,mask}/NNNNNN.png`` + ``poses.json``
(work units = objects, resumable on ``poses.json``), ``report.json``, and
``outputs/<ds>/templates/contact_sheet.png``: Gaussian beside CAD templates for a few objects
(whichever sources exist).

An object whose Gaussian fit failed (``gaussians/report.json``, counted there) is left out
here and listed under ``left_out_upstream`` instead of failing a second time; a missing
``.ply`` the fit stage does not account for fails the object's unit.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

import cv2
from omegaconf import OmegaConf

from pipeline.cli import entry
from pipeline.config import dataset_out_dir, load_config
from pipeline.engine import (
    Finishing,
    commit_inputs,
    left_out_upstream,
    open_stage_dir,
    run_units,
    stage_main,
    unit_options,
    write_report,
)
from pipeline.formats.templates import read_template_views, write_template_views
from pipeline.render.templates import contact_sheet, render_cad_templates, render_gaussian_templates
from pipeline.utils.files import FileFormatError, read_json, write_bytes

log = logging.getLogger("stages.render_templates")


def write_contact_sheet(tdir: Path, tcfg) -> Path | None:
    """``tdir/contact_sheet.png``: per object a row of Gaussian then CAD templates."""
    objs = sorted({p.name for s in ("static", "cad") if (tdir / s).is_dir()
                   for p in (tdir / s).iterdir() if (p / "poses.json").is_file()})
    objs = objs[: int(tcfg.contact_sheet.n_objects)]
    rows = []
    for o in objs:
        for src in ("static", "cad"):
            if (tdir / src / o / "poses.json").is_file():
                ts = read_template_views(tdir / src / o)
                ids = [i for i in tcfg.contact_sheet.template_ids if i < len(ts.rgb)]
                rows.append((f"{o} {src}", [ts.rgb[i] for i in ids]))
    if not rows:
        return None
    sheet = contact_sheet(rows, int(tcfg.contact_sheet.tile))
    ok, buf = cv2.imencode(".png", cv2.cvtColor(sheet, cv2.COLOR_RGB2BGR))
    return write_bytes(tdir / "contact_sheet.png", buf.tobytes()) if ok else None


def make_work(cfg):
    """``work(key)`` rendering one object's templates (also built in each engine worker)."""
    from pipeline.bop.dataset import BopDataset

    ds = BopDataset.from_config(cfg.dataset)
    source = str(cfg.onboarding.source)
    tcfg = cfg.templates
    gdir = dataset_out_dir(cfg) / "gaussians"
    out = dataset_out_dir(cfg) / "templates" / source

    def work(key: str) -> None:
        t0 = time.perf_counter()
        if source == "static":
            from pipeline.formats.gaussians import read_gaussians_ply

            ply = gdir / f"{key}.ply"
            if not ply.is_file():
                raise FileFormatError(f"Gaussian object not found: {ply} (run "
                                      "`python -m stages.fit_gaussians` first)")
            ts = render_gaussian_templates(read_gaussians_ply(ply), tcfg, str(tcfg.camera_model),
                                           cfg.renderer, str(cfg.device),
                                           tuple(cfg.onboarding.background))
        elif source == "cad":
            from pipeline.render.mesh import load_textured_mesh

            ts = render_cad_templates(load_textured_mesh(ds.model_path(int(key[4:]))), tcfg,
                                      str(tcfg.camera_model))
        else:
            raise ValueError(f"onboarding.source must be 'static' or 'cad', got {source!r}")
        seconds = round(time.perf_counter() - t0, 3)
        commit_inputs()  # before poses.json, the output is_done looks for
        write_template_views(out / key, ts, float(tcfg.depth_scale_mm),
                             {"obj_id": int(key[4:]), "source": source,
                              "render_seconds": seconds})

    return work


@stage_main("render_templates")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    from pipeline.bop.dataset import BopDataset

    ds = BopDataset.from_config(cfg.dataset)
    source = str(cfg.onboarding.source)
    tcfg = cfg.templates
    tdir = dataset_out_dir(cfg) / "templates"
    gdir = dataset_out_dir(cfg) / "gaussians"
    dep = {"templates": OmegaConf.to_container(tcfg), "source": source}
    if source == "static":
        dep["gaussians"] = {p.name: p.stat().st_mtime_ns for p in sorted(gdir.glob("*.ply"))}
        dep["renderer"] = cfg.renderer.backend
    out = open_stage_dir(tdir / source, dep, cfg.engine)
    keys = [f"obj_{o:06d}" for o in ds.obj_ids()]
    left_out: dict[str, str] = {}
    if source == "static":  # objects the fit stage failed (and counted): not rendered
        left_out = left_out_upstream("render_templates", keys, gdir / "report.json",
                                     lambda k: (gdir / f"{k}.ply").is_file(), "Gaussian fit")
    report = run_units("render_templates", [k for k in keys if k not in left_out],
                       make_work(cfg), is_done=lambda k: (out / k / "poses.json").is_file(),
                       record_dir=out, **unit_options(cfg),
                       workers=int(cfg.engine.get("workers", 1)),
                       factory=("stages.render_templates:make_work", argv))
    rep = report.to_dict()
    rep["render_seconds"] = {k: read_json(out / k / "poses.json").get("render_seconds")
                             for k in report.done}
    rep["left_out_upstream"] = {"units": left_out}
    fin, sheet = Finishing("render_templates"), None
    with fin(str(tdir / "contact_sheet.png")):
        sheet = write_contact_sheet(tdir, tcfg)
    rep.update(fin.report())
    write_report(out / "report.json", rep, report)
    log.info("render_templates %s/%s: %d objects, %d failed, contact sheet %s",
             cfg.dataset.name, source, len(report.done) + len(report.resumed),
             len(report.failed), sheet)
    return fin.exit_code(report.exit_code(bool(cfg.engine.get("strict", False))))


if __name__ == "__main__":
    entry(__name__, main)
