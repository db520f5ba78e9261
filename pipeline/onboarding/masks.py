"""Onboarding masks of one sequence, by the configured method, with IoU against shipped GT.

Methods (``conf/onboard_masks/<method>.yaml``, built by ``build_mask_method``), each a
``MaskMethod`` whose ``estimate(seq, seed)`` gives the masks of every frame: ``grabcut_hull``
(weight-free), ``sam`` (SAM prompted from the poses) and ``gt`` (the shipped ``mask_visib``).

Per sequence ``obj_XXXXXX_<side>``: ``NNNNNN.png`` per frame (uint8 0 / 255, ideal-camera
pixels, ``pipeline.formats.onboarding_masks``) and ``iou.json`` (per-frame IoU vs GT where GT
exists, the GT-free ``quality``, the method's diagnostics), written last to mark the unit done;
its seconds go to ``timings/obj_XXXXXX_<side>.json``.
"""

from __future__ import annotations

import copy
import time
import weakref
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from pipeline.bop.dataset import BopDataset
from pipeline.config import build
from pipeline.formats.onboarding_masks import write_onboarding_mask
from pipeline.formats.timings import read_unit_seconds, write_unit_seconds
from pipeline.layout import frame_file, frame_names, parse_sequence_key, sequence_key
from pipeline.masks import mask_iou
from pipeline.onboarding.grabcut_hull import (
    DeskFit,
    GrabCutHull,
    MaskEstimate,
    NoObjectFoundError,
    desk_key,
)
from pipeline.onboarding.quality import QualityCheck, consensus_clip, mask_quality
from pipeline.onboarding.sequence import OnboardingSequence, load_sequence
from pipeline.utils.files import FileFormatError, read_json, write_json

RECORD = "iou.json"  # a sequence's record, written last: the unit is done once it exists


class NoShippedMasksError(FileFormatError):
    """``onboard_masks=gt`` on a dataset without onboarding ``mask_visib``."""


class MaskMethod:
    """An onboarding-mask method: ``estimate(seq, seed)`` -> the mask of every frame of the
    sequence (``MaskEstimate``). ``method`` names it in the records, ``max_frames`` is how
    many frames of a sequence it sees (None: all, else evenly spaced)."""

    method: str
    max_frames: int | None

    def estimate(self, seq: OnboardingSequence, seed: int = 0) -> MaskEstimate:
        raise NotImplementedError

    def alternatives(self) -> list[MaskMethod]:
        """The same method with other settings, tried in order when the GT-free check flags
        a sequence's masks (none by default)."""
        return []


def build_mask_method(cfg_onboard_masks, device: str = "cpu") -> MaskMethod:
    """The ``MaskMethod`` of ``cfg.onboard_masks`` (its ``_target_``), on ``device``."""
    return build(cfg_onboard_masks, "onboard_masks", name="method", pass_name=True,
                 device=device)


class ShippedMasks(MaskMethod):
    """``onboard_masks=gt``: the dataset's shipped ``mask_visib`` of each frame."""

    def __init__(self, *, method: str, max_frames: int | None, device: str) -> None:
        self.method, self.max_frames = method, max_frames

    def estimate(self, seq: OnboardingSequence, seed: int = 0) -> MaskEstimate:
        if seq.gt_masks is None:
            raise NoShippedMasksError(
                f"onboard_masks=gt: sequence {seq.key} ships no mask_visib/ (only some datasets, "
                "e.g. HOPE, do); use onboard_masks=grabcut_hull (weight-free) or onboard_masks=sam")
        return MaskEstimate([m.copy() for m in seq.gt_masks], {"method": "gt"})


