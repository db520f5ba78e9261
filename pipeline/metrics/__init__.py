"""BOP 2D detection scoring: COCO GT from a BOP split, results validation, COCOeval AP.

``pipeline.metrics.gt.build_coco_gt(dataset, targets)`` -> COCO GT dict;
``pipeline.metrics.scorer.score_results(gt, records)`` -> ``DetectionScores``;
``pipeline.metrics.evaluate.score_results_file`` / ``write_scores`` for files;
``gfreedet-score`` (``pipeline.metrics.cli:main``) on the command line.
"""

from pipeline.metrics.gt import build_coco_gt
from pipeline.metrics.results import ResultsFormatError, parse_result_filename, validate_results
from pipeline.metrics.scorer import BOP_STATS, DetectionScores, ObjectAP, score_results

__all__ = ["BOP_STATS", "DetectionScores", "ObjectAP", "ResultsFormatError", "build_coco_gt",
           "parse_result_filename", "score_results", "validate_results"]
