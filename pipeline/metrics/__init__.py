"""BOP 2D detection scoring, exactly as the BOP toolkit's ``scripts/eval_bop22_coco.py``.

Where each rule lives (each module's docstring states its rules and their sources in the
toolkit, ``bop_toolkit_lib`` and the BOP fork of cocoapi):
- ``gt``: COCO GT of the target images: amodal-mask box (+1), visible-mask area and RLE,
  empty visible masks skipped, ``visib_fract < 0.1`` -> ``ignore`` (not crowd), categories =
  the dataset's objects, image order = the toolkit's scene merge order, HOT3D masks in the
  ideal camera.
- ``results``: results-file checks (types, ``METHOD_DATASET-SPLIT[-TYPE].json``, one time
  per image within 1 ms, missing/negative time -> average time -1), clear errors listing the
  first bad records.
- ``scorer``: filtering (empty boxes, non-target images), detection order, COCOeval
  parameters, the reported stats, empty results -> -1.
- ``cocoeval_bop``: the fork's ignore semantics on stock pycocotools (the reference) and on
  faster-coco-eval; ``fast_eval``: the same COCOeval in vectorised numpy (the default).

Entry points: ``gt.build_coco_gt(dataset, targets)`` -> COCO GT dict;
``scorer.score_results(gt, records)`` -> ``DetectionScores``;
``evaluate.score_results_file`` / ``write_scores`` for files; ``gfreedet-score``
(``cli:main``) on the command line; ``python -m stages.score`` in the DAG.
"""

from pipeline.metrics.gt import build_coco_gt
from pipeline.metrics.results import ResultsFormatError, parse_result_filename, validate_results
from pipeline.metrics.scorer import BOP_STATS, DetectionScores, ObjectAP, score_results

__all__ = ["BOP_STATS", "DetectionScores", "ObjectAP", "ResultsFormatError", "build_coco_gt",
           "parse_result_filename", "score_results", "validate_results"]
