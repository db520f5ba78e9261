"""The range of every numeric setting of ``conf/``, in one table (``RANGES``).

A setting is named by its path in the composed config, list positions left out
(``dataset.synth.test.cameras.width``); a key several options of a group share has one range.
``ALIASES`` lets blocks that repeat another's keys take their ranges (the SAM-prompted masks'
``prompt``, the masks' ``retry``, the synthetic ``sizes`` and cameras, ``synth_hard``'s
lighting). ``problem(path, value)`` says what is wrong with a value (None: nothing, or no
range); ``pipeline.config`` raises it as a ``ConfigError``. ``tests/test_ranges.py`` holds that
every numeric key of ``conf/`` has a range, no range names a missing key, and every shipped
value is in range.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from typing import Any


@dataclass(frozen=True)
class Range:
    """The values a numeric setting takes: a number (``integer``: a whole one) between ``lo``
    and ``hi`` (excluded where ``open_lo`` / ``open_hi``); ``null`` also null (the YAML's
    "off" / "all" / "default"); ``items``: a non-empty list of such numbers (a positive
    ``items``: exactly that many); ``pair``: a list ``[low, high]`` with low <= high."""

    lo: float | None = None
    hi: float | None = None
    open_lo: bool = False
    open_hi: bool = False
    integer: bool = False
    null: bool = False
    items: int | None = None
    pair: bool = False

    def nullable(self) -> Range:
        return replace(self, null=True)

    def list(self, n: int = 0) -> Range:
        return replace(self, items=n)

    def pairs(self) -> Range:
        return replace(self, pair=True)

    def describe(self) -> str:
        """The range in words: ``an integer >= 1``, ``a list of numbers in (0, 1]``..."""
        if self.lo is not None and self.hi is not None:
            bounds = (f" in {'(' if self.open_lo else '['}{_num(self.lo)}, {_num(self.hi)}"
                      f"{')' if self.open_hi else ']'}")
        elif self.lo is not None:
            bounds = f" {'>' if self.open_lo else '>='} {_num(self.lo)}"
        elif self.hi is not None:
            bounds = f" {'<' if self.open_hi else '<='} {_num(self.hi)}"
        else:
            bounds = ""
        kind = "integer" if self.integer else "number"
        if self.pair:
            out = f"[low, high] with low <= high, {kind}s{bounds}"
        elif self.items is not None:
            out = f"a list of {f'{self.items} ' if self.items else ''}{kind}s{bounds}"
        else:
            out = f"{'an' if self.integer else 'a'} {kind}{bounds}"
        return f"null or {out}" if self.null else out

    def _number_ok(self, v: Any) -> bool:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            return False
        if self.integer and not isinstance(v, int):
            return False
        try:
            if not math.isfinite(v):
                return False
        except OverflowError:  # an int beyond the float range
            return False
        if self.lo is not None and (v <= self.lo if self.open_lo else v < self.lo):
            return False
        return not (self.hi is not None and (v >= self.hi if self.open_hi else v > self.hi))

    def accepts(self, value: Any) -> bool:
        if value is None:
            return self.null
        if self.pair or self.items is not None:
            if not isinstance(value, (list, tuple)) or not value:
                return False
            if (self.pair and len(value) != 2) or (self.items and len(value) != self.items):
                return False
            if not all(self._number_ok(v) for v in value):
                return False
            return not self.pair or value[0] <= value[1]
        return self._number_ok(value)


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else repr(x)


# the ranges most settings take
COUNT = Range(lo=1, integer=True)                    # a count, a size in px, a step number
COUNT0 = Range(lo=0, integer=True)                   # ... where 0 means none / off
FRACTION = Range(lo=0, hi=1)                         # a share, a probability, an IoU
POSITIVE = Range(lo=0, open_lo=True)                 # a length, a scale, a factor
NONNEG = Range(lo=0)                                 # a weight, a tolerance, a margin
NUMBER = Range()                                     # any finite number
GREY = Range(lo=0, hi=255, integer=True)             # an 8-bit grey level
DEGREES_FOV = Range(lo=0, hi=180, open_lo=True, open_hi=True)
IOU_THRESHOLD = Range(lo=0, hi=1, open_lo=True)

_CAMERA = {  # a synthetic camera (dataset.synth.onboarding.camera, dataset.synth.test.cameras)
    "width": COUNT, "height": COUNT, "fov_deg": DEGREES_FOV, "fy_ratio": POSITIVE,
    "first_scene_id": COUNT0, "k": NUMBER.list(), "p": NUMBER.list(), "s": NUMBER.list()}

_SYNTH = {
    "seed": COUNT0, "workers": COUNT, "depth_scale": POSITIVE,
    "jpg_quality": Range(1, 100, integer=True),
    "image_scale": POSITIVE, "ignore_visib_fract": FRACTION, "targets_min_visib_fract": FRACTION,
    "lighting.elevation_deg": Range(0, 90).pairs(), "lighting.ambient": FRACTION.pairs(),
    "lighting.diffuse": NONNEG.pairs(), "lighting.tint": FRACTION,
    "hard.close_prob": FRACTION, "hard.close_jitter": NONNEG, "hard.repeats": POSITIVE.pairs(),
    "objects.params.height_mm": POSITIVE, "objects.params.radius_mm": POSITIVE,
    "onboarding.frames": COUNT, "onboarding.fill": Range(0, 1, open_lo=True),
    "onboarding.elevation_deg": Range(-90, 90).pairs(),
    "test.scenes": COUNT, "test.images_per_scene": COUNT, "test.empty_images_per_scene": COUNT0,
    "test.objects_per_image": COUNT.pairs(), "test.distractors": COUNT0.pairs(),
    "test.duplicate_prob": FRACTION, "test.occluder_prob": FRACTION,
    "test.occluder_fraction": FRACTION.pairs(), "test.occluder_scale": POSITIVE,
    "test.hidden_per_scene": COUNT0, "test.hidden_occluder_fraction": FRACTION,
    "test.hidden_occluder_scale": POSITIVE, "test.lying_prob": FRACTION,
    "test.upside_down_prob": FRACTION, "test.spread_mm": NONNEG,
    "test.elevation_deg": Range(0, 90).pairs(), "test.distance_mm": POSITIVE.pairs(),
    "test.look_jitter_mm": NONNEG,
    "object_count": COUNT.nullable(),  # null: the objects listed, no procedural fill
    # capture effects (pipeline.synth.effects)
    "effects.antialias": COUNT, "effects.shadow": FRACTION, "effects.shadow_softness_deg": NONNEG,
    "effects.shadow_rays": COUNT, "effects.motion_blur": NONNEG.pairs(),
    "effects.defocus_px": NONNEG.pairs(), "effects.vignetting": FRACTION,
    "effects.exposure": NONNEG, "effects.white_balance": NONNEG, "effects.drift_corr": FRACTION,
    "effects.noise_read": NONNEG, "effects.noise_shot": NONNEG,
    "effects.jpeg_quality": Range(1, 100, integer=True).pairs(),
    **{f"test.cameras.{k}": r for k, r in _CAMERA.items()}}

_ONBOARD_MASKS = {
    "max_frames": COUNT.nullable(), "iterations": COUNT, "work_max_side": COUNT,
    "up_min_spread": NONNEG, "box_margin": NONNEG,
    "desk.n_views": COUNT, "desk.sweep_below": NONNEG, "desk.sweep_above": NONNEG,
    "desk.sweep_extent": POSITIVE, "desk.cells_coarse": COUNT, "desk.coarse_step_cells": POSITIVE,
    "desk.cells_fine": COUNT.list(), "desk.span_steps": POSITIVE, "desk.n_fine": COUNT,
    "desk.ncc_window": COUNT, "desk.ncc_min_std": NONNEG, "desk.tilt_deg": NONNEG,
    "desk.tilt_rounds": COUNT0, "desk.tilt_min_gain": FRACTION, "desk.min_contrast": NONNEG,
    "desk.retry_sweep_extent": POSITIVE.nullable(), "desk.min_views": COUNT,
    "desk.mosaic_extents": POSITIVE.list(), "desk.cells_mosaic": COUNT,
    "desk.envelope_px": COUNT0, "desk.exclude_dilate_px": COUNT0,
    "desk.front_cos": Range(-1, 1), "desk.front_min_r": NONNEG,
    "desk.tilt_cells": COUNT.nullable(), "desk.far_cell_scale": POSITIVE,
    "desk.gain_cells": COUNT.nullable(), "desk.vignetting_min": FRACTION.nullable(),
    "seed.rounds": COUNT, "seed.tau": NONNEG, "seed.window_px": COUNT, "seed.min_frac": FRACTION,
    "seed.miss_frac": FRACTION, "seed.open_px": COUNT0,
    "hull.coarse_extent": POSITIVE, "hull.coarse_n": COUNT, "hull.fine_n": COUNT,
    "hull.refine_pad": NONNEG, "hull.tol_px": NONNEG, "hull.min_seen": COUNT0,
    "hull.min_seen_share": FRACTION, "hull.min_seen_frac": FRACTION, "hull.miss_frac": FRACTION,
    "hull.min_miss": COUNT0, "hull.min_component_frac": FRACTION, "hull.below_tol": NONNEG,
    "hull.min_agree_iou": FRACTION,
    "grabcut.max_side": COUNT, "grabcut.crop_margin": NONNEG, "grabcut.bg_margin_px": COUNT0,
    "grabcut.fg_erode_px": COUNT0, "grabcut.tau_object": NONNEG, "grabcut.tau_desk": NONNEG,
    "grabcut.iterations": COUNT, "grabcut.min_component_frac": FRACTION,
    "grabcut.boundary.band_px": COUNT0, "grabcut.boundary.max_side": COUNT,
    "grabcut.boundary.iterations": COUNT, "grabcut.min_sil_iou": FRACTION,
    "grabcut.shadow_rows": COUNT0, "grabcut.shadow_factors": FRACTION.list(),
    "footprint.extent": POSITIVE, "footprint.cells": COUNT, "footprint.core_px": NONNEG,
    "footprint.pr_fg_radius": FRACTION, "footprint.rim": FRACTION, "footprint.iterations": COUNT,
    "footprint.min_cells": COUNT0, "footprint.min_hull_cover": FRACTION,
    "footprint.retry_below_agree": FRACTION, "footprint.height": POSITIVE}

_SEGMENTOR = {
    "max_proposals": COUNT.nullable(), "min_box_frac": FRACTION, "min_mask_frac": FRACTION,
    "max_box_frac": FRACTION, "max_mask_frac": Range(0, 1, open_lo=True),
    "work_size": COUNT, "scales": POSITIVE.list(), "sigma": NONNEG, "min_size_frac": FRACTION,
    "colour_bins": COUNT, "w_colour": NONNEG, "w_size": NONNEG, "w_fill": NONNEG,
    "dedupe_iou": FRACTION, "min_visib_fract": FRACTION,
    "points_per_side": COUNT, "points_per_batch": COUNT, "pred_iou_thresh": FRACTION,
    "stability_score_thresh": FRACTION, "stability_score_offset": NONNEG,
    "box_nms_thresh": FRACTION, "crop_n_layers": COUNT0, "crop_nms_thresh": FRACTION,
    "crop_overlap_ratio": FRACTION, "crop_n_points_downscale_factor": COUNT,
    "min_mask_region_area": COUNT0, "resize_width": COUNT.nullable(),
    "mask_threshold": NUMBER,  # a probability (SAM, FastSAM, YOLOE) or a logit (SAM 2)
    "imgsz": COUNT, "conf": FRACTION, "iou": FRACTION, "num_masks": COUNT,
    "letterbox_fill": GREY, "intra_op_threads": COUNT0}

_DESCRIPTOR = {
    "crop_size": COUNT, "patch_size": COUNT, "batch_size": COUNT, "valid_thresh": FRACTION,
    "crop_fill": GREY, "interpolate_offset": NONNEG, "hue_bins": COUNT, "sat_bins": COUNT,
    "value_bins": COUNT, "orient_bins": COUNT, "layout": COUNT, "shape_grid": COUNT,
    "w_colour": NONNEG, "w_layout": NONNEG, "w_hog": NONNEG, "w_shape": NONNEG}

_FIT = {
    "crop_size": COUNT, "crop_pad": Range(lo=1), "min_mask_px": COUNT0, "holdout_every": COUNT0,
    "background": FRACTION.list(3), "hull_views": COUNT, "hull_tolerance": COUNT0,
    "hull_coarse_res": COUNT, "hull_res": COUNT, "hull_box_margin": POSITIVE,
    "init_max_points": COUNT, "init_scale": POSITIVE,
    "init_opacity": Range(0, 1, open_lo=True, open_hi=True),  # a logit is taken
    "iterations": COUNT, "views_per_step": COUNT, "log_every": COUNT0,
    "sh_degree": Range(0, 3, integer=True), "sh_increase_every": COUNT,
    "opacity_reset_every": COUNT0, "densify_until": COUNT0, "max_bad_steps": COUNT,
    "loss.l1": NONNEG, "loss.ssim": NONNEG, "loss.silhouette": NONNEG,
    "lr.means": NONNEG, "lr.means_final_factor": POSITIVE, "lr.quats": NONNEG,
    "lr.scales": NONNEG, "lr.opacities": NONNEG, "lr.sh0": NONNEG, "lr.shN": NONNEG,
    "densify.start": COUNT0, "densify.every": COUNT, "densify.grow_grad2d": NONNEG,
    "densify.grow_scale3d": NONNEG, "densify.prune_opacity": FRACTION,
    "densify.prune_scale3d": POSITIVE, "densify.max_gaussians": COUNT,
    "eval_alpha_threshold": FRACTION}

_MASK_CHECK = {
    "threshold": NUMBER, "drop_below": NUMBER,  # scores (inside share - a weighted spread)
    "work_max_side": COUNT, "coarse_n": COUNT, "fine_n": COUNT,
    "tol_px": NONNEG, "miss_frac": FRACTION, "min_miss": COUNT0, "min_seen_share": FRACTION,
    "area_cv_weight": NONNEG, "band_px": COUNT, "bins": COUNT, "clip_below": FRACTION,
    "clip_max_share": FRACTION, "frame_threshold": NUMBER, "cover_neighbours": COUNT,
    "border_max": FRACTION, "min_good_share": FRACTION}

_TEMPLATES = {
    "level": COUNT0, "size": COUNT, "fov_deg": DEGREES_FOV, "radius_factor": POSITIVE,
    "up": NUMBER.list(3), "depth_scale_mm": POSITIVE, "mask_alpha_threshold": FRACTION,
    "min_opacity_extent": FRACTION, "batch": COUNT, "contact_sheet.n_objects": COUNT0,
    "contact_sheet.template_ids": COUNT0.list(), "contact_sheet.tile": COUNT}

_MATCHING = {
    "top_k": COUNT, "score_threshold": Range(-1, 1), "nms_iou": FRACTION, "max_dets": COUNT,
    "proposal_batch": COUNT, "template_cache_mb": NONNEG,
    "fixed_time": Range(lo=-1).nullable()}  # seconds; -1: BOP's "not recorded"

_SCORE = {"visib_gt_min": FRACTION, "iou_thresholds": IOU_THRESHOLD.list(),
          "max_dets": COUNT.list(), "time_tolerance_s": NONNEG}

_RENDERER = {"eps2d": NONNEG, "near_plane": POSITIVE, "far_plane": POSITIVE,
             "tile_size": COUNT, "max_chunk_elems": COUNT}

_ENGINE = {
    "workers": COUNT, "lock_wait_s": NONNEG, "report_reserve_mb": NONNEG,
    "ray.num_cpus": NONNEG.nullable(), "ray.num_gpus": NONNEG.nullable(),
    "ray.object_store_memory_mb": POSITIVE.nullable(), "ray.actors": COUNT.nullable(),
    "ray.num_cpus_per_actor": POSITIVE, "ray.num_gpus_per_actor": NONNEG.nullable(),
    "ray.max_restarts": Range(lo=-1, integer=True),   # -1: Ray's "without end"
    "ray.max_task_retries": Range(lo=-1, integer=True)}

RANGES: dict[str, Range] = {
    "seed": COUNT0,
    "dataset.crop_fill": GREY, "dataset.max_image_pixels": COUNT,
    **{f"dataset.synth.{k}": r for k, r in _SYNTH.items()},
    **{f"onboard_masks.{k}": r for k, r in _ONBOARD_MASKS.items()},
    **{f"segmentor.{k}": r for k, r in _SEGMENTOR.items()},
    **{f"descriptor.{k}": r for k, r in _DESCRIPTOR.items()},
    **{f"fit.{k}": r for k, r in _FIT.items()},
    **{f"mask_check.{k}": r for k, r in _MASK_CHECK.items()},
    **{f"templates.{k}": r for k, r in _TEMPLATES.items()},
    **{f"matching.{k}": r for k, r in _MATCHING.items()},
    **{f"score.{k}": r for k, r in _SCORE.items()},
    **{f"renderer.{k}": r for k, r in _RENDERER.items()},
    **{f"engine.{k}": r for k, r in _ENGINE.items()},
}

# blocks that repeat another block's keys: (pattern of the path's start, what it stands for)
ALIASES: tuple[tuple[re.Pattern, str], ...] = tuple((re.compile(p), r) for p, r in (
    (r"^onboard_masks\.prompt\.", "onboard_masks."),        # SamPromptedMasks' grabcut_hull
    (r"^onboard_masks\.retry\.", "onboard_masks."),         # the retry's overrides
    (r"^dataset\.synth\.sizes\.[^.]+\.", "dataset.synth."),  # a size's overrides
    (r"^dataset\.synth\.onboarding\.camera\.", "dataset.synth.test.cameras."),
    (r"^dataset\.synth\.hard\.lighting\.", "dataset.synth.lighting."),
))


def canonical(path: str) -> str:
    """The path ``RANGES`` knows a setting by (``ALIASES`` applied until none applies)."""
    changed = True
    while changed:
        changed = False
        for pat, rep in ALIASES:
            new = pat.sub(rep, path, count=1)
            if new != path:
                path, changed = new, True
    return path


def range_of(path: str) -> Range | None:
    """The range of the setting at ``path`` (list positions left out), None if it has none."""
    return RANGES.get(canonical(path))


def problem(path: str, value: Any) -> str | None:
    """``<path>=<value>: expected <range>`` when ``value`` is outside the range of the setting
    at ``path``; None when it is inside, or when ``path`` has no range."""
    r = range_of(path)
    if r is None or r.accepts(value):
        return None
    shown = list(value) if isinstance(value, tuple) else value
    return f"{path}={_short(shown)}: expected {r.describe()}"


def _short(value: Any) -> str:
    try:
        text = repr(value)
    except ValueError:  # an int of more digits than Python converts
        return "<a number of more than 4300 digits>"
    return text if len(text) <= 80 else text[:77] + "..."


def walk(node: Any, path: str = ""):
    """``(path, value)`` of every leaf of a plain config (dicts and lists) that is a number, a
    list of numbers, null, or anything at a path with a range (``top_k: five``); list
    positions are left out of the paths, a list of numbers (or of nulls) is one leaf."""
    if isinstance(node, dict) and (not path or range_of(path) is None):
        for k, v in node.items():
            yield from walk(v, f"{path}.{k}" if path else str(k))
    elif isinstance(node, (list, tuple)):
        if range_of(path) is not None or (node and all(_is_number(v) or v is None
                                                       for v in node)):
            yield path, list(node)
        else:
            for v in node:
                yield from walk(v, path)
    elif node is None or _is_number(node) or range_of(path) is not None:
        yield path, node


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def problems(node: Any, prefix: str = "") -> list[str]:
    """``problem`` of every leaf of a plain config (``walk``), in the config's order."""
    return [p for path, v in walk(node, prefix) if (p := problem(path, v)) is not None]
