"""dag: dvc repro with a [k/N] line per stage, an ETA, and where the time went."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from pipeline.engine import dag
from pipeline.utils.reaper import alive
from tests.packages import need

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
    need("dvc", "dvc is not installed in this environment", import_it=False)
    monkeypatch.setenv("PATH", f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    # a new DVC repo has usage analytics on: every dvc command would spawn a daemon that tries
    # to send a report and leaves its file in the temp folder (64 a run of this module); off,
    # as the project's own .dvc/config has it
    monkeypatch.setenv("DVC_NO_ANALYTICS", "1")
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    subprocess.run(["dvc", "init", "-q"], cwd=tmp_path, check=True)
    subprocess.run(["dvc", "config", "core.analytics", "false"], cwd=tmp_path, check=True)
    (tmp_path / "dvc.yaml").write_text(DVC_YAML.format(py=sys.executable))
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.slow  # dvc repro of a DAG
def test_progress_eta_and_timings(repo, capsys):
    assert dag.main([]) == 0
    out = capsys.readouterr().out
    assert "dag: 2 stages in the DAG" in out
    assert "[1/2] first" in out and "[2/2] second" in out
    assert "Where the time went" in out and "total (dvc repro)" in out
    t = json.loads((repo / "outputs" / "dag_timings.json").read_text())
    assert set(t["stages"]) == {"first", "second"} and t["exit_status"] == 0
    # nothing changed: both stages are skipped, the timings of the run that ran them are kept
    assert dag.main([]) == 0
    assert json.loads((repo / "outputs" / "dag_timings.json").read_text())["stages"] == \
        t["stages"]


def test_timing_table_groups_matrix_stages():
    text = dag.timing_table({"match@a": 30.0, "match@b": 30.0, "data@a": 20.0}, 80.0)
    lines = text.splitlines()
    assert lines[1].split()[:3] == ["match", "2", "1:00"] and "75%" in lines[1]
    assert lines[2].split()[:3] == ["data", "1", "0:20"]


# two branches that can only both finish when they run at the same time: each waits for the
# other's start marker (a serial run fails at the first, which waits in vain)
PARALLEL_YAML = """
stages:
  left:
    cmd: {py} wait.py l.start r.start l.txt {timeout}
    outs: [l.txt]
  right:
    cmd: {py} wait.py r.start l.start r.txt {timeout}
    outs: [r.txt]
  join:
    cmd: {py} -c "open('j.txt', 'w').write(open('l.txt').read() + open('r.txt').read())"
    deps: [l.txt, r.txt]
    outs: [j.txt]
  broken:
    cmd: {py} -c "import sys; sys.exit(3)"
    deps: [l.txt, r.txt]
    outs: [never.txt]
  after_broken:
    cmd: {py} -c "open('n2.txt', 'w').write('x')"
    deps: [never.txt]
    outs: [n2.txt]
"""
WAIT = """import pathlib, sys, time
mine, other, out, timeout = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
pathlib.Path(mine).touch()
t = time.time()
while not pathlib.Path(other).exists():
    if time.time() - t > timeout:
        sys.exit(1)
    time.sleep(0.05)
