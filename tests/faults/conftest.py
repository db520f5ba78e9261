"""Fault tests share one tiny synthetic dataset, built once per session, plus CAD templates
and their classical descriptors (weight-free, seconds on the CPU).

Tests that damage files work on a copy (``fresh_copy``): the dataset root and the template
descriptors are copied into the test's own ``outputs_root``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

DS = "synth_hopev2"
TEMPLATE_OVERRIDES = ["templates.level=0", "templates.size=64"]  # 42 views, small: fast


def overrides(outputs_root: Path, *extra: str) -> list[str]:
    """Hydra overrides of every fault test: the tiny dataset under ``outputs_root``."""
    return [f"dataset={DS}", "dataset.synth.size=tiny", "dataset.synth.workers=1",
            f"outputs_root={outputs_root}", "engine.progress=false", "descriptor=classical",
            *extra]


@pytest.fixture(scope="session")
def tiny(tmp_path_factory) -> dict:
    """``{"out": outputs_root, "root": the BOP root}`` with CAD templates described."""
    from stages import data, describe_templates, render_templates

    out = tmp_path_factory.mktemp("faults_tiny")
    assert data.main(overrides(out)) == 0
    assert render_templates.main(overrides(out, "onboarding=cad", *TEMPLATE_OVERRIDES)) == 0
    assert describe_templates.main(overrides(out, "onboarding=cad")) == 0
    return {"out": out, "root": out / "bop" / DS}


def fresh_copy(tiny: dict, dest: Path, with_descriptors: bool = True) -> dict:
    """A private copy of the dataset (and the CAD template descriptors) under ``dest``."""
    root = dest / "bop" / DS
    shutil.copytree(tiny["root"], root)
    if with_descriptors:
        shutil.copytree(tiny["out"] / DS / "descriptors", dest / DS / "descriptors")
    return {"out": dest, "root": root}
