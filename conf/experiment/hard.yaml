# The robustness run of the onboarding (issue 26): synth_hard only, the demo's settings. Not in
# the demo DAG (its mask estimation alone takes minutes on 2 cores):
#   make nightly EXPERIMENT=hard
name: hard
description: "the hard onboarding variant synth_hard: desks of the objects' colours, other lighting; weight-free back-ends, CPU"
device: cpu
datasets: [synth_hard]
splits: {}                  # dataset -> split scored (default: the dataset config's, test)
dataset_overrides: []       # Hydra overrides given to every stage, e.g. [dataset.synth.size=tiny]
segmentors: [classical, oracle]
sources: [static, cad]      # template sources: static = Gaussians (gfreedet-*), cad = CNOS
descriptor: classical
onboard_masks: grabcut_hull
fit: demo                   # the Gaussian fit of the static source (conf/fit/demo.yaml)
renderer: torch
templates: demo             # 162 views at 160 px (conf/templates/demo.yaml; the descriptor crops 112)
workers: 1                  # engine workers of onboard_masks, fit_gaussians, render_templates
jobs: 2                     # stages run at once (pipeline.engine.dag), one process each:
                            # no worker start-up, no idle core in a stage's tail or in the small
                            # stages (2 cores: DAG 9:19, 9:37 with 2 workers a stage, 11:34+
                            # serially); the s / image column then includes the other stage's
                            # load (1: one at a time)
segmentor_overrides: {}     # segmenter -> Hydra overrides of its propose stage
stage_overrides: {}         # stage -> Hydra overrides, e.g. {match: [matching.top_k=3]}
checkpoints_sha256: true    # the run record hashes every checkpoint file a stage names
regression:
  margin_ap: 0.01           # an AP drop (fraction, 0.01 = 1 point) must exceed this to be flagged
  time_ratio: 1.5           # s/image flagged when it grows past this ratio
  n_boot: 1000              # bootstrap resamples of the test images
  level: 0.95               # two-sided interval
  seed: 0
