"""The Gaussian fit built from conf/fit/*.yaml: every setting typed, none defaulted in code."""

import pytest
from omegaconf import OmegaConf

from pipeline.config import ConfigError, load_config
from pipeline.gaussians.onboard import Densify, GaussianFit, LearningRates, build_fit


@pytest.mark.parametrize("name", ["default", "demo", "fast"])
def test_fit_configs_build_the_fit(name):
    cfg = load_config([f"fit={name}"]).fit
    fit = build_fit(cfg)
    assert isinstance(fit, GaussianFit)
    assert isinstance(fit.lr, LearningRates) and isinstance(fit.densify, Densify)
    assert fit.iterations == cfg.iterations and fit.lr.means == cfg.lr.means
    assert fit.sides == ("up", "down") and fit.background == (0.0, 0.0, 0.0)


def test_a_missing_or_unknown_setting_is_named():
    fit = OmegaConf.to_container(load_config(["fit=demo"]).fit)
    with pytest.raises(ConfigError, match="fit .*'iters'"):
        build_fit({**fit, "iters": 5})
    with pytest.raises(ConfigError, match="fit.lr.*'shN'"):
        build_fit({**fit, "lr": {k: v for k, v in fit["lr"].items() if k != "shN"}})
    with pytest.raises(ConfigError, match="fit .*'log_every'"):
        build_fit({k: v for k, v in fit.items() if k != "log_every"})
    with pytest.raises(ConfigError, match="fit.masks.*'shipped'"):
        build_fit({**fit, "masks": "shipped"})


def test_the_fit_stage_checks_the_fit_once_when_it_builds_its_work(tmp_path):
    """A bad fit setting stops the stage's ``make_work`` (before any object), and the work it
    builds takes typed settings, not the config."""
    import inspect

    from pipeline.gaussians.onboard import onboard_object
    from stages.fit_gaussians import make_work

    with pytest.raises(ConfigError, match="fit.masks.*'shipped'"):
        make_work(load_config(["fit=demo", "fit.masks=shipped", f"outputs_root={tmp_path}"]))
    assert "cfg" not in inspect.signature(onboard_object).parameters
