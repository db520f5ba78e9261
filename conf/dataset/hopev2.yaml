# Real HOPEv2 (BOP-H3): 28 toy groceries, 1920x1080 RGB, pinhole. Unpack under
# $BOP_ROOT/hopev2/ (README "Real BOP data"). `test/` (scenes 1-47) ships no GT: the results
# file is the product (`score` says so and skips). Local scoring on `val/` (scenes 1-10, with
# GT, no targets file): dataset.split=val dataset.targets_file=null.
name: hopev2
bop_name: ${.name}                # results / submission file names (no '_' or '-': the BOP toolkit's)
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/hopev2
split: test
split_folders: null
modalities: null
image_ext: null                   # png or jpg, whichever the download holds
color: rgb
camera_model: pinhole
targets_file: test_targets_bop24.json
models_dir: models
onboarding_split: onboarding_static
onboarding_modalities: null
max_image_pixels: 50000000   # an image (or mask) with more pixels is refused from its header, before decoding
