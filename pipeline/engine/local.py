"""Run a stage's work units one by one, resumably, isolating failures.

A work unit is anything with a stable string key (an object id for onboarding, a scene or an
image for inference). ``run_units`` skips units whose ``is_done(key)`` says they are finished
(their outputs were written atomically), runs the rest, and records every failure with its
key, error type and message instead of aborting the run. The caller writes the report
(``RunReport.to_dict``) next to the stage's outputs, so counts of skipped and failed units
reach the final AP report.

Sub-unit faults: a unit may finish with some of its items left out (one corrupt image of a
scene). The unit's ``work`` calls ``skip_item(item, error)`` for each; the entry (unit key,
item, error type, message) lands in ``RunReport.skipped``. With ``record_dir`` given, each
skip is also written at once to ``<record_dir>/.skipped/<unit key>.json`` (atomic), i.e.
before the unit's own outputs exist, so a resumed unit reports the items its first run
skipped, and a unit killed mid-run starts from a clean record when redone.

Records: with ``record_dir`` given (the stage folder, or a ``unit_record.Records`` that also
carries the stage's code digest and the roots that paths are relative to), every finished unit
keeps ``<record_dir>/.done/<unit key>.json``: every file it read (``pipeline.utils.inputs``:
the dataset's JSON files and images, meshes, upstream artifacts) and every file it wrote, with
a digest of each, and the digest of the code that made it (``pipeline.engine.unit_record``).
A unit is done only if ``is_done(key)`` (its outputs exist) *and* that record exists, was made
by the stage's code as it is now, and every file in it is as it was: an input that changed
since (an image restored after a first run skipped it, a model edited), a truncated or edited
output, or a change to the stage's code makes the unit redo. A unit that failed has no record:
the next run retries it. ``redo=True`` (``engine.redo``) redoes every unit; deleting one
``.done/<unit key>.json`` redoes that unit.

Downstream stages read what an upstream stage left out through ``skipped_items`` (the items a
finished unit skipped) and ``failed_units`` (the failures in its ``report.json``): an input
missing for a reason the upstream stage already counted is left out again (and listed in the
downstream report) rather than failed and counted a second time.
"""

from __future__ import annotations

import contextvars
import logging
import time
import traceback
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from pipeline.engine.progress import Progress
from pipeline.engine.unit_record import SKIP_DIR, Records
from pipeline.utils.files import FileFormatError, SetupError, read_json, write_json
from pipeline.utils.inputs import recording, recording_outputs

log = logging.getLogger(__name__)


@dataclass
class UnitFailure:
    key: str
    error: str  # exception class name
    message: str


@dataclass
class SkippedItem:
    """One item (e.g. an image) that a finished unit left out, and why."""

    unit: str     # the unit's key, e.g. "scene_000001"
    item: str     # what was left out, e.g. "im_000003"
    error: str    # exception class name (or a short reason code)
    message: str  # what and where (the path), what to do


