"""Back-ends from config: ``_target_`` instantiation of ``cfg.segmentor`` / ``cfg.descriptor``.

Config keys that are not constructor arguments (``name``, ``_target_``) are handled here; every
other key of the group is passed to the constructor, so a threshold in the YAML always reaches
the code (constructors reject unknown keys unless they document why they accept them).
"""

from __future__ import annotations

from typing import Any

from hydra.utils import get_class
from omegaconf import DictConfig, OmegaConf

from pipeline.utils.files import SetupError

_META_KEYS = ("name",)


class MissingBackendPackage(SetupError, ImportError):
    """A back-end's package (segment-anything, timm, sam2, onnx2torch...) is missing."""


def _instantiate(group: DictConfig, what: str, **extra: Any) -> Any:
    if "_target_" not in group:
        raise ValueError(f"config group `{what}` has no `_target_`: cannot build the back-end "
                         f"(keys: {sorted(group.keys())})")
    d = OmegaConf.to_container(group, resolve=True)
    for k in _META_KEYS:
        d.pop(k, None)
    d.update(extra)
    # resolve `_target_` as Hydra does, but call it directly so that the back-end's own errors
    # (a missing checkpoint, a bad threshold) reach the user unwrapped
    name = group.get("name", "?")
    try:
        cls = get_class(d.pop("_target_"))
        return cls(**d)
    except ImportError as e:  # a package of the models extra is not installed
        raise MissingBackendPackage(
            f"{what}={name} needs the Python package {e.name or ''!r}, which is not installed "
            f"({e}): it comes with the project's 'models' extra: "
            f"pip install -e '.[models]' (make test's .venv-test has it)") from e


def build_segmenter(cfg_segmentor: DictConfig, device: str = "cpu") -> Any:
    """A ``Segmenter`` from ``cfg.segmentor`` (``device`` from ``cfg.device``)."""
    return _instantiate(cfg_segmentor, "segmentor", device=device)


def build_descriptor(cfg_descriptor: DictConfig, device: str = "cpu") -> Any:
    """A ``Descriptor`` from ``cfg.descriptor``."""
    return _instantiate(cfg_descriptor, "descriptor", device=device)
