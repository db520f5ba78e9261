"""Output folders that know which config made them.

DVC deletes a stage's outputs before re-running it unless they are declared ``persist``; the
heavy stages declare them persistent so that an interrupted run resumes where it stopped. A
persisted folder made under a *different* config must not be resumed from, so every stage
opens its output folder with ``open_stage_dir``: the folder keeps ``.stage_config.json`` (the
config values its outputs depend on) and is emptied when they change.
"""

from __future__ import annotations

import hashlib
import json
import logging
import shutil
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from pipeline.utils.files import write_json

log = logging.getLogger(__name__)
STAGE_CONFIG = ".stage_config.json"


def config_digest(config: Any) -> str:
    """sha256 of a config (DictConfig or plain data), independent of key order."""
    if isinstance(config, DictConfig):
        config = OmegaConf.to_container(config, resolve=True)
    blob = json.dumps(config, sort_keys=True, default=str).encode()
    return hashlib.sha256(blob).hexdigest()


def open_stage_dir(path: str | Path, config: Any) -> Path:
    """Create ``path`` for outputs that depend on ``config``; empty it if made under another."""
    path = Path(path)
    digest = config_digest(config)
    marker = path / STAGE_CONFIG
    if marker.exists():
        try:
            old = json.loads(marker.read_text()).get("digest")
        except (json.JSONDecodeError, AttributeError):
            old = None
        if old == digest:
            return path
        log.warning("%s was made under another config: its outputs are discarded", path)
        shutil.rmtree(path)
    elif path.exists() and any(path.iterdir()):
        log.warning("%s holds outputs of unknown config: they are discarded", path)
        shutil.rmtree(path)
    path.mkdir(parents=True, exist_ok=True)
    if isinstance(config, DictConfig):
        config = OmegaConf.to_container(config, resolve=True)
    write_json(marker, {"digest": digest, "config": config})
    return path
