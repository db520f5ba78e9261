# A classic BOP dataset (BOP19 layout): YCB-V, CAD templates only (templates.source=cad), e.g.
#   python -m stages.render_templates dataset=ycbv templates.source=cad
# Unpack ycbv_base.zip, ycbv_models.zip and ycbv_test_bop19.zip under $BOP_ROOT (-> ycbv/models,
# ycbv/test/000048..000059, ycbv/test_targets_bop19.json). Test GT is public: `score` scores it.
# Copy this file for another classic dataset: name, root, split, models_dir, targets_file.
name: ycbv
bop_name: ${.name}                # results / submission file names (no '_' or '-': the BOP toolkit's)
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/ycbv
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
