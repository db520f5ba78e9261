"""The DAG's code deps come from the stages' import closures (``pipeline.engine.code``).

- Every project module a stage's entry point loads (imported in a fresh interpreter, with the
  back-end classes of the groups it builds) is in the closure its code digest covers; a
  failure names the stage and the module.
- ``dvc status`` after a change to ``pipeline/bop/camera.py``, ``pipeline/models/crops.py``
  or ``pipeline/engine/batching.py`` (then ``python -m pipeline.nightly.experiment demo``, as
  ``make demo`` runs it) lists every stage of the demo DAG that imports the module, and the
  ones the issue names; a docstring and comment edit lists none. The edits are made in a copy
  of the code (``pipeline/``, ``stages/``, ``conf/``, ``dvc.yaml``).
- The experiment's digest of a stage is the one the stage computes when it runs.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.engine.code import Analyser, group_targets, module_file, stage_builds, stage_code
from pipeline.nightly.experiment import STAGE_MODULES, group_choices, load_experiment

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted(set(STAGE_MODULES.values()))


def _targets(module: str, choices: dict[str, str]) -> list[str]:
    return sorted({t for g in stage_builds(module) for t in group_targets(g, choices[g])})


@pytest.mark.parametrize("module", MODULES)
@pytest.mark.slow  # a python subprocess per stage
def test_a_stage_imports_only_modules_its_code_covers(module):
    exp = load_experiment("demo")
    names = _targets(module, group_choices(exp, {"seg": exp["segmentors"][0]}))
    covered = set(Analyser().closure([module, *(t.rpartition(".")[0] for t in names)]))
    prog = ("import importlib, json, sys\n"
            f"importlib.import_module({module!r})\n"
            f"from hydra.utils import get_class\n"
            f"for t in {names!r}: get_class(t)\n"
            "print(json.dumps(sorted(m for m in sys.modules "
            "if m.split('.')[0] in ('pipeline', 'stages'))))\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-c", prog], cwd=ROOT, env=env, check=True,
                         capture_output=True, text=True, timeout=120).stdout
    loaded = {m for m in json.loads(out.splitlines()[-1]) if module_file(m) is not None}
    missing = sorted(loaded - covered)
    assert not missing, (f"stage {module} imports {', '.join(missing)}, which its code deps "
                         "(pipeline.engine.code closure) do not cover")


def test_closure_follows_lazy_relative_and_package_imports():
    """The walker follows relative imports, ``from pkg import module`` and a package's PEP 562
    ``import_module(f"pkg.{name}")`` exports."""
    c = set(Analyser().closure(["stages.match"]))
    assert {"pipeline.matching.scoring", "pipeline.matching.detect", "pipeline.models.crops",
            "pipeline.bop.camera", "pipeline.engine.batching"} <= c
    assert "pipeline.gaussians.fit" not in c


def test_runtime_and_experiment_digests_agree():
    """What a stage computes when it runs (``StageRun.code``: the composed config's
    ``_target_``s) is what experiment.yaml gave DVC."""
    from pipeline.config import load_config
    from pipeline.engine.code import targets
    from pipeline.nightly.experiment import dag_vars

    exp = load_experiment("demo")
    vars_ = dag_vars(exp)
    cases = [("propose", "stages.propose", ["segmentor=oracle"], "synth_hopev2-oracle"),
             ("propose", "stages.propose", [], "synth_hopev2-classical"),
             ("match", "stages.match", [], "synth_hopev2-classical-source0"),
             ("fit_gaussians", "stages.fit_gaussians", ["fit=demo"], "synth_hopev2")]
    for group, module, args, key in cases:
        cfg = load_config(args)
        names = sorted(set().union(*(targets(cfg[g]) for g in stage_builds(module))))
        assert stage_code(module, names).digest == vars_[group][key]["code"], (group, key)


def _copy(tmp: Path) -> Path:
    for d in ("pipeline", "stages", "conf"):
        shutil.copytree(ROOT / d, tmp / d, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "dvc.yaml", tmp / "dvc.yaml")
    (tmp / ".dvc").mkdir()
    (tmp / ".dvc" / "config").write_text("[core]\n    no_scm = true\n")
    return tmp


def _experiment(repo: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(repo)}
    subprocess.run([sys.executable, "-m", "pipeline.nightly.experiment", "demo"], cwd=repo,
                   env=env, check=True, capture_output=True, timeout=120)
    return yaml.safe_load((repo / "experiment.yaml").read_text())


def _lock(repo: Path, vars_: dict) -> None:
    """A ``dvc.lock`` recording each stage's code param as it is now (what a run leaves)."""
    from dvc.repo import Repo

    stages = {}
    for st in Repo(str(repo)).index.stages:
        group, _, key = st.name.partition("@")
        name = "leaderboard_code" if not key else f"{_GROUP.get(group, group)}.{key}.code"
        value = vars_["leaderboard_code"] if not key else \
            vars_[_GROUP.get(group, group)][key]["code"]
        stages[st.name] = {"cmd": st.cmd, "params": {"experiment.yaml": {name: value}}}
    (repo / "dvc.lock").write_text(yaml.safe_dump({"schema": "2.0", "stages": stages}))


