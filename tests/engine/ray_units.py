"""A stage-like factory for the Ray engine tests (``tests.engine.ray_units:make_work``): each
actor builds ``work`` from the composed config; the unit key says what the unit does."""

from __future__ import annotations

import os
import signal
from pathlib import Path

from pipeline.engine import skip_item
from pipeline.utils.files import FileFormatError, SetupError, write_json


def make_work(cfg):
    out = Path(cfg.outputs_root)

    def work(key: str) -> int:
        if key.startswith("die"):
            os.kill(os.getpid(), signal.SIGKILL)  # this worker's own process, every time
        if key == "setup":
            raise SetupError("no checkpoint /nowhere/model.pth: see docs/CHECKPOINTS.md")
        if key == "raise":
            raise ValueError(f"unit {key} is bad")
        if key.startswith("skip"):
            skip_item("im_000001", FileFormatError(f"{out / 'im_000001.png'} is empty"))
        write_json(out / f"{key}.json", {"key": key, "pid": os.getpid()})
        return len(key)

    return work
