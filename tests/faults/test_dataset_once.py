"""A stage process opens its dataset once: the runner hands its ``run.dataset`` to a
``make_work`` that takes ``dataset`` (``Stage.make_work``), so the stage's hooks (units,
config, skip) and its work read one ``BopDataset`` and parse the targets once."""

from __future__ import annotations

import sys
import types

from pipeline.bop.dataset import BopDataset
from pipeline.engine import Stage
from tests.faults.conftest import INFER, fresh_copy, overrides


def test_make_work_gets_the_runs_dataset_only_where_it_takes_one(monkeypatch):
    mod = types.ModuleType("fake_factories")
    seen: dict = {}

    def with_dataset(cfg, dataset=None):
        seen["with"] = dataset
        return "work with"

    def without(cfg):
        seen["without"] = cfg
        return "work without"

    mod.with_dataset, mod.without = with_dataset, without
    monkeypatch.setitem(sys.modules, "fake_factories", mod)
    run = types.SimpleNamespace(dataset=object())
    a = Stage("a", reads=lambda r: [], factory="fake_factories:with_dataset")
    b = Stage("b", reads=lambda r: [], factory="fake_factories:without")
    assert a.make_work("cfg", run) == "work with" and seen["with"] is run.dataset
    assert b.make_work("cfg", run) == "work without" and seen["without"] == "cfg"
    assert a.make_work("cfg") == "work with" and seen["with"] is None  # a worker: its own


def test_each_inference_stage_opens_its_dataset_and_parses_its_targets_once(tiny, tmp_path,
                                                                             monkeypatch):
    import importlib

    t = fresh_copy(tiny, tmp_path / "o")
    opened: list[str] = []
    parsed: list[str] = []
    from_config, targets = BopDataset.from_config, BopDataset.targets

    def counting_from_config(ds_cfg):
        opened.append(str(ds_cfg["name"]))
        return from_config(ds_cfg)

    def counting_targets(self, filename="test_targets_bop24.json"):
        parsed.append(str(filename))
        return targets(self, filename)

    monkeypatch.setattr(BopDataset, "from_config", staticmethod(counting_from_config))
    monkeypatch.setattr(BopDataset, "targets", counting_targets)
    for name in ("propose", "match", "score"):
        opened.clear()
        parsed.clear()
        assert importlib.import_module(f"stages.{name}").main(overrides(t["out"], *INFER)) == 0
        assert len(opened) == 1, f"{name} opened its dataset {len(opened)} times"
        if name != "score":  # score reads the GT, not the targets
            assert len(parsed) == 1, f"{name} parsed its targets {len(parsed)} times"
