"""Stage ``match``: proposals x template descriptors -> BOP results JSON.

    python -m stages.match dataset=synth_hopev2 segmentor=classical descriptor=classical

Reads ``outputs/<ds>/proposals/<seg>/scene_NNNNNN.parquet`` (masks in the raw pixels of
the test images, as ``propose`` made them) and
``outputs/<ds>/descriptors/<descriptor>/<source>/templates.parquet``, describes every proposal
(crops of the test image, same colour conversion as ``propose``), scores and selects
detections (``cfg.matching``) and writes ``outputs/<ds>/results/<method>_<ds>-<split>.json``,
boxes and masks in the raw pixels of each image (HOT3D: raw fisheye, where BOP evaluates)
(``method = matching.method_name`` or ``gfreedet-<seg>`` / ``cnos-<seg>`` for CAD templates).
Work units = scenes (kept under ``results/<method>/``, resumable), with ``report.json`` there.

Every record of one image carries time = segmenter seconds + matching seconds of that image.
Records are sorted (scene, image, -score, category, box); everything but ``time`` is
deterministic, and ``matching.fixed_time=<s>`` writes that time on every record instead, which
makes the file (and its scores) byte-identical across runs; ``-1`` is BOP's "time not recorded"
(average time -1). The DVC DAG does that; the measured mean time per image stays in
``report.json`` (``mean_time_s_images_with_detections``), where the leaderboard reads it,
split into segmenter, crops + descriptor and matching (``mean_time_split_s``).

Faults: a test image that cannot be read again for its crops (missing, empty, truncated,
undecodable) is left out of its scene (``skip_item``, item ``scene_NNNNNN/im_NNNNNN``); a bad
scene-level file fails the scene. Scenes whose propose unit failed and images the propose
stage skipped are left out without being counted again (the propose report counts them):
``report.json`` lists them under ``left_out_upstream``. Images without proposals give no
record (their GT counts as missed) and are not read.
"""

from __future__ import annotations

import json
import logging

import numpy as np
from omegaconf import OmegaConf

from pipeline.bop.dataset import BopDataset
from pipeline.cli import entry
from pipeline.config import dataset_out_dir, load_config
from pipeline.engine import (
    Finishing,
    commit_inputs,
    left_out_upstream,
    open_stage_dir,
    run_units,
    skip_item,
    skipped_items,
    stage_main,
    unit_options,
    write_report,
)
from pipeline.matching.detect import bop_records, sort_records
from pipeline.matching.run import (
    bank_from_table,
    match_image,
    method_name,
    results_file_name,
)
from pipeline.models import build_descriptor
from pipeline.models.crops import to_model_image
from pipeline.models.descriptors.store import read_templates
from pipeline.models.masks import rle_encode
from pipeline.models.segmenters.store import (
    image_item,
    iter_images,
    read_proposals,
    targets_by_scene,
)
from pipeline.utils.files import FileFormatError, read_json, write_json
from pipeline.utils.inputs import not_recording

log = logging.getLogger("stages.match")


def make_work(cfg):
    """``work(key)`` matching one scene (also built in each engine worker); the descriptor and
    the template bank are built at the first unit and kept."""
    ds = BopDataset.from_config(cfg.dataset)
    root = dataset_out_dir(cfg)
    source = cfg.onboarding.source
    tmpl_path = root / "descriptors" / cfg.descriptor.name / source / "templates.parquet"
    prop_dir = root / "proposals" / cfg.segmentor.name
    work_dir = root / "results" / method_name(cfg)
    scenes = targets_by_scene(ds, cfg.dataset.targets_file)
    state: dict = {}

    def part(key: str):
        return work_dir / f"{key}.json"

    def setup() -> None:
        if state:
            return
        with not_recording():  # stage-wide (in the folder's config above), no scene's input
            desc = build_descriptor(cfg.descriptor, cfg.device)
            bank = bank_from_table(read_templates(tmpl_path), cfg.device)
        # both or neither: a failed set-up is tried (and reported) again by the next scene
        state["desc"], state["bank"] = desc, bank

    def work(key: str) -> None:
        setup()
        sid = int(key.split("_")[1])
        wanted = set(scenes[sid])
        df = read_proposals(prop_dir / f"{key}.parquet")
        ds.open_scene(sid)  # a bad scene-level file fails the whole scene
        seen, recs, split = set(), [], []
        for ip in iter_images(df):
            if ip.im_id not in wanted:
                continue
            seen.add(ip.im_id)
            if len(ip.proposals) == 0:  # nothing to describe: no record, the image is done
                continue
            try:
                img = to_model_image(ds.read_image(sid, ip.im_id, undistort=False),
                                      cfg.dataset.color)
            except FileFormatError as e:  # this image's file: left out, the scene goes on
                skip_item(image_item(sid, ip.im_id), e)
                continue
            m = match_image(img, ip.proposals, state["desc"], state["bank"], cfg.matching,
                            what=f"scene {sid} image {ip.im_id}")
            segs = None
            if cfg.matching.write_segmentation:
                segs = [rle_encode(ip.proposals.masks[i]) for i in m.detections.proposal_index]
            recs += bop_records(sid, ip.im_id, m.detections, ip.time_s + m.seconds, segs)
            split.append([ip.im_id, round(float(ip.time_s), 6), round(m.describe_seconds, 6),
                          round(m.seconds - m.describe_seconds, 6)])
        upstream = {s.item for s in skipped_items(prop_dir, key)}  # propose counted those
        missing = sorted(i for i in wanted - seen if image_item(sid, i) not in upstream)
        if missing:
            raise ValueError(f"{prop_dir / (key + '.parquet')} has no proposals for images "
                             f"{missing[:10]}: re-run stages.propose")
        commit_inputs()  # before the part is_done looks for
        write_json(part(key), {"scene_id": sid, "n_images": len(seen), "records": recs,
                               "time_split": split}, indent=None)

    return work