class GrabCutHullMasks(MaskMethod):
    """``onboard_masks=grabcut_hull``: desk model, visual hull and GrabCut from images and poses
    alone (``pipeline.onboarding.grabcut_hull``, ``conf/onboard_masks/grabcut_hull.yaml``).
    """

    def __init__(self, *, method: str, max_frames: int | None, iterations: int,
                 work_max_side: int, extrude_to_desk: bool, up_min_spread: float,
                 desk: Mapping, seed: Mapping, hull: Mapping, grabcut: Mapping,
                 footprint: Mapping, retry: list[Mapping], device: str) -> None:
        self.method, self.max_frames = method, max_frames
        self.retry = [dict(r) for r in retry]
        self.options = OmegaConf.create({
            "iterations": int(iterations), "work_max_side": int(work_max_side),
            "extrude_to_desk": bool(extrude_to_desk), "up_min_spread": float(up_min_spread),
            "desk": desk, "seed": seed, "hull": hull, "grabcut": grabcut,
            "footprint": footprint})
        OmegaConf.set_struct(self.options, True)  # a key the YAML lacks is an error naming it
        self.desks = LastDesk()  # shared with the alternatives (their copies): retries reuse it

    def estimate(self, seq: OnboardingSequence, seed: int = 0) -> MaskEstimate:
        key = desk_key(self.options)
        g = GrabCutHull(seq, self.options, seed, desk=self.desks.get(seq, key))
        try:
            return g.estimate()
        finally:  # (a hull that came out empty still fitted the desk)
            if g.desk is not None:
                self.desks.put(seq, key, g.desk)

    def alternatives(self) -> list[MaskMethod]:
        """One method per ``retry`` entry: its settings merged over these (no retries of its
        own); a key the settings lack is an error naming it."""
        out = []
        for r in self.retry:
            alt = copy.copy(self)
            alt.options = OmegaConf.merge(self.options, r)
            alt.retry = []
            out.append(alt)
        return out


class LastDesk:
    """The last sequence's ``DeskFit``, for the retries of that sequence: given back only for
    the same sequence object and the same desk settings (``desk_key``), and let go as soon as
    that sequence is (its samples are tens of MB)."""

    def __init__(self) -> None:
        self._entry: tuple[weakref.ref, str, DeskFit] | None = None

    def get(self, seq: OnboardingSequence, key: str) -> DeskFit | None:
        e = self._entry
        return e[2] if e is not None and e[0]() is seq and e[1] == key else None

    def put(self, seq: OnboardingSequence, key: str, desk: DeskFit) -> None:
        self._entry = (weakref.ref(seq, lambda _: self._drop()), key, desk)

    def _drop(self) -> None:
        self._entry = None


def sequence_keys(ds: BopDataset) -> list[str]:
    """``obj_XXXXXX_<side>`` of every onboarding sequence folder of the dataset, sorted."""
    d = ds.root / ds.onboarding_split
    if not d.is_dir():
        raise FileFormatError(f"onboarding folder not found: {d} (the dataset ships no static "
                              "onboarding sequences)")
    keys = []
    for p in sorted(d.iterdir()):
        try:
            keys += [sequence_key(*parse_sequence_key(p.name))] if p.is_dir() else []
        except ValueError:
            continue  # not a sequence folder
    return keys


def build_check(cfg_mask_check) -> QualityCheck:
    """The GT-free check of ``cfg.mask_check`` (its ``_target_``)."""
    return build(cfg_mask_check, "mask_check")


