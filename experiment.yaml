# Written by python -m pipeline.nightly.experiment from conf/experiment/demo.yaml.
# dvc.yaml reads its vars from here: edit the experiment, not this file.
experiment: demo
descriptor: classical
onboard_masks: grabcut_hull
renderer: torch
templates: demo
jobs: 2
data:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    base: synth_hopev2
    code: 9322c53486ac69096206953bf60c35a9131e1d8e6a4b93354e800154c468413a
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: 9322c53486ac69096206953bf60c35a9131e1d8e6a4b93354e800154c468413a
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: 9322c53486ac69096206953bf60c35a9131e1d8e6a4b93354e800154c468413a
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: ecaa37fe2099b5ac6ab2ace533ab06aa0b21eb0ffecd4c4e20ca09e2d42e00cf
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: ecaa37fe2099b5ac6ab2ace533ab06aa0b21eb0ffecd4c4e20ca09e2d42e00cf
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: ecaa37fe2099b5ac6ab2ace533ab06aa0b21eb0ffecd4c4e20ca09e2d42e00cf
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: dd97d068c82978a2b0e3979b2701621aeb8b78e3f7d884f3b4e488c1edf5de1a
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: dd97d068c82978a2b0e3979b2701621aeb8b78e3f7d884f3b4e488c1edf5de1a
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: dd97d068c82978a2b0e3979b2701621aeb8b78e3f7d884f3b4e488c1edf5de1a
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 325cb5667ae29bbfafe9312599fbf707123cd4eaffa17a95db4cbadf02557807
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 325cb5667ae29bbfafe9312599fbf707123cd4eaffa17a95db4cbadf02557807
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 325cb5667ae29bbfafe9312599fbf707123cd4eaffa17a95db4cbadf02557807
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 325cb5667ae29bbfafe9312599fbf707123cd4eaffa17a95db4cbadf02557807
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 325cb5667ae29bbfafe9312599fbf707123cd4eaffa17a95db4cbadf02557807
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 325cb5667ae29bbfafe9312599fbf707123cd4eaffa17a95db4cbadf02557807
fit: demo
describe:
  synth_hopev2-source0:
    ds: synth_hopev2
    source: &id001
      name: static
      index: 0
      method: gfreedet
      run: ''
      args: ''
    args: ''
    code: 6e647682515d8996de739e5ba6985a6ca49c75f51705a72f479974254daa3b26
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 6e647682515d8996de739e5ba6985a6ca49c75f51705a72f479974254daa3b26
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 6e647682515d8996de739e5ba6985a6ca49c75f51705a72f479974254daa3b26
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 6e647682515d8996de739e5ba6985a6ca49c75f51705a72f479974254daa3b26
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 6e647682515d8996de739e5ba6985a6ca49c75f51705a72f479974254daa3b26
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 6e647682515d8996de739e5ba6985a6ca49c75f51705a72f479974254daa3b26
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 1ddd6155930642e1ea34a0399aff0b071fe6d462030df18048e03dcd6287f516
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 7a75819764648a6f22baa190e2a546ed435e79a1972fd183b3de92d3b9658fa9
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 1ddd6155930642e1ea34a0399aff0b071fe6d462030df18048e03dcd6287f516
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 7a75819764648a6f22baa190e2a546ed435e79a1972fd183b3de92d3b9658fa9
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 1ddd6155930642e1ea34a0399aff0b071fe6d462030df18048e03dcd6287f516
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 7a75819764648a6f22baa190e2a546ed435e79a1972fd183b3de92d3b9658fa9
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: ccaa511a0a1b8bbd0b99b7db1a441b45066cd40f7644cc5b79ebe8724b63f46a
score:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    fit:
    - outputs/synth_hopev2/gaussians/report.json
    - outputs/synth_hopev2/gaussians/metrics.json
    - outputs/synth_hopev2/onboarding_masks/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    fit:
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    fit:
    - outputs/synth_hopev2/gaussians/report.json
    - outputs/synth_hopev2/gaussians/metrics.json
    - outputs/synth_hopev2/onboarding_masks/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    fit:
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    fit:
    - outputs/synth_handal/gaussians/report.json
    - outputs/synth_handal/gaussians/metrics.json
    - outputs/synth_handal/onboarding_masks/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    fit:
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    fit:
    - outputs/synth_handal/gaussians/report.json
    - outputs/synth_handal/gaussians/metrics.json
    - outputs/synth_handal/onboarding_masks/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    fit:
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    fit:
    - outputs/synth_hot3d/gaussians/report.json
    - outputs/synth_hot3d/gaussians/metrics.json
    - outputs/synth_hot3d/onboarding_masks/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    fit:
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    fit:
    - outputs/synth_hot3d/gaussians/report.json
    - outputs/synth_hot3d/gaussians/metrics.json
    - outputs/synth_hot3d/onboarding_masks/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    fit:
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    args: ''
    code: d630b3faf85793ed290baf33b2f9f99e3ca78eed6cd17d398aa2d9a6fd789056
leaderboard_deps:
- outputs/synth_hopev2/scores
- outputs/synth_handal/scores
- outputs/synth_hot3d/scores
- outputs/synth_hot3d/scores
- outputs/synth_hot3d/scores
- outputs/synth_hot3d/scores
leaderboard_results:
- outputs/synth_hopev2/results
- outputs/synth_handal/results
- outputs/synth_hot3d/results
- outputs/synth_hot3d/results
- outputs/synth_hot3d/results
- outputs/synth_hot3d/results
leaderboard_masks:
- outputs/synth_hopev2/onboarding_masks/metrics.json
- outputs/synth_handal/onboarding_masks/metrics.json
- outputs/synth_hot3d/onboarding_masks/metrics.json
- outputs/synth_hot3d/onboarding_masks/metrics.json
- outputs/synth_hot3d/onboarding_masks/metrics.json
- outputs/synth_hot3d/onboarding_masks/metrics.json
leaderboard_code: 32b0ebfc75658b00311b3a51226da073facc50430b1df63cecffdee6f2107dd1
