"""Back-ends from config: ``_target_`` instantiation of ``cfg.segmentor`` / ``cfg.descriptor``.

Config keys that are not constructor arguments (``name``, ``_target_``) are handled here; every
other key of the group is passed to the constructor, so a threshold in the YAML always reaches
the code (constructors reject unknown keys unless they document why they accept them).
"""

from __future__ import annotations

from typing import Any

from hydra.utils import get_class
from omegaconf import DictConfig, OmegaConf

_META_KEYS = ("name",)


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
    cls = get_class(d.pop("_target_"))
    return cls(**d)


def build_segmenter(cfg_segmentor: DictConfig, device: str = "cpu") -> Any:
    """A ``Segmenter`` from ``cfg.segmentor`` (``device`` from ``cfg.device``)."""
    return _instantiate(cfg_segmentor, "segmentor", device=device)


def build_descriptor(cfg_descriptor: DictConfig, device: str = "cpu") -> Any:
    """A ``Descriptor`` from ``cfg.descriptor``."""
    return _instantiate(cfg_descriptor, "descriptor", device=device)
