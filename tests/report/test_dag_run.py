"""dag_run: dvc repro with a [k/N] line per stage, an ETA, and where the time went."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from pipeline.report import dag_run

DVC_YAML = """
stages:
  first:
    cmd: {py} -c "import time; time.sleep(0.3); open('a.txt', 'w').write('a')"
    outs: [a.txt]
  second:
    cmd: {py} -c "open('b.txt', 'w').write(open('a.txt').read() + 'b')"
    deps: [a.txt]
    outs: [b.txt]
"""


@pytest.fixture
def repo(tmp_path, monkeypatch):
    if shutil.which("dvc") is None and not (Path(sys.executable).parent / "dvc").exists():
        pytest.skip("dvc is not installed in this environment")
    monkeypatch.setenv("PATH", f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    subprocess.run(["dvc", "init", "-q"], cwd=tmp_path, check=True)
    (tmp_path / "dvc.yaml").write_text(DVC_YAML.format(py=sys.executable))
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_progress_eta_and_timings(repo, capsys):
    assert dag_run.main([]) == 0
    out = capsys.readouterr().out
    assert "dag_run: 2 stages in the DAG" in out
    assert "[1/2] first" in out and "[2/2] second" in out
    assert "Where the time went" in out and "total (dvc repro)" in out
    t = json.loads((repo / "outputs" / "dag_timings.json").read_text())
    assert set(t["stages"]) == {"first", "second"} and t["exit_status"] == 0
    # nothing changed: both stages are skipped, the timings of the run that ran them are kept
    assert dag_run.main([]) == 0
    assert json.loads((repo / "outputs" / "dag_timings.json").read_text())["stages"] == \
        t["stages"]


def test_timing_table_groups_matrix_stages():
    text = dag_run.timing_table({"match@a": 30.0, "match@b": 30.0, "data@a": 20.0}, 80.0)
    lines = text.splitlines()
    assert lines[1].split()[:3] == ["match", "2", "1:00"] and "75%" in lines[1]
    assert lines[2].split()[:3] == ["data", "1", "0:20"]
