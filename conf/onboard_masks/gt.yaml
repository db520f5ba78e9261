# The dataset's shipped onboarding masks (mask_visib/ of onboarding_static, e.g. HOPE); a clear
# error for datasets that ship none. IoU vs GT is then 1 by construction.
method: gt
_target_: pipeline.onboarding.masks.ShippedMasks
max_frames: null
