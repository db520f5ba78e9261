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
    code: bec7f844cf9934ac55812ed77a56a304fd7471d013eb0e20d9150a04db9ff9fe
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: bec7f844cf9934ac55812ed77a56a304fd7471d013eb0e20d9150a04db9ff9fe
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: bec7f844cf9934ac55812ed77a56a304fd7471d013eb0e20d9150a04db9ff9fe
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: efdb59320fe6b8b58628f693a564941c52c5d4d3625e7bb53f925620689ea875
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: efdb59320fe6b8b58628f693a564941c52c5d4d3625e7bb53f925620689ea875
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: efdb59320fe6b8b58628f693a564941c52c5d4d3625e7bb53f925620689ea875
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: af09eb65e49c12cbad0c30d0f2dda6a217bda1ec760d07809294bf80480d97d7
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: af09eb65e49c12cbad0c30d0f2dda6a217bda1ec760d07809294bf80480d97d7
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: af09eb65e49c12cbad0c30d0f2dda6a217bda1ec760d07809294bf80480d97d7
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 49be17a29f82b5dce750009bf3d53321504d01be9eb829607ebb3527852ee029
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 49be17a29f82b5dce750009bf3d53321504d01be9eb829607ebb3527852ee029
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 49be17a29f82b5dce750009bf3d53321504d01be9eb829607ebb3527852ee029
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 49be17a29f82b5dce750009bf3d53321504d01be9eb829607ebb3527852ee029
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 49be17a29f82b5dce750009bf3d53321504d01be9eb829607ebb3527852ee029
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 49be17a29f82b5dce750009bf3d53321504d01be9eb829607ebb3527852ee029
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
    code: 74ff6627a01d5b151f1e0fe23358203f77b3241e7931c4a422f42aac0fa5c16c
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 74ff6627a01d5b151f1e0fe23358203f77b3241e7931c4a422f42aac0fa5c16c
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 74ff6627a01d5b151f1e0fe23358203f77b3241e7931c4a422f42aac0fa5c16c
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 74ff6627a01d5b151f1e0fe23358203f77b3241e7931c4a422f42aac0fa5c16c
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 74ff6627a01d5b151f1e0fe23358203f77b3241e7931c4a422f42aac0fa5c16c
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 74ff6627a01d5b151f1e0fe23358203f77b3241e7931c4a422f42aac0fa5c16c
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 6abeccec33c7869a463dfc3775c7990613df70f965f93ef3ee05132a48763c04
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: c36bed01cf05f850ff5fba0a2ed80076b9adf9b3707bc5dde08f638aefbe210b
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 6abeccec33c7869a463dfc3775c7990613df70f965f93ef3ee05132a48763c04
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: c36bed01cf05f850ff5fba0a2ed80076b9adf9b3707bc5dde08f638aefbe210b
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 6abeccec33c7869a463dfc3775c7990613df70f965f93ef3ee05132a48763c04
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: c36bed01cf05f850ff5fba0a2ed80076b9adf9b3707bc5dde08f638aefbe210b
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: 2e05e93d7ce41bb2e254cb91c0dc611100afddb594fb9f3e795ae71720fab983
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
    code: ef9c6b60b33e53c7bfc02f16b3eb60eaa272ee239f1fe3ddb7c720174683b7dd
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
leaderboard_code: 8a647fbd7a5762286ceb0b0c60520bdfd4f05b9b7e0b08cfbae0b35c6d2a3369