pathlib.Path(out).write_text(mine)
"""


def _parallel_dag(repo: Path, timeout: float) -> None:
    (repo / "wait.py").write_text(WAIT)
    (repo / "dvc.yaml").write_text(PARALLEL_YAML.format(py=sys.executable, timeout=timeout))


def _status(repo: Path) -> set[str]:
    r = subprocess.run(["dvc", "status", "--json"], cwd=repo, capture_output=True, text=True,
                       check=True)
    return set(json.loads(r.stdout or "{}"))


@pytest.mark.slow  # dvc repro of a DAG
def test_parallel_runs_independent_stages_at_once(repo, capsys):
    _parallel_dag(repo, timeout=60)
    assert dag.main(["--jobs", "2", "join"]) == 0
    out = capsys.readouterr().out
    assert "3 stages in the DAG, up to 2 at once" in out
    assert (repo / "j.txt").read_text() == "l.startr.start"
    assert "left | Running stage 'left'" in out  # each line names its stage
    # recorded in dvc.lock as a serial run records them: nothing of the target left to do
    assert _status(repo) == {"broken", "after_broken"}
    t = json.loads((repo / "outputs" / "dag_timings.json").read_text())
    assert set(t["stages"]) == {"left", "right", "join"} and t["jobs"] == 2
    assert "total (up to 2 at once)" in out
    # unchanged: dvc status says so and no stage starts
    assert dag.main(["--jobs", "2", "join"]) == 0
    out = capsys.readouterr().out
    assert "Stage 'join' didn't change, skipping" in out and "[1/3]" not in out


@pytest.mark.slow  # dvc repro of a DAG
def test_serial_run_of_waiting_branches_fails(repo, capsys):
    """What makes the check above able to fail: one stage at a time, the first branch waits
    in vain."""
    _parallel_dag(repo, timeout=1)
    assert dag.main(["--jobs", "1", "join"]) != 0
    assert not (repo / "j.txt").exists()


@pytest.mark.slow  # dvc repro of a DAG
def test_parallel_failure_stops_new_starts(repo, capsys):
    """``broken`` and ``join`` become ready together (both need both branches) and start
    together; ``broken`` fails, ``join`` finishes and is recorded, ``after_broken`` never
    starts. (With ``broken`` needing ``l.txt`` alone it could start and fail while ``right``
    still ran, and ``join`` then never started: a race, lost once DVC stopped spawning its
    analytics daemon a command.)"""
    _parallel_dag(repo, timeout=60)
    rc = dag.main(["-j", "2"])
    out = capsys.readouterr().out
    assert rc != 0
    assert "dag: stage broken failed" in out
    assert not (repo / "n2.txt").exists() and "after_broken  elapsed" not in out
    # the stages that finished are recorded: only the broken one and its downstream are left
    assert _status(repo) == {"broken", "after_broken"}


def test_parallel_unknown_target(repo, capsys):
    _parallel_dag(repo, timeout=60)
    assert dag.main(["-j", "2", "nosuch"]) == 1
    assert "no stage or stage group 'nosuch' in dvc.yaml" in capsys.readouterr().out


def test_a_missing_vars_file_is_named(tmp_path, monkeypatch, capsys):
    """Without the experiment.yaml that dvc.yaml's vars name, the DAG says how to write it."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dvc.yaml").write_text("vars:\n  - experiment.yaml\nstages: {}\n")
    assert dag.main([]) == 2
    err = capsys.readouterr().err
    assert "no experiment.yaml" in err and "python -m pipeline.nightly.experiment" in err


def test_jobs_default_from_experiment_yaml(tmp_path):
    p = tmp_path / "experiment.yaml"
    assert dag.experiment_jobs(p) == 1
    p.write_text("jobs: 2\n")
    assert dag.experiment_jobs(p) == 2
    p.write_text("jobs: [\n")
    assert dag.experiment_jobs(p) == 1


def test_stage_threads_share_the_machine(monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "4")
    assert dag.stage_threads(2) == dict.fromkeys(dag.THREAD_VARS, "2")
    assert dag.stage_threads(8)["OMP_NUM_THREADS"] == "1"
    monkeypatch.delenv("OMP_NUM_THREADS")
    assert dag.stage_threads(1)["OMP_NUM_THREADS"] == str(os.cpu_count() or 1)


# a stage that says its pid and then runs for minutes: what a SIGKILL of the run must not leave
LONG_YAML = """
stages:
  long:
    cmd: {py} -c "import os, time; open('stage.pid', 'w').write(str(os.getpid())); time.sleep(300)"
    outs: [never.txt]
"""


