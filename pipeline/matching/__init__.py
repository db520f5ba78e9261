"""Matching proposals to objects and writing BOP detections.

- ``scoring``: ``TemplateBank``, ``score_proposals`` (top-K global, local patch score, final).
- ``detect``: ``select_detections`` (threshold, per-object NMS, max dets), ``bop_records``.
- ``run``: matching one image's proposals; ``naming``: the method / results-file names.

The names below are imported on first use (PEP 562), so that ``pipeline.matching.naming``,
which the score stage needs, does not import torch (2 s of every score run).
"""

from importlib import import_module

_EXPORTS = {"Detections": "detect", "bop_records": "detect", "select_detections": "detect",
            "sort_records": "detect", "MatchScores": "scoring", "TemplateBank": "scoring",
            "score_proposals": "scoring"}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(import_module(f"pipeline.matching.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'pipeline.matching' has no attribute {name!r}")