def run_sequence(ds: BopDataset, obj_id: int, side: str, method: MaskMethod,
                 out_dir: str | Path, seed: int = 0, check: QualityCheck | None = None) -> dict:
    """Estimate and write the masks of one sequence, scored by the GT-free ``check`` (None or
    disabled: none); returns the ``iou.json`` record. Its load and estimate seconds go to
    ``<out_dir>/timings/<sequence>.json`` (``sequence_seconds``), not into the record."""
    seq_dir = Path(out_dir) / sequence_key(obj_id, side)
    t0 = time.perf_counter()
    seq = load_sequence(ds.onboarding(obj_id, side), obj_id, side, with_gt=True,
                        max_frames=method.max_frames)
    t_load = time.perf_counter() - t0
    est, quality, retries = estimate_checked(seq, method, seed, check)
    t_est = time.perf_counter() - t0 - t_load
    for im_id, m in zip(seq.im_ids, est.masks, strict=True):
        write_onboarding_mask(seq_dir / frame_file(im_id), m)
    rec: dict = {"sequence": seq.key, "obj_id": obj_id, "side": side, "method": method.method,
                 "n_frames": len(seq), "im_ids": seq.im_ids, "has_gt": seq.gt_masks is not None}
    if seq.gt_masks is not None:
        ious = [mask_iou(m, g) for m, g in zip(est.masks, seq.gt_masks, strict=True)]
        rec.update(iou=[round(v, 6) for v in ious], mean_iou=float(np.mean(ious)),
                   min_iou=float(np.min(ious)))
    if quality is not None:
        rec["quality"] = {**quality, "flagged_im_ids": [seq.im_ids[i] for i in
                                                         quality.get("flagged_frames", [])]}
    if retries:
        rec["retries"] = retries
    rec["info"] = _jsonable(est.info)
    write_unit_seconds(out_dir, seq.key, {"load": t_load, "estimate": t_est,  # beside the data
                                          **{f"step_{k}": v for k, v in est.seconds.items()}})
    write_json(seq_dir / RECORD, rec)
    return rec


def estimate_checked(seq: OnboardingSequence, method: MaskMethod, seed: int,
                      check: QualityCheck | None) -> tuple[MaskEstimate, dict | None, list]:
    """The method's masks and their GT-free check, retried on ``method.alternatives()`` while the
    check scores them under ``threshold`` or flags them (too few good frames, a score under
    ``drop_below``, no hull), keeping the best: masks it does not flag before those it flags,
    flagged ones with some good frame before those with none, then the higher score.

    Returns the masks kept, their check and, where there were retries, one record per attempt
    (``retry`` 0: the first; each one's ``mean_iou`` where GT exists, for the record only: the
    choice never sees GT).
    """
    if check is None or not check.enabled:
        return method.estimate(seq, seed), None, []

    def attempt(m: MaskMethod) -> tuple[MaskEstimate | None, dict, str | None]:
        try:
            est = m.estimate(seq, seed)
        except NoObjectFoundError as e:
            return None, {"score": -1.0, "flagged": True, "reason": str(e)}, str(e)
        sils: list[np.ndarray] = []
        q = mask_quality(seq.images, est.masks, seq.cameras, seq.R, seq.t_mm, check,
                         silhouettes=sils)
        clipped, frames = consensus_clip(est.masks, sils, q, check)
        if frames:  # frames that leak, cut to the others' hull: kept where the score gains
            q2 = mask_quality(seq.images, clipped, seq.cameras, seq.R, seq.t_mm, check)
            if q2["score"] > q["score"]:
                est = replace(est, masks=clipped, info={**est.info, "clipped_frames": frames})
                q = {**q2, "clipped_frames": frames}
        return est, q, None

    def gt_iou(est: MaskEstimate | None) -> dict:
        if est is None or seq.gt_masks is None:
            return {}
        return {"mean_iou": round(float(np.mean([mask_iou(m, g) for m, g in
                                                  zip(est.masks, seq.gt_masks, strict=True)])),
                                  6)}

    best, q, err = attempt(method)
    retries = [{"retry": 0, **_check_record(q), **gt_iou(best),
                **({"error": err} if err else {})}]
    def rank(q: dict) -> tuple[bool, bool, float]:
        # a score over the threshold is not enough: masks that all run along the image border
        # (a desk of the object's colours taken in whole) agree with each other perfectly.
        # Among flagged masks, those with no good frame at all come last: the whole desk
        # (every frame flagged, scoring 0.96-0.99) had been kept over masks with half their
        # frames good (0.94; synth_hopev2's can on a desk of its colours, IoU 0.43 kept over
        # 0.89). (More good frames first, whatever the score, cost synth_hot3d's mugs: IoU 0.79
        # -> 0.64 on one side for 0.74 -> 0.77 on another)
        some_good = len(q.get("flagged_frames", range(len(seq)))) < len(seq)
        return not q["flagged"], some_good, q["score"]

    def passes(q: dict) -> bool:
        return not q["flagged"] and q["score"] >= check.threshold

    kept = 0  # the attempt whose masks are kept (the best so far: the first of equals)
    for k, alt in enumerate(method.alternatives() if not passes(q) else [], start=1):
        est, q2, err2 = attempt(alt)
        retries.append({"retry": k, **_check_record(q2), **gt_iou(est),
                        **({"error": err2} if err2 else {})})
        if est is not None and (best is None or rank(q2) > rank(q)):
            best, q, kept = est, q2, k
        if passes(q):
            break
    if best is None:
        raise NoObjectFoundError(err)
    for r in retries:
        r["kept"] = r["retry"] == kept
    return best, q, (retries if len(retries) > 1 else [])


