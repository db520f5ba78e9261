"""Stage ``data``: build a built-in synthetic BOP dataset, then summarise it.

    python -m stages.data dataset=synth_hopev2 [dataset.synth.size=large]

Builds ``cfg.dataset.root`` (``outputs/bop/<name>``) with ``pipeline.synth`` (resumable work
units), writes ``.complete.json`` (a hash of the synth config) when every unit succeeded, and
skips the build when that marker matches the config. Then writes ``summary/summary.json``,
``summary/contact_sheet.png`` and prints the summary table. Real datasets are not built:
calling it with one is an error.
"""

from __future__ import annotations

import hashlib
import json
import logging
import shutil
import time
from pathlib import Path

from omegaconf import OmegaConf

from pipeline.bop.dataset import BopDataset
from pipeline.cli import entry
from pipeline.config import load_config
from pipeline.report.dataset_summary import write_summary
from pipeline.synth.generate import build_dataset, objects_dir, scan_files
from pipeline.utils.files import FileFormatError, write_json

log = logging.getLogger("stages.data")
GENERATOR_VERSION = 4  # bump when the generator's output changes for the same config


def synth_hash(synth_cfg) -> str:
    """Hash of everything that changes the output: the synth config (``workers`` does not) and
    the contents of every scanned model file and texture the build reads."""
    synth = OmegaConf.to_container(synth_cfg, resolve=True)
    synth.pop("workers", None)
    base = objects_dir(synth)
    inputs = {}
    for f in scan_files(synth):
        rel = f.relative_to(base).as_posix() if f.is_relative_to(base) else str(f)
        inputs[rel] = hashlib.sha256(f.read_bytes()).hexdigest()
    synth.pop("objects_dir", None)  # where the models lie does not change the output
    blob = json.dumps({"v": GENERATOR_VERSION, "synth": synth, "inputs": inputs},
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    d = cfg.dataset
    if d.kind != "synthetic" or "synth" not in d:
        log.error("dataset %r is a real dataset (kind=%s): the data stage only builds the "
                  "synthetic ones; point dataset.root (or BOP_ROOT) at your download instead",
                  d.name, d.kind)
        return 2
    root = Path(d.root)
    try:
        h = synth_hash(d.synth)
    except FileFormatError as e:  # a missing models folder or scan: one line, bad input
        log.error("%s", e)
        return 2
    marker = root / ".complete.json"
    done = False
    if marker.is_file():
        try:
            done = json.loads(marker.read_text()).get("synth_hash") == h
        except json.JSONDecodeError:
            done = False
    building = root / ".building.json"
    if done:
        log.info("%s: complete (%s matches the config), not rebuilt", root, marker.name)
    else:
        stale = marker.is_file() or (building.is_file() and
                                     json.loads(building.read_text()).get("synth_hash") != h)
        if stale:  # built (or half built) from another config: resuming would mix the two
            log.warning("%s: built from another synth config; removing it and rebuilding", root)
            shutil.rmtree(root)
        write_json(building, {"synth_hash": h})
        t0 = time.perf_counter()
        report = build_dataset(d.synth, root, fail_fast=bool(cfg.engine.fail_fast),
                               progress=bool(cfg.engine.progress),
                               workers=int(d.synth.get("workers", 1)))
        write_json(root / "report.json", report.to_dict())
        if not report.ok:
            log.error("%s: %d work units failed (see %s)", root, len(report.failed),
                      root / "report.json")
            return 1
        write_json(marker, {"synth_hash": h, "size": str(d.synth.size),
                            "seconds": round(time.perf_counter() - t0, 2)})
        building.unlink()
        log.info("%s built in %.1f s", root, time.perf_counter() - t0)
    ds = BopDataset.from_config(d)
    text = write_summary(ds, d.name, targets_file=d.targets_file,
                         low_visib=float(d.synth.ignore_visib_fract))
    print(text)
    print(f"contact sheet: {root / 'summary' / 'contact_sheet.png'}")
    return 0


if __name__ == "__main__":
    entry(__name__, main)
