"""Segmenters and descriptors from config: ``pipeline.config.build`` of ``cfg.segmentor`` /
``cfg.descriptor`` (``_target_``; ``name`` names the choice and is not passed on).

Every other key of the group is passed to the constructor, so a threshold in the YAML always
reaches the code (constructors reject unknown keys unless they document why they accept them).
"""

from __future__ import annotations

from typing import Any

from omegaconf import DictConfig

from pipeline.config import MissingBackendPackage, build

__all__ = ["MissingBackendPackage", "build_descriptor", "build_segmenter"]


def build_segmenter(cfg_segmentor: DictConfig, device: str = "cpu") -> Any:
    """A ``Segmenter`` from ``cfg.segmentor`` (``device`` from ``cfg.device``)."""
    return build(cfg_segmentor, "segmentor", device=device)


def build_descriptor(cfg_descriptor: DictConfig, device: str = "cpu") -> Any:
    """A ``Descriptor`` from ``cfg.descriptor``."""
    return build(cfg_descriptor, "descriptor", device=device)