def _check_record(q: dict) -> dict:
    """What a retry's record keeps of its check: the score, the flag and the features."""
    return {k: q[k] for k in ("score", "flagged", "inside", "area_cv", "outside_px",
                              "max_outside_px", "clipped_frames", "flagged_frames") if k in q}


def _jsonable(x):
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    return x


def summarize(out_dir: str | Path, keys: list[str]) -> dict:
    """``metrics.json`` content: mean / min IoU per object and overall over sequences with GT.

    Per object, the frames of both sides count equally; ``overall.mean_iou`` is the mean of
    the per-sequence means, ``overall.mean_iou_frames`` the mean over all frames.
    """
    per_seq, per_obj, frames = {}, {}, []
    checked = []
    for k in keys:
        p = Path(out_dir) / k / RECORD
        if not p.is_file():
            continue
        r = read_json(p, "onboarding mask record")
        q = r.get("quality")
        qv = {} if q is None else {"check_score": q["score"], "flagged": bool(q["flagged"]),
                                   "check_reason": q.get("reason"),
                                   "flagged_frames": q.get("flagged_im_ids", [])}
        if q is not None:
            checked.append((k, r["obj_id"], r["side"], q))
        if not r.get("has_gt"):
            per_seq[k] = {"has_gt": False, "n_frames": r["n_frames"], **qv}
            continue
        per_seq[k] = {"mean_iou": round(r["mean_iou"], 6), "min_iou": round(r["min_iou"], 6),
                      "n_frames": r["n_frames"], **qv}
        per_obj.setdefault(str(r["obj_id"]), []).extend(r["iou"])
        frames.extend(r["iou"])
    objects = {o: {"mean_iou": round(float(np.mean(v)), 6), "min_iou": round(float(np.min(v)), 6),
                   "n_frames": len(v)}
               for o, v in sorted(per_obj.items(), key=lambda kv: int(kv[0]))}
    seq_means = [v["mean_iou"] for v in per_seq.values() if "mean_iou" in v]
    overall = {"n_sequences": len(per_seq), "n_sequences_with_gt": len(seq_means),
               "mean_iou": round(float(np.mean(seq_means)), 6) if seq_means else None,
               "min_iou": round(float(np.min(frames)), 6) if frames else None,
               "mean_iou_frames": round(float(np.mean(frames)), 6) if frames else None}
    if checked:
        frames = {k: q.get("flagged_im_ids", []) for k, _o, _s, q in checked}
        overall["check"] = {
            "threshold": checked[0][3]["threshold"],
            "frame_threshold": checked[0][3].get("frame_threshold"),
            "min_score": round(float(min(q["score"] for *_, q in checked)), 4),
            "n_frames": sum(int(q.get("n_frames", 0)) for *_, q in checked),
            "n_flagged_frames": sum(len(v) for v in frames.values()),
            "n_flagged": sum(bool(q["flagged"]) for *_, q in checked),
            "flagged": [{"sequence": k, "obj_id": o, "side": sd, "score": q["score"],
                         "reason": q.get("reason")}
                        for k, o, sd, q in checked if q["flagged"]],
            "flagged_frames": {k: v for k, v in frames.items() if v}}
    return {"overall": overall, "objects": objects, "sequences": per_seq}


def sequence_seconds(out_dir: str | Path, keys: list[str]) -> dict[str, dict[str, float]]:
    """``{sequence: {"load": s, "estimate": s}}`` of the sequences measured (their
    ``timings/<sequence>.json``; one not measured is left out)."""
    return {k: t for k in keys if (t := read_unit_seconds(out_dir, k))}