@pytest.mark.parametrize("jobs", ["1", "2"])
@pytest.mark.slow  # dvc repro of a DAG, killed
def test_sigkill_of_the_run_ends_dvc_and_its_stage(repo, jobs):
    import signal
    import time

    (repo / "dvc.yaml").write_text(LONG_YAML.format(py=sys.executable))
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    p = subprocess.Popen([sys.executable, "-m", "pipeline.engine.dag", "--jobs", jobs],
                         cwd=repo, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    pid_file = repo / "stage.pid"
    t0 = time.monotonic()
    while not (pid_file.is_file() and pid_file.read_text()) and time.monotonic() - t0 < 120:
        time.sleep(0.2)
    assert pid_file.is_file(), "the stage did not start"
    stage = int(pid_file.read_text())
    p.send_signal(signal.SIGKILL)
    p.wait()
    t0 = time.monotonic()
    while alive(stage) and time.monotonic() - t0 < 40:
        time.sleep(0.2)
    try:
        assert not alive(stage), "the stage dvc ran outlived the killed run"
    finally:
        if alive(stage):
            os.kill(stage, signal.SIGKILL)
    # DVC's lock is free again: the next run starts (and is stopped here)
    (repo / "dvc.yaml").write_text(DVC_YAML.format(py=sys.executable))
    r = subprocess.run([sys.executable, "-m", "pipeline.engine.dag", "--jobs", jobs],
                       cwd=repo, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]


FLAKY_YAML = """
stages:
  units:
    cmd: {py} units.py
    outs: [u]
  down:
    cmd: {py} -c "open('d.txt', 'w').write(open('u/data.txt').read())"
    deps: [u]
    outs: [d.txt]
"""
# a stage of units, one of which fails while fail.flag exists (a flaky input DVC does not see)
FLAKY = """
import json, os, pathlib
o = pathlib.Path("u")
o.mkdir(exist_ok=True)
bad = os.path.exists("fail.flag")
(o / "data.txt").write_text("some units" if bad else "every unit")
(o / "report.json").write_text(json.dumps({"n_done": 2 - bad, "n_failed": int(bad)}))
"""


@pytest.mark.parametrize("jobs", [1, 2])
@pytest.mark.slow  # dvc repro of a DAG, twice
def test_a_stage_that_failed_units_runs_again(repo, capsys, jobs):
    """DVC records a stage that failed some units as up to date (its inputs did not change);
    the next run starts it again, and what it then makes reruns downstream."""
    (repo / "dvc.yaml").write_text(FLAKY_YAML.format(py=sys.executable))
    (repo / "units.py").write_text(FLAKY)
    (repo / "fail.flag").write_text("")
    assert dag.main(["--jobs", str(jobs)]) == 0
    assert (repo / "d.txt").read_text() == "some units"
    assert _status(repo) == set()  # dvc: nothing to do
    capsys.readouterr()
    (repo / "fail.flag").unlink()  # the flaky unit would pass now
    assert dag.main(["--jobs", str(jobs)]) == 0
    out = capsys.readouterr().out
    assert "Stage 'units' failed units in its last run: running it again" in out
    assert (repo / "d.txt").read_text() == "every unit"
    assert _status(repo) == set()
    assert dag.main(["--jobs", str(jobs)]) == 0  # no failures left: nothing runs
    out = capsys.readouterr().out
    assert "running it again" not in out and "Running stage" not in out


def paint_over(path: Path, data: bytes) -> None:
    """Rewrite ``path`` in place with ``data`` (its size) and put its mtime back: what
    ``cp -p`` over an existing file leaves (the same inode, size and mtime; a new ctime)."""
    st = path.stat()
    assert len(data) == st.st_size
    with open(path, "r+b") as f:
        f.write(data)
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


@pytest.mark.slow  # dvc repro of a DAG, then dvc status twice
def test_dvc_sees_a_file_painted_over_with_its_size_and_mtime(repo):
    """DVC's state trusts a file's hash while its inode, mtime and size stay; the DAG runner's
    dvc adds the ctime: a paint is seen, a touch still changes nothing."""
    assert dag.main([]) == 0
    assert dag.changed_stages() == set()
    a = repo / "a.txt"
    ino = a.stat().st_ino
    paint_over(a, b"x")
    assert a.stat().st_ino == ino  # what DVC's own key holds did not move
    assert dag.changed_stages() == {"first", "second"}  # first's out, second's dep
    assert dag.main([]) == 0  # first makes a.txt again ('a'), second is rerun on it
    assert (repo / "b.txt").read_text() == "ab" and dag.changed_stages() == set()
    os.utime(a, ns=(a.stat().st_atime_ns, a.stat().st_mtime_ns + 10**9))  # a touch
    assert dag.changed_stages() == set()


# a stage that says its pid and runs for a while, then one after it: what an interrupt stops
SLOW_YAML = """
stages:
  slow:
    cmd: {py} slow.py
    outs: [slow.txt]
  after:
    cmd: {py} -c "open('after.txt', 'w').write(open('slow.txt').read())"
    deps: [slow.txt]
    outs: [after.txt]
"""
SLOW = """import os, time
open('stage.pid', 'w').write(str(os.getpid()))
time.sleep(20)
open('slow.txt', 'w').write('x')
"""


def _slow_dag(repo: Path) -> None:
    (repo / "slow.py").write_text(SLOW)
    (repo / "dvc.yaml").write_text(SLOW_YAML.format(py=sys.executable))


def _stage_pid(repo: Path, timeout_s: float = 120) -> int:
    import time

    pid_file = repo / "stage.pid"
    t0 = time.monotonic()
    while not (pid_file.is_file() and pid_file.read_text()) and time.monotonic() - t0 < timeout_s:
        time.sleep(0.1)
    assert pid_file.is_file(), "the stage did not start"
    return int(pid_file.read_text())


@pytest.mark.parametrize("jobs", ["1", "2"])
@pytest.mark.slow  # dvc repro of a DAG, stopped
def test_sigterm_stops_the_dag_started_in_the_background(repo, jobs):
    """A background job of a non-interactive shell ignores SIGINT, and so did dvc and its stage
    (ignored signals are inherited): the DAG ran to its end after a SIGTERM that the run
    recorded as an interrupt. Now the stage stops, the next one never starts, exit 130."""
    import signal
    import time

    _slow_dag(repo)
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    p = subprocess.Popen([sys.executable, "-m", "pipeline.engine.dag", "--jobs", jobs],
                         cwd=repo, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    stage = _stage_pid(repo)
    p.send_signal(signal.SIGTERM)
    t0 = time.monotonic()
    try:
        rc = p.wait(120)
    finally:
        p.kill()
    took = time.monotonic() - t0
    try:
        assert not alive(stage), "the stage ran on after the run was stopped"
    finally:
        if alive(stage):
            os.kill(stage, signal.SIGKILL)
    assert rc == 130 and not (repo / "after.txt").exists() and not (repo / "slow.txt").exists()
    assert took < 15, f"stopping took {took:.0f} s"


@pytest.mark.slow  # dvc repro of a DAG, stopped
def test_an_interrupted_run_says_which_stage_it_stopped(repo):
    """What the run record is made of: the stage running at the SIGTERM is ``stopped`` (not
    failed, not run), the one after it never started."""
    import signal
    import threading

    _slow_dag(repo)

    def term_once_started():
        _stage_pid(repo)
        os.kill(os.getpid(), signal.SIGTERM)

    def interrupt(signum, frame):  # what the run installs itself (this one: never the test's end)
        raise KeyboardInterrupt

    before = signal.signal(signal.SIGTERM, interrupt)
    try:
        threading.Thread(target=term_once_started, daemon=True).start()
        res = dag.run_dag([], timings=repo / "timings.json", jobs=1)
        assert signal.getsignal(signal.SIGTERM) is interrupt  # put back after the run
    finally:
        signal.signal(signal.SIGTERM, before)
    assert res.interrupted and res.rc != 0
    assert res.stopped == ["slow"] and res.failed_stage is None
    assert "slow" not in res.times and "after" not in res.times
