"""Hydra config composition for stages, tests and notebooks.

Stages call ``load_config(overrides)`` (Hydra's compose API) rather than ``@hydra.main`` so that
they neither change the working directory nor create log folders, and so that tests compose the
same configs in-process. Command-line overrides use Hydra's syntax:
``python -m stages.propose dataset=synth_hot3d segmentor=oracle``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from hydra import compose, initialize_config_dir
from omegaconf import DictConfig, OmegaConf

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"


def load_config(overrides: Sequence[str] = (), config_name: str = "config") -> DictConfig:
    """Compose ``conf/<config_name>.yaml`` with Hydra overrides; interpolations resolved."""
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name=config_name, overrides=list(overrides))
    OmegaConf.resolve(cfg)
    return cfg

