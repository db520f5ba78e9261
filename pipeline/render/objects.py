"""Rendering one object's templates (stage ``render_templates``) and the stage's contact sheet.

``templates.source=static`` renders the object's Gaussians (``<gaussians>/obj_XXXXXX.ply``,
``renderer.backend``, on the fit's background); ``cad`` ray-casts the dataset's
``models/obj_XXXXXX.ply``. The templates go to ``<templates>/<source>/obj_XXXXXX/``
(``pipeline.formats.templates.write_template_views``, ``poses.json`` last, with the seconds taken);
``contact_sheet.png`` there shows a few objects' templates.
"""

from __future__ import annotations

import time
from pathlib import Path

import cv2

from pipeline.engine import commit_inputs
from pipeline.formats import templates as template_files
from pipeline.layout import SOURCES, TEMPLATE_POSES, RunPaths, parse_obj_key
from pipeline.render import templates as tmpl
from pipeline.utils.files import FileFormatError, write_bytes

CONTACT_SHEET = "contact_sheet.png"


class RenderObjects:
    """``work(key)`` of the render_templates stage: one object's templates."""

    def __init__(self, dataset, cfg, paths: RunPaths) -> None:
        self.ds, self.cfg, self.paths = dataset, cfg, paths
        self.source = paths.source
        if self.source not in SOURCES:
            raise ValueError(f"templates.source must be 'static' or 'cad', got {self.source!r}")

    def __call__(self, key: str) -> None:
        cfg, tcfg = self.cfg, self.cfg.templates
        t0 = time.perf_counter()
        if self.source == "static":
            from pipeline.formats.gaussians import read_gaussians_ply
            from pipeline.gaussians.rasterize import build_rasterizer

            ply = self.paths.gaussian(key)
            if not ply.is_file():
                raise FileFormatError(f"Gaussian object not found: {ply} (run "
                                      "`python -m stages.fit_gaussians` first)")
            ts = tmpl.render_gaussian_templates(read_gaussians_ply(ply), tcfg,
                                                str(tcfg.camera_model),
                                                build_rasterizer(cfg.renderer),
                                                str(cfg.device), tuple(cfg.fit.background))
        else:
            from pipeline.render.mesh import load_textured_mesh

            ts = tmpl.render_cad_templates(
                load_textured_mesh(self.ds.model_path(parse_obj_key(key))), tcfg,
                str(tcfg.camera_model))
        seconds = round(time.perf_counter() - t0, 3)
        commit_inputs()  # before poses.json, the output is_done looks for
        template_files.write_template_views(
            self.paths.template_object(key), ts, float(tcfg.depth_scale_mm),
            {"obj_id": parse_obj_key(key), "source": self.source, "render_seconds": seconds})


def write_contact_sheet(folder: str | Path, source: str, tcfg) -> Path | None:
    """``<folder>/contact_sheet.png`` (a source's templates folder): per object a row of its
    templates ``tcfg.contact_sheet.template_ids``, for the first ``n_objects`` objects. The
    sheets of the two sources show the same objects and views, to lay side by side."""
    folder = Path(folder)
    objs = sorted(p.name for p in folder.iterdir() if (p / TEMPLATE_POSES).is_file())
    rows = []
    for o in objs[: int(tcfg.contact_sheet.n_objects)]:
        ts = template_files.read_template_views(folder / o)
        ids = [i for i in tcfg.contact_sheet.template_ids if i < len(ts.rgb)]
        rows.append((f"{o} {source}", [ts.rgb[i] for i in ids]))
    if not rows:
        return None
    sheet = tmpl.contact_sheet(rows, int(tcfg.contact_sheet.tile))
    ok, buf = cv2.imencode(".png", cv2.cvtColor(sheet, cv2.COLOR_RGB2BGR))
    return write_bytes(folder / CONTACT_SHEET, buf.tobytes()) if ok else None