_GROUP = {"onboard_masks": "onboard_masks_units", "describe_templates": "describe"}


def _code_changed(repo: Path) -> set[str]:
    """The stages ``dvc status`` reports with a modified code param."""
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}"}
    p = subprocess.run(["dvc", "status", "--json"], cwd=repo, env=env, capture_output=True,
                       text=True, timeout=300, check=True)
    out = set()
    for stage, changes in json.loads(p.stdout or "{}").items():
        for ch in changes if isinstance(changes, list) else []:
            deps = ch.get("changed deps", {}) if isinstance(ch, dict) else {}
            params = deps.get("experiment.yaml", {})
            if any(k.endswith("code") and v == "modified" for k, v in params.items()):
                out.add(stage)
    return out


def _importers(repo: Path, rel: str, vars_: dict) -> set[str]:
    """The demo DAG's stages whose closure holds ``rel`` (by their module)."""
    from dvc.repo import Repo

    mod = rel.removesuffix(".py").replace("/", ".")
    closures = {m: set(Analyser().closure([m])) for m in MODULES}
    return {st.name for st in Repo(str(repo)).index.stages
            if mod in closures[_module(st.name)]}


def _module(addressing: str) -> str:
    group = addressing.partition("@")[0]
    return STAGE_MODULES[_GROUP.get(group, group)]


@pytest.mark.slow  # dvc status in a repository copy
def test_dvc_status_lists_the_stages_that_import_a_changed_module(tmp_path):
    repo = _copy(tmp_path)
    vars_ = _experiment(repo)
    _lock(repo, vars_)
    assert _code_changed(repo) == set()
    named = {"pipeline/bop/camera.py": ("data@", "render_static_templates@",
                                        "render_cad_templates@"),
             "pipeline/models/crops.py": ("describe_templates@", "propose@", "match@"),
             "pipeline/engine/batching.py": ("propose@", "match@", "describe_templates@")}
    originals = {rel: (repo / rel).read_text() for rel in named}
    for rel, must in named.items():
        (repo / rel).write_text(originals[rel] + "\n_CHANGED_BY_TEST = 1\n")
        _experiment(repo)
        changed = _code_changed(repo)
        expected = _importers(repo, rel, vars_)
        assert changed == expected, (rel, sorted(changed ^ expected))
        for prefix in must:
            assert any(s.startswith(prefix) for s in changed), (rel, prefix, sorted(changed))
        (repo / rel).write_text(originals[rel])
    # a docstring and a comment in each: the same parsed code, nothing listed
    for rel, text in originals.items():
        (repo / rel).write_text(text.replace('"""', '"""Reworded. ', 1) + "\n# note\n")
    _experiment(repo)
    assert _code_changed(repo) == set()
