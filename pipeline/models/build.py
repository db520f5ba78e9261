"""Segmenters and descriptors from config: ``pipeline.config.build`` of ``cfg.segmentor`` /
``cfg.descriptor`` (``_target_``; ``name`` names the choice and is not passed on).

Every other key of the group is passed to the constructor, so a threshold in the YAML always
reaches the code (constructors reject unknown keys unless they document why they accept them).
The constructors' settings are keyword-only and have no defaults: the one home of each value
is ``conf/<group>/<name>.yaml``. Benches and tests build a back-end from that file too
(``build_from_yaml``, with their changes as overrides), so that they run what the DAG runs.
"""

from __future__ import annotations

from functools import cache
from typing import Any

from omegaconf import DictConfig, OmegaConf

from pipeline.config import ConfigError, MissingBackendPackage, build

__all__ = ["MissingBackendPackage", "build_descriptor", "build_from_yaml", "build_segmenter",
           "group_config"]


def build_segmenter(cfg_segmentor: DictConfig, device: str = "cpu") -> Any:
    """A ``Segmenter`` from ``cfg.segmentor`` (``device`` from ``cfg.device``)."""
    return build(cfg_segmentor, "segmentor", device=device)


def build_descriptor(cfg_descriptor: DictConfig, device: str = "cpu") -> Any:
    """A ``Descriptor`` from ``cfg.descriptor``."""
    return build(cfg_descriptor, "descriptor", device=device)


@cache
def _composed(group: str, name: str) -> DictConfig:
    from pipeline.config import load_config

    return load_config([f"{group}={name}"])[group]


def group_config(group: str, name: str, /, **overrides: Any) -> DictConfig:
    """``conf/<group>/<name>.yaml`` as the DAG composes it (interpolations resolved, the
    default dataset's), with ``overrides`` merged over it; an override that is no key of the
    file is a ``ConfigError`` naming it."""
    node = _composed(group, name)
    unknown = sorted(set(overrides) - set(node))
    if unknown:
        raise ConfigError(f"{group}={name}: conf/{group}/{name}.yaml has no key "
                          f"{', '.join(unknown)} (its keys: {', '.join(sorted(node))})")
    return OmegaConf.merge(node, overrides)


def build_from_yaml(group: str, name: str, /, device: str = "cpu", **overrides: Any) -> Any:
    """The back-end of ``conf/<group>/<name>.yaml`` (``segmentor`` or ``descriptor``) on
    ``device``, with ``overrides`` (``group_config``): what benches and tests build, so that
    a value they do not set is the DAG's."""
    if group not in ("segmentor", "descriptor"):
        raise ValueError(f"build_from_yaml: group {group!r} is not segmentor or descriptor")
    return build(group_config(group, name, **overrides), group, device=device)