@stage_main("match")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    ds = BopDataset.from_config(cfg.dataset)
    root = dataset_out_dir(cfg)
    seg, source = cfg.segmentor.name, cfg.onboarding.source
    method = method_name(cfg)
    results_path = root / "results" / results_file_name(cfg)
    mcfg = {k: v for k, v in OmegaConf.to_container(cfg.matching).items() if k != "fixed_time"}
    tmpl_path = root / "descriptors" / cfg.descriptor.name / source / "templates.parquet"
    prop_dir = root / "proposals" / seg
    scenes = targets_by_scene(ds, cfg.dataset.targets_file)
    # the folder remembers the config and its inputs' times: re-made proposals or templates
    # are matched again instead of resumed from stale parts
    work_dir = open_stage_dir(root / "results" / method, {
        "dataset": OmegaConf.to_container(cfg.dataset),
        "segmentor": OmegaConf.to_container(cfg.segmentor),
        "descriptor": OmegaConf.to_container(cfg.descriptor), "matching": mcfg,
        "source": source,
        "inputs": {p.name: p.stat().st_mtime_ns if p.is_file() else None
                   for p in [tmpl_path, *(prop_dir / f"scene_{s:06d}.parquet" for s in scenes)]}},
        cfg.engine)

    def part(key: str):
        return work_dir / f"{key}.json"

    keys = [f"scene_{s:06d}" for s in scenes]
    # scenes the propose stage failed (and counted): left out here, not failed a second time
    prop_failed = left_out_upstream("match", keys, prop_dir / "report.json",
                                    lambda k: (prop_dir / f"{k}.parquet").is_file(),
                                    "propose unit")
    report = run_units("match", [k for k in keys if k not in prop_failed], make_work(cfg),
                       is_done=lambda k: part(k).is_file(), record_dir=work_dir,
                       **unit_options(cfg), factory=("stages.match:make_work", argv))
    records, times, n_images, split = [], {}, 0, []
    for k in keys:
        if not part(k).is_file():
            continue
        p = read_json(part(k), "match part")
        n_images += int(p["n_images"])
        split += [row[1:] for row in p.get("time_split", [])]
        for r in p["records"]:
            times[(r["scene_id"], r["image_id"])] = r["time"]
        records += p["records"]
    fin = Finishing("match")
    if cfg.matching.fixed_time is not None:  # measured times stay in report.json
        log.info("match %s: writing time %s on every record (matching.fixed_time); measured "
                 "times are in %s", method, cfg.matching.fixed_time, work_dir / "report.json")
        for r in records:
            r["time"] = float(cfg.matching.fixed_time)
    records = sort_records(records)
    with fin(str(results_path)):
        write_json(results_path, records, indent=None)
    rep = report.to_dict()
    rep.update({"method": method, "results": str(results_path), "n_images": n_images,
                "n_detections": len(records),
                "mean_time_s_images_with_detections": float(np.mean(list(times.values())))
                if times else None,
                "fixed_time": cfg.matching.fixed_time,
                # per image with proposals: segmenter (propose), crops + descriptor, matching
                "mean_time_split_s": dict(zip(
                    ("segmenter", "descriptor", "matching"),
                    (round(float(v), 6) for v in np.mean(split, axis=0)), strict=True))
                if split else None,
                "n_images_time_split": len(split),
                "left_out_upstream": {
                    "units": prop_failed,
                    "items": [s.item for k in keys for s in skipped_items(prop_dir, k)]},
                **fin.report()})
    write_report(work_dir / "report.json", rep, report)
    log.info("match %s: %d images, %d detections -> %s (%d scene failures)", method, n_images,
             len(records), results_path, len(report.failed))
    print(json.dumps({k: rep[k] for k in ("method", "n_images", "n_detections")}))
    return fin.exit_code(report.exit_code(bool(cfg.engine.get("strict", False))))


if __name__ == "__main__":
    entry(__name__, main)
