"""Matching proposals to objects and writing BOP detections.

- ``scoring``: ``TemplateBank``, ``score_proposals`` (top-K global, local patch score, final).
- ``detect``: ``select_detections`` (threshold, per-object NMS, max dets), ``bop_records``.
"""

from pipeline.matching.detect import Detections, bop_records, select_detections, sort_records
from pipeline.matching.scoring import MatchScores, TemplateBank, score_proposals

__all__ = ["Detections", "MatchScores", "TemplateBank", "bop_records", "score_proposals",
           "select_detections", "sort_records"]
