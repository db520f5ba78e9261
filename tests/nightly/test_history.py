"""history.parquet: rows per run x dataset x method x metric, atomic appends from concurrent
runs; the experiment files give a DAG."""

import multiprocessing as mp

import pytest

from pipeline.nightly.experiment import ExperimentError, dag_vars, load_experiment
from pipeline.nightly.history import METRICS, append_rows, read_history, rows_of_run


def _manifest(run_id):
    return {"run_id": run_id, "started_utc": run_id[:16], "status": "complete",
            "code": {"commit": "abc", "dirty": False},
            "experiment": {"name": "ci", "overrides": []}}


def _metrics(ap):
    return {("synth_hopev2", "gfreedet-classical"): {
        "segmentor": "classical", "source": "static", "descriptor": "classical", "AP": ap,
        "AP50": ap, "AP75": ap, "AR100": ap, "s_per_image": 0.5, "failures": 0}}


def test_rows_and_append(tmp_path):
    p = tmp_path / "history.parquet"
    assert append_rows(p, rows_of_run(_manifest("r1"), _metrics(0.4))) == len(METRICS)
    assert append_rows(p, rows_of_run(_manifest("r2"), _metrics(0.3))) == 2 * len(METRICS)
    h = read_history(p)
    assert set(h["run_id"]) == {"r1", "r2"}
    ap = h[(h["metric"] == "AP")].set_index("run_id")["value"]
    assert ap["r1"] == pytest.approx(0.4) and ap["r2"] == pytest.approx(0.3)


def _append_many(path, tag, n):
    for i in range(n):
        append_rows(path, rows_of_run(_manifest(f"{tag}-{i:03d}"), _metrics(0.1)))


def test_concurrent_appends_all_land(tmp_path):
    p = tmp_path / "history.parquet"
    ctx = mp.get_context("fork")
    procs = [ctx.Process(target=_append_many, args=(p, t, 15)) for t in ("a", "b")]
    for q in procs:
        q.start()
    for q in procs:
        q.join(60)
        assert q.exitcode == 0
    h = read_history(p)
    assert len(h) == 2 * 15 * len(METRICS)
    assert h["run_id"].nunique() == 30
    assert not list(tmp_path.glob(".history.*"))  # no temporary file left behind


def test_a_damaged_history_is_named(tmp_path):
    p = tmp_path / "history.parquet"
    p.write_bytes(b"not parquet")
    with pytest.raises(Exception, match="history.parquet: not a readable parquet file"):
        read_history(p)


def test_demo_experiment_is_todays_matrix():
    v = dag_vars(load_experiment("demo"))
    assert list(v["data"]) == ["synth_hopev2", "synth_handal", "synth_hot3d"]
    assert list(v["propose"])[:2] == ["synth_hopev2-classical", "synth_hopev2-oracle"]
    assert "synth_hot3d-oracle-source1" in v["score"]
    assert all(u["args"] == "" for st in ("data", "propose", "match", "score")
               for u in v[st].values())
    assert v["leaderboard_deps"][:3] == ["outputs/synth_hopev2/scores",
                                         "outputs/synth_handal/scores",
                                         "outputs/synth_hot3d/scores"]


def test_engine_ray_reaches_the_per_unit_stages_only():
    v = dag_vars(load_experiment("demo", ["engine=ray"]))
    per_unit = ("onboard_masks_units", "fit_gaussians", "render_static_templates",
                "render_cad_templates", "describe", "propose", "match")
    for st in per_unit:
        assert v[st] and all(" engine=ray" in u["args"] for u in v[st].values()), st
    assert all("engine" not in u["args"] for st in ("data", "score") for u in v[st].values())
    assert dag_vars(load_experiment("demo")) == dag_vars(load_experiment("demo",
                                                                         ["engine=local"]))
    with pytest.raises(ExperimentError, match="engine 'spark' has no conf/engine/spark.yaml"):
        load_experiment("demo", ["engine=spark"])


def test_overrides_and_bad_experiments():
    exp = load_experiment("demo", ["segmentor_overrides.classical=[segmentor.max_proposals=5]"])
    v = dag_vars(exp)
    assert v["propose"]["synth_hopev2-classical"]["args"] == " segmentor.max_proposals=5"
    assert v["propose"]["synth_hopev2-oracle"]["args"] == ""
    with pytest.raises(ExperimentError, match="no experiment .*nope.yaml"):
        load_experiment("nope")
    with pytest.raises(ExperimentError, match="segmentor 'nosuch' has no conf/segmentor"):
        load_experiment("demo", ["segmentors=[nosuch]"])
    with pytest.raises(ExperimentError, match="unknown keys"):
        load_experiment("demo", ["bogus=1"])
    # stages at once: the demo's 2 (a CPU machine's two cores), one on the GPU (clean timings)
    assert dag_vars(load_experiment("demo"))["jobs"] == 2
    assert dag_vars(load_experiment("bop_h3"))["jobs"] == 1
    with pytest.raises(ExperimentError, match="jobs must be >= 1"):
        load_experiment("demo", ["jobs=0"])
    bop = dag_vars(load_experiment("bop_h3"))
    assert bop["data"] == {} and set(bop["dataset_index"]) == {"hot3d", "hopev2", "handal"}
    m = bop["match"]["hot3d-sam-source0"]
    assert m["split"] == "train" and "device=cuda" in m["args"]
