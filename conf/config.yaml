# Defaults of every stage. Pick parts with Hydra overrides, e.g.
#   python -m stages.propose dataset=synth_hot3d segmentor=oracle
defaults:
  - dataset: synth_hopev2
  - segmentor: classical
  - descriptor: classical
  - renderer: torch
  - onboard_masks: grabcut_hull
  - mask_check: default   # the GT-free check of the onboarding masks (issue 26)
  - fit: demo
  - templates: default
  - matching: default
  - score: default
  - engine: local
  - paths: default
  - _self_

seed: 0
device: cpu            # cpu | cuda
outputs_root: outputs  # every artifact: outputs/<dataset.name>/...
