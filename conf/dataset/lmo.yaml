# A classic BOP dataset (BOP19 layout): LM-O, CAD templates only (templates.source=cad), e.g.
#   python -m stages.render_templates dataset=lmo templates.source=cad
# Unpack lmo_base.zip, lmo_models.zip and lmo_test_bop19.zip under $BOP_ROOT (-> lmo/models,
# lmo/test/000002, lmo/test_targets_bop19.json). Test GT is public: `score` scores it.
# Copy this file for another classic dataset: name, root, split, models_dir, targets_file.
name: lmo
bop_name: ${.name}                # results / submission file names (no '_' or '-': the BOP toolkit's)
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/lmo
split: test
split_folders: null
modalities: null
image_ext: null
color: rgb
camera_model: pinhole
targets_file: test_targets_bop19.json
models_dir: models
onboarding_split: onboarding_static   # none: use templates.source=cad
onboarding_modalities: null
