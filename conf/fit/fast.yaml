# The paper's fit (default.yaml) with its 10,000 view renders batched 8 to a step: 1250 steps of
# 8 views in one rasterizer call (fit.views_per_step), the SH degree raised every 125 steps; the
# rest as default.yaml (one opacity reset at step 1000, densification to the end). Measured on
# one H200 with gsplat (docs/gpu_runs/2026-12-19_h200): object 1 of synth_hopev2 26.57 dB /
# IoU 0.989 in 21.8 s (default.yaml: 26.52 dB / 0.987 in 200.7 s); all six objects 15.1 s an
# object on average. On the CPU a batch costs as much per view as one view a step
# (bench/bench_fit_batch.py): use it on a GPU.
defaults:
  - default
  - _self_

views_per_step: 8
iterations: 1250
sh_increase_every: 125
log_every: 125
