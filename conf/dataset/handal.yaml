# Real HANDAL (BOP-H3): 40 graspable tools and kitchen objects, 1920x1440 JPG RGB, pinhole.
# Unpack under $BOP_ROOT/handal/ (README "Real BOP data"). `test/` (scenes 11-71) ships no
# GT: the results file is the product (`score` says so and skips). Local scoring on `val/`
# (scenes 1-10, with GT, no targets file): dataset.split=val dataset.targets_file=null.
name: handal
bop_name: ${.name}                # results / submission file names (no '_' or '-': the BOP toolkit's)
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/handal
split: test
split_folders: null
modalities: null
image_ext: null                   # jpg as shipped; png accepted
color: rgb
camera_model: pinhole
targets_file: test_targets_bop24.json
models_dir: models
onboarding_split: onboarding_static
onboarding_modalities: null
max_image_pixels: 50000000   # an image (or mask) with more pixels is refused from its header, before decoding