@dataclass
class RunReport:
    stage: str
    done: list[str] = field(default_factory=list)
    resumed: list[str] = field(default_factory=list)  # finished by an earlier run, not redone
    failed: list[UnitFailure] = field(default_factory=list)
    skipped: list[SkippedItem] = field(default_factory=list)  # items left out of finished units
    seconds: float = 0.0
    # what ``work`` returned, per unit finished in this run (None left out); not in the report
    returned: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.failed

    def exit_code(self, strict: bool = False) -> int:
        """The stage's exit status: 0 when no unit failed; with failures, 1 when ``strict``
        (``engine.strict``) or when no unit finished at all (nothing for later stages),
        else 0, so that a DAG run goes on with the rest (the failures stay in report.json
        and are counted in the scores)."""
        if not self.failed:
            return 0
        return 1 if strict or not (self.done or self.resumed) else 0

    def gather(self, keys: Sequence[str], todo: set[str], parts: Mapping[str, RunReport],
               load_skips: Callable[[str], list], t0: float) -> RunReport:
        """Merge the per-unit reports of a pool run (``parts``) into this one in key order, as
        a serial run reports: a unit not in ``todo`` (resumed) brings its recorded skips."""
        for k in keys:
            if k not in todo:
                self.skipped += load_skips(k)
            elif k in parts:
                self.done += parts[k].done
                self.failed += parts[k].failed
                self.skipped += parts[k].skipped
                self.returned.update(parts[k].returned)
        return self.finish(len(keys), t0)

    def finish(self, n_units: int, t0: float) -> RunReport:
        """Set the run's seconds since ``t0``; warn of failed units."""
        self.seconds = time.perf_counter() - t0
        if self.failed:
            log.warning("%s: %d of %d units failed (see the stage report)", self.stage,
                        len(self.failed), n_units)
        return self

    def skipped_by_reason(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for s in self.skipped:
            out[s.error] = out.get(s.error, 0) + 1
        return dict(sorted(out.items()))

    def to_dict(self) -> dict[str, Any]:
        return {
            "stage": self.stage,
            "n_done": len(self.done),
            "n_resumed": len(self.resumed),
            "n_failed": len(self.failed),
            "n_skipped": len(self.skipped),
            "done": self.done,
            "resumed": self.resumed,
            "failed": [asdict(f) for f in self.failed],
            "skipped": [asdict(s) for s in self.skipped],
            "skipped_by_reason": self.skipped_by_reason(),
            "seconds": round(self.seconds, 3),
        }


@dataclass
class _UnitContext:
    stage: str
    key: str
    items: list[SkippedItem]
    record: Path | None
    records: Records | None = None
    inputs: dict | None = None
    outputs: dict | None = None
    committed: bool = False


_CURRENT: contextvars.ContextVar[_UnitContext | None] = contextvars.ContextVar(
    "pipeline_engine_unit", default=None)


def skip_item(item: str, error: BaseException | str, message: str | None = None) -> SkippedItem:
    """Record that the running unit leaves ``item`` out (call it from a unit's ``work``).

    ``error`` is the exception that made the item fail (its class name and message are
    recorded) or a short reason code with ``message``. Logged as a warning; outside
    ``run_units`` it raises ``RuntimeError`` (a skip nobody records would be lost).
    """
    ctx = _CURRENT.get()
    if ctx is None:
        raise RuntimeError(f"skip_item({item!r}) called outside run_units: nothing would "
                           "record it")
    if isinstance(error, BaseException):
        name, msg = type(error).__name__, message or str(error) or repr(error)
    else:
        name, msg = str(error), message or str(error)
    s = SkippedItem(ctx.key, str(item), name, msg)
    ctx.items.append(s)
    log.warning("%s: unit %s: %s skipped: %s: %s", ctx.stage, ctx.key, item, name, msg)
    if ctx.record is not None:
        write_json(ctx.record, [asdict(x) for x in ctx.items])
    return s


def _safe_name(key: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in key)


def commit_inputs() -> None:
    """Write the running unit's record now (``.done/<key>.json``: its inputs, its code and
    the outputs written so far; ``complete`` false).

    A unit's ``work`` calls it just before it writes its last output (the one ``is_done``
    looks for), so that a kill between the two cannot leave finished outputs without their
    record (which would redo the unit). Without the call, ``run_units`` writes the record
    once ``work`` returns; either way it is written again, complete, with every output, once
    ``work`` returns. Reads after the call are not recorded.
    """
    ctx = _CURRENT.get()
    if ctx is None or ctx.records is None or ctx.committed:
        return
    ctx.records.write(ctx.key, ctx.inputs or {}, ctx.outputs or {}, complete=False)
    ctx.committed = True


def _record_path(record_dir: str | Path | Records | None, key: str) -> Path | None:
    if record_dir is None:
        return None
    folder = record_dir.dir if isinstance(record_dir, Records) else record_dir
    return Path(folder) / SKIP_DIR / f"{_safe_name(key)}.json"


def done_record_path(record_dir: str | Path | Records, key: str) -> Path:
    """``<record_dir>/.done/<key>.json``: what unit ``key`` was made from and wrote."""
    return Records.of(record_dir).path(key)


def _load_skips(path: Path | None, key: str) -> list[SkippedItem]:
    if path is None or not path.is_file():
        return []
    try:
        return [SkippedItem(**d) for d in read_json(path, "skipped-items record")]
    except (FileFormatError, TypeError) as e:
        log.warning("unit %s: unreadable skipped-items record %s (%s): its skips are not "
                    "counted", key, path, e)
        return []


def skipped_items(record_dir: str | Path, key: str) -> list[SkippedItem]:
    """The items unit ``key`` of the stage writing into ``record_dir`` skipped (``[]`` when
    none, or when the unit never finished)."""
    return _load_skips(_record_path(record_dir, key), key)


def failed_units(report_path: str | Path) -> dict[str, str]:
    """``{unit key: "Error: message"}`` of the failures a stage's ``report.json`` records;
    ``{}`` when the report is missing or unreadable (then nothing counted them)."""
    p = Path(report_path)
    if not p.is_file():
        return {}
    try:
        rep = read_json(p, "stage report")
        return {str(f["key"]): f"{f['error']}: {f['message']}" for f in rep.get("failed", [])}
    except (FileFormatError, AttributeError, KeyError, TypeError) as e:
        log.warning("unreadable stage report %s (%s): its failures are not known here", p, e)
        return {}


def left_out_upstream(stage: str, keys: Iterable[str], report_path: str | Path,
                      has_output: Callable[[str], bool], upstream: str) -> dict[str, str]:
    """``{key: why}`` of the units of ``keys`` that the upstream stage (``upstream``, whose
    ``report.json`` is ``report_path``) failed, and counted, and whose output is missing
    (``has_output(key)`` false): ``stage`` leaves them out instead of failing them a second
    time, and lists them under ``left_out_upstream`` in its report. Each is logged."""
    wanted = set(keys)
    out = {k: v for k, v in failed_units(report_path).items()
           if k in wanted and not has_output(k)}
    for k, why in out.items():
        log.warning("%s: %s left out: its %s failed (%s)", stage, k, upstream, why)
    return out


def run_units(
    stage: str,
    keys: Iterable[str],
    work: Callable[[str], Any],
    is_done: Callable[[str], bool] | None = None,
    fail_fast: bool = False,
    progress: bool = True,
    record_dir: str | Path | Records | None = None,
    redo: bool = False,
    workers: int = 1,
    factory: tuple[str, Sequence[str] | Mapping[str, Any]] | None = None,
    cost: Callable[[str], float] | None = None,
    ray: Mapping[str, Any] | None = None,
) -> RunReport:
    """Run ``work(key)`` for every key not already done; collect failures and skipped items.

    Args:
        stage: stage name, for logs and the report.
        keys: work-unit keys, in a deterministic order.
        work: does one unit and writes its outputs atomically; raises on failure; calls
            ``skip_item`` for items it leaves out.
        is_done: True when the unit's outputs already exist (resume); None: never.
        fail_fast: re-raise the first failure (for debugging) instead of recording it.
        record_dir: the stage's output folder, or its ``Records`` (with the code digest
            and the roots of relative paths): skipped items persist under ``.skipped/``
            there (resumed units report them again) and each finished unit's record under
            ``.done/`` (a unit whose inputs, outputs or code changed is redone). None: kept
            in memory only, and ``is_done`` alone decides.
        redo: redo every unit, done or not (``engine.redo``).
        workers: with ``factory``, run the pending units in that many spawned processes
            (``pipeline.engine.pool``); the report is the same as a serial run's.
        factory: ``("module:function", overrides)``: each worker composes the config from
            ``overrides`` and calls ``function(cfg)`` to get its ``work`` (a plain mapping
            instead of overrides: ``function(mapping)``; ``pool.factory_work``).
        cost: an estimate of each unit's run time (any unit: a file size, a count); with
            workers or Ray actors, the pending units are handed out longest first (LPT), so
            that a long unit does not start last and leave the other workers idle. Outputs and
            the report do not depend on it.
        ray: with ``factory``, ``cfg.engine.ray`` (``engine=ray``, passed by
            ``unit_options``): the pending units run on a Ray actor pool
            (``pipeline.engine.ray_pool``) instead, each actor building its ``work`` from the
            factory; ``workers`` does not apply.
    """
    keys = list(keys)
    records = Records.of(record_dir)

    def resumable(key: str) -> bool:  # finished, by this code, from the inputs there now
        return (not redo and is_done is not None and is_done(key)
                and (records is None or records.check(stage, key)))

    if factory is not None and (ray is not None or workers > 1):
        pending = [k for k in keys if not resumable(k)]
        if cost is not None:  # longest first; ties keep key order (sorted is stable)
            pending = sorted(pending, key=lambda k: -float(cost(k)))

        def load_skips(k: str) -> list[SkippedItem]:
            return _load_skips(_record_path(record_dir, k), k)

        if ray is not None:
            if pending:
                from pipeline.engine.ray_pool import run_units_ray

                return run_units_ray(stage, keys, pending, factory, ray, fail_fast=fail_fast,
                                     progress=progress, record_dir=record_dir,
                                     load_skips=load_skips)
        elif len(pending) > 1:
            from pipeline.engine.pool import run_units_pool

            return run_units_pool(stage, keys, pending, factory, workers, fail_fast=fail_fast,
                                  progress=progress, record_dir=record_dir, work=work,
                                  load_skips=load_skips)
    report = RunReport(stage=stage)
    t0 = time.perf_counter()
    bar = Progress(stage, len(keys), enabled=progress)
    for key in keys:
        rec = _record_path(record_dir, key)
        done_rec = records.path(key) if records is not None else None
        if resumable(key):
            report.resumed.append(key)
            report.skipped += _load_skips(rec, key)
            bar.update(key)
            continue
        if rec is not None and rec.exists():
            rec.unlink()  # left by a run killed inside this unit: the unit is redone
        if done_rec is not None and done_rec.exists():
            done_rec.unlink()  # the unit is redone: done again only once it finishes
        ctx = _UnitContext(stage, key, [], rec, records)
        token = _CURRENT.set(ctx)
        try:
            with recording() as inputs, recording_outputs() as outputs:
                ctx.inputs, ctx.outputs = inputs, outputs
                value = work(key)
            if records is not None:
                records.write(key, inputs, outputs, complete=True)
        except (KeyboardInterrupt, SetupError):
            raise  # a stage that cannot run at all stops at its first unit, said once
        except Exception as e:  # one bad unit must not kill the run
            if fail_fast:
                try:  # the stage's main re-raises it as it is (a traceback to debug)
                    e._pipeline_fail_fast = True
                except AttributeError:
                    pass
                raise
            msg = str(e) or repr(e)
            log.error("%s: unit %s failed: %s: %s", stage, key, type(e).__name__, msg)
            log.debug("%s", traceback.format_exc())
            report.failed.append(UnitFailure(key, type(e).__name__, msg))
            if rec is not None and rec.exists():
                rec.unlink()  # the whole unit failed: its items are not counted twice
            if done_rec is not None and done_rec.exists():
                done_rec.unlink()  # committed, but the unit did not finish
        else:
            report.done.append(key)
            report.skipped += ctx.items
            if value is not None:
                report.returned[key] = value
        finally:
            _CURRENT.reset(token)
            bar.update(key)
    bar.close()
    report.finish(len(keys), t0)
    if report.skipped:
        log.warning("%s: %d items skipped inside finished units (see the stage report)",
                    stage, len(report.skipped))
    return report
