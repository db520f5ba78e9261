# Seconds on a CPU: one tiny synthetic dataset, the weight-free segmenter, both template
# sources. What the tests run (tests/nightly).
name: ci
description: one tiny synthetic dataset, weight-free back-ends, CPU (tests)
device: cpu
datasets: [synth_hopev2_tiny]   # synth_hopev2 at size tiny, under a name of its own: its
splits: {}                      # outputs do not overwrite the demo's synth_hopev2
dataset_overrides: []
segmentors: [classical]
sources: [static, cad]
descriptor: classical
onboard_masks: gt            # the shipped masks: 3 frames per sequence are too few for a visual hull
fit: demo
renderer: torch
segmentor_overrides: {}
stage_overrides:
  fit_gaussians: [fit.iterations=30]
  render_static_templates: [templates.level=0, templates.size=96]
  render_cad_templates: [templates.level=0, templates.size=96]
checkpoints_sha256: true
regression: {margin_ap: 0.01, time_ratio: 3.0, n_boot: 500, level: 0.95, seed: 0}
