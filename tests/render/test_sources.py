"""Template sources by name: templates.source picks the class of templates.sources."""

import pytest

from pipeline.config import ConfigError, load_config
from pipeline.layout import run_paths
from pipeline.render.sources import (
    CadTemplates,
    GaussianTemplates,
    build_template_source,
    source_class,
)


def test_the_source_name_picks_its_class():
    static, cad = load_config([]), load_config(["templates.source=cad"])
    assert source_class(static) is GaussianTemplates and source_class(static).needs_fit
    assert source_class(cad) is CadTemplates and not source_class(cad).needs_fit
    with pytest.raises(ConfigError, match="templates.source='mesh'.*cad, static"):
        source_class(load_config(["templates.source=mesh"]))


def test_a_source_renders_from_its_own_inputs(tmp_path):
    cfg = load_config([f"outputs_root={tmp_path}"])
    paths = run_paths(cfg)
    g = build_template_source(cfg, None, paths)  # the static source needs no dataset
    assert g.input_file("obj_000003") == paths.gaussians / "obj_000003.ply"
    assert g.rasterizer.backend == "torch" and g.background == tuple(cfg.fit.background)