def stage_timings(seconds: dict[str, dict[str, float]]) -> dict:
    """The stage's ``timings.json``: the mean estimate seconds per sequence measured."""
    est = [t["estimate"] for t in seconds.values() if "estimate" in t]
    return {"mean_seconds_per_sequence": round(float(np.mean(est)), 3) if est else None,
            "n_sequences_measured": len(est)}


def check_warnings(metrics: dict, dataset: str) -> list[str]:
    """One line per sequence the GT-free check flagged (left out of the fit), naming dataset,
    object and sequence, and one per other sequence with flagged frames, naming them (their
    image ids: left out of the fit)."""
    chk = metrics["overall"].get("check") or {}
    out = [f"{dataset}: object {f['obj_id']} sequence {f['sequence']}: the masks look wrong, "
           f"sequence left out of the fit (GT-free check: {f['reason']})"
           for f in chk.get("flagged", [])]
    dropped = {f["sequence"] for f in chk.get("flagged", [])}
    n = {k: v.get("n_frames") for k, v in metrics["sequences"].items()}
    for k, frames in (chk.get("flagged_frames") or {}).items():
        if k not in dropped:
            out.append(f"{dataset}: sequence {k}: {len(frames)} of {n.get(k, '?')} frames' masks "
                       f"look wrong, left out of the fit (GT-free check under "
                       f"{chk.get('frame_threshold')}): frames {frame_names(frames)}")
    return out


def format_table(metrics: dict, seconds: dict[str, dict[str, float]] | None = None) -> str:
    """A small plain-text table of ``summarize``'s output, with each sequence's estimate
    seconds of ``seconds`` (``sequence_seconds``; blank where not measured)."""
    seconds = seconds or {}

    def secs(k: str | None) -> str:
        if k is None:
            m = stage_timings(seconds)["mean_seconds_per_sequence"]
        else:
            m = seconds.get(k, {}).get("estimate")
        return f"{m:>7.2f}" if m is not None else f"{'':>7}"

    lines = [f"{'sequence':<18} {'mean IoU':>9} {'min IoU':>9} {'s':>7} {'check':>6}"]
    for k, v in metrics["sequences"].items():
        bad = v.get("flagged_frames") or []
        chk = "" if "check_score" not in v else (
            f" {v['check_score']:>6.3f}" + ("  FLAGGED" if v["flagged"] else "")
            + (f"  {len(bad)} frames flagged" if bad and not v["flagged"] else ""))
        if "mean_iou" in v:
            lines.append(f"{k:<18} {v['mean_iou']:>9.4f} {v['min_iou']:>9.4f} {secs(k)}{chk}")
        else:
            lines.append(f"{k:<18} {'(no GT)':>9} {'':>9} {secs(k)}{chk}")
    o = metrics["overall"]
    if o["mean_iou"] is not None:
        lines.append(f"{'overall':<18} {o['mean_iou']:>9.4f} {o['min_iou']:>9.4f} {secs(None)}")
    return "\n".join(lines)


def sequence_done(out_dir: str | Path, key: str) -> bool:
    """Sequence ``key``'s masks are all written (its ``iou.json`` exists)."""
    return (Path(out_dir) / key / RECORD).is_file()


class EstimateSequences:
    """``work(key)`` of the onboard_masks stage: one sequence's masks and record into ``out``
    by the configured method (built once: the SAM predictor is loaded once)."""

    def __init__(self, dataset: BopDataset, cfg_onboard_masks, out: str | Path, device: str,
                 seed: int, cfg_mask_check=None) -> None:
        self.ds, self.out, self.seed = dataset, out, seed
        self.method = build_mask_method(cfg_onboard_masks, device)
        self.check = None if cfg_mask_check is None else build_check(cfg_mask_check)

    def __call__(self, key: str) -> None:
        obj_id, side = parse_sequence_key(key)
        run_sequence(self.ds, obj_id, side, self.method, self.out, self.seed, self.check)
