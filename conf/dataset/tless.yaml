# A classic BOP dataset (BOP19 layout): T-LESS, CAD templates only (templates.source=cad), e.g.
#   python -m stages.render_templates dataset=tless templates.source=cad
# Unpack tless_base.zip, tless_models.zip and tless_test_primesense_bop19.zip under $BOP_ROOT
# (-> tless/models_cad, tless/test_primesense/000001..000020, tless/test_targets_bop19.json).
# The CAD meshes are in models_cad/ (as the toolkit reads them); the split folder
# test_primesense gives results files named <method>_tless-test-primesense.json.
name: tless
bop_name: ${.name}                # results / submission file names (no '_' or '-': the BOP toolkit's)
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/tless
split: test_primesense
split_folders: null
modalities: null
image_ext: null
color: rgb
camera_model: pinhole
targets_file: test_targets_bop19.json
models_dir: models_cad
onboarding_split: onboarding_static   # none: use templates.source=cad
onboarding_modalities: null
