"""Names of a matching run: the method (``gfreedet-<seg>`` / ``cnos-<seg>``) and its BOP
results file. Free of torch: the score stage and the reports import it."""

from __future__ import annotations


def method_name(cfg) -> str:
    """``matching.method_name``, or ``gfreedet-<seg>`` (``cnos-<seg>`` for CAD templates)."""
    if cfg.matching.get("method_name"):
        return str(cfg.matching.method_name)
    prefix = "cnos" if cfg.templates.source == "cad" else "gfreedet"
    return f"{prefix}-{cfg.segmentor.name}"


def bop_split_name(cfg) -> str:
    """The split as BOP results file names write it: ``dataset.split`` with ``_`` as ``-``
    (``test``, ``val``, ``test_primesense`` -> ``test-primesense``, which the toolkit parses
    back to the folder ``test_primesense``). HOT3D's ``test`` stays ``test`` when its scenes
    are read from ``test_quest3/`` + ``test_aria/`` (``dataset.split_folders``)."""
    return str(cfg.dataset.split).replace("_", "-")


def results_file_name(cfg) -> str:
    """``<method>_<dataset>-<split>.json``: only a results file of the test split is named
    ``-test`` and can be submitted (``stages.submission``); a val run is ``-val``."""
    return f"{method_name(cfg)}_{cfg.dataset.name}-{bop_split_name(cfg)}.json"
