"""bench/bench_scaleout.py's BOP-H3 night estimate reads the GPU benchmarks' JSON as
bench_inference.py and bench_onboarding.py write it, labels those figures measured, and names
every input it has to assume while a file is missing."""

from __future__ import annotations

import json
from pathlib import Path

from tests.bench_script import load_script


def _bench(results: Path):
    mod = load_script("bench/bench_scaleout.py")
    mod.RESULTS = results
    return mod


def _row(part: str, model: str, ms: float | None, note: str = "") -> dict:
    return {"part": part, "model": model, "device": "cuda", "ms_per_image": ms, "gflop": None,
            "floor_ms": None, "x_floor": None, "note": note}


def test_estimate_without_gpu_results_names_what_it_assumes(tmp_path, monkeypatch):
    monkeypatch.delenv("BOP_ROOT", raising=False)
    e = _bench(tmp_path).estimate(0.001)
    assert e["measured_inputs"] == [] and len(e["missing"]) == 2
    assert all(r["source"].startswith("ASSUMED") for r in e["rows"])
    assert e["test_images"] == {"hot3d": 3832, "hopev2": 457, "handal": 6643}
    assert e["test_images_source"]["hot3d"].startswith("ASSUMED hot3d_test_images")
    t = e["total_h"]
    assert t[1] > t[4] > t[8] > 0 and t[1] / t[8] < 8  # per-stage actor starts do not scale


def test_estimate_reads_the_gpu_benchmarks_json(tmp_path, monkeypatch):
    monkeypatch.delenv("BOP_ROOT", raising=False)
    (tmp_path / "bench_inference.json").write_text(json.dumps({
        "device": "cuda", "gpu": "NVIDIA H100 80GB HBM3", "rows": [
            _row("proposals", "SAM ViT-H AMG 32x32 @640w", 250.0, "random weights"),
            _row("proposals", "FastSAM propose (graph + decode + to CPU)", 9.0,
                 "test graph: decoding cost only, runtime torch"),  # not FastSAM-x: left out
            _row("descriptor", "dinov2_vitl14 x150 (bf16)", 70.0),
            _row("matching", "28 obj x 162 tmpl, D=1024", 4.0),
            _row("descriptor", "dinov2_vitb14 x150 (bf16)", None)]}))
    (tmp_path / "onboarding_hopev2.json").write_text(json.dumps({
        "dataset": "hopev2", "device": "NVIDIA H100 80GB HBM3", "rows": [{}, {}],
        "mean": {"total_s": 42.0}}))
    (tmp_path / "onboarding_demo_synth_hopev2.json").write_text(json.dumps({
        "device": "cpu", "mean": {"total_s": 900.0}}))  # the CPU demo: not a GPU figure
    e = _bench(tmp_path).estimate(0.001)
    assert e["measured_inputs"] == ["describe_150_crops_s", "matching_s_per_image",
                                    "onboarding_s_per_object", "sam_proposals_s"]
    rows = {r["stage"]: r for r in e["rows"]}
    assert rows["propose sam"]["s_per_unit"] == 0.25
    assert rows["propose sam"]["source"].startswith("measured, bench_inference.json")
    assert rows["fit_gaussians + static templates"]["s_per_unit"] == 42.0
    assert rows["propose fastsam"]["source"].startswith("ASSUMED fastsam_s_per_image")
    assert rows["match sam (2 sources: crops + DINOv2 + matching)"]["s_per_unit"] == 0.074
    assert e["missing"] == ["bench_inference.json: no FastSAM propose row on FastSAM-x (run "
                            "with --fastsam-graph or --fastsam-onnx)"]
