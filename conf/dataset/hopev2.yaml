# Real HOPEv2 (BOP-H3): 28 toy groceries, 1920x1080 RGB, pinhole. Test GT is private, so the
# local split is `val` (with GT). Download from the BOP site; set BOP_ROOT or dataset.root.
name: hopev2
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/hopev2
split: val
modalities: null
image_ext: png
color: rgb
camera_model: pinhole
targets_file: test_targets_bop24.json   # local val targets: see docs/BOP_FORMAT.md
onboarding_split: onboarding_static
onboarding_modalities: null
max_image_pixels: 50000000   # an image (or mask) with more pixels is refused from its header, before decoding
