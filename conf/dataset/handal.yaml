# Real HANDAL (BOP-H3): 40 graspable tools and kitchen objects, 1920x1440 JPG RGB, pinhole.
# Test GT is private, so the local split is `val` (with GT). Set BOP_ROOT or dataset.root.
name: handal
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/handal
split: val
modalities: null
image_ext: jpg
color: rgb
camera_model: pinhole
targets_file: test_targets_bop24.json
onboarding_split: onboarding_static
onboarding_modalities: null
max_image_pixels: 50000000   # an image (or mask) with more pixels is refused from its header, before decoding
