# The BOP-H3 reproduction on a CUDA machine: HOT3D, HOPEv2, HANDAL (under $BOP_ROOT) x SAM,
# FastSAM x Gaussian (static onboarding, the paper's settings) and CAD templates, DINOv2 ViT-L.
# Checkpoints from $GFREEDET_CKPT_DIR (docs/CHECKPOINTS.md). Scored on the splits that ship GT
# (the test GT is private: those results go to the BOP server, python -m stages.submission).
name: bop_h3
description: HOT3D, HOPEv2, HANDAL x SAM, FastSAM x static, CAD templates, DINOv2 ViT-L, CUDA
device: cuda
datasets: [hot3d, hopev2, handal]
splits: {hot3d: train, hopev2: val, handal: val}
dataset_overrides: []
segmentors: [sam, fastsam]
sources: [static, cad]
descriptor: dinov2_vitl14
onboard_masks: sam
fit: default                # the paper's fit settings (conf/fit/default.yaml)
renderer: gsplat
templates: default          # 162 views at 224 px (DINOv2's crop)
workers: 1                  # one process a stage on the GPU
jobs: 1                     # one stage at a time: the measured s / image are the stage's alone
engine: local               # ray: the per-unit stages across a Ray cluster's GPUs (README)
segmentor_overrides: {}
stage_overrides: {}
checkpoints_sha256: true
regression: {margin_ap: 0.01, time_ratio: 1.5, n_boot: 1000, level: 0.95, seed: 0}
