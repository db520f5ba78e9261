# SAM-prompted onboarding masks (pipeline/onboarding/sam_prompted.py): a box prompt from the
# weight-free estimate (settings under `prompt`, the grabcut_hull options) + the projected
# object origin as a positive point, per frame, through segment_anything.SamPredictor.
defaults:
  - grabcut_hull@prompt
  - _self_

method: sam
_target_: pipeline.onboarding.sam_prompted.SamPromptedMasks
max_frames: null
checkpoint: ${oc.env:GFREEDET_CKPT_DIR,checkpoints}/sam_vit_h_4b8939.pth
model_type: vit_h       # vit_h | vit_l | vit_b (must match the checkpoint)
box_margin: 0.05        # box prompt enlarged by this fraction of its size on each side
point_prompt: true      # the projected object origin as a positive point prompt
multimask: true         # three candidate masks, keep the one of highest predicted IoU
