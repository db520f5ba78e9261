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
    code: 232857c88fb5f34ffaa2694757d8412d8a5499898efdeb71741326a140d98fe7
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: 232857c88fb5f34ffaa2694757d8412d8a5499898efdeb71741326a140d98fe7
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: 232857c88fb5f34ffaa2694757d8412d8a5499898efdeb71741326a140d98fe7
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 0e1c0468e4c14b862f9a05549a0aa19327ef81d6056a91c85a907601a89d8e2c
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 0e1c0468e4c14b862f9a05549a0aa19327ef81d6056a91c85a907601a89d8e2c
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 0e1c0468e4c14b862f9a05549a0aa19327ef81d6056a91c85a907601a89d8e2c
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 1517601a6ae86c5e2804aec08da7f4ce490195ededd66e6427d5863b76b6099f
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 1517601a6ae86c5e2804aec08da7f4ce490195ededd66e6427d5863b76b6099f
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 1517601a6ae86c5e2804aec08da7f4ce490195ededd66e6427d5863b76b6099f
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: da73330bfcf84b32d6b9b025b2901b5dd305e5aadcb1259d734f25bbd5c6d183
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: da73330bfcf84b32d6b9b025b2901b5dd305e5aadcb1259d734f25bbd5c6d183
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: da73330bfcf84b32d6b9b025b2901b5dd305e5aadcb1259d734f25bbd5c6d183
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: da73330bfcf84b32d6b9b025b2901b5dd305e5aadcb1259d734f25bbd5c6d183
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: da73330bfcf84b32d6b9b025b2901b5dd305e5aadcb1259d734f25bbd5c6d183
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: da73330bfcf84b32d6b9b025b2901b5dd305e5aadcb1259d734f25bbd5c6d183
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
    code: ae60f14e7f056de0257475dd50394daad75c066fbbfd768d693a7da82f7e7ff6
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: ae60f14e7f056de0257475dd50394daad75c066fbbfd768d693a7da82f7e7ff6
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: ae60f14e7f056de0257475dd50394daad75c066fbbfd768d693a7da82f7e7ff6
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: ae60f14e7f056de0257475dd50394daad75c066fbbfd768d693a7da82f7e7ff6
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: ae60f14e7f056de0257475dd50394daad75c066fbbfd768d693a7da82f7e7ff6
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: ae60f14e7f056de0257475dd50394daad75c066fbbfd768d693a7da82f7e7ff6
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 105859542c271647bb1adee99edde58979bed08c0f352a3c0cba26c8128c0bf7
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 4213338c80d11ecd9e85efa695adfcb33ea703d698d943a548a0f27a9bbfd3bb
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 105859542c271647bb1adee99edde58979bed08c0f352a3c0cba26c8128c0bf7
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 4213338c80d11ecd9e85efa695adfcb33ea703d698d943a548a0f27a9bbfd3bb
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 105859542c271647bb1adee99edde58979bed08c0f352a3c0cba26c8128c0bf7
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 4213338c80d11ecd9e85efa695adfcb33ea703d698d943a548a0f27a9bbfd3bb
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: 4a28b7d6112964754389d6653a37a6f3c8d25dff4caa12f73a47cd153a5043ab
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
    code: f16e5cab4d1f34984c1a9a096396f960b7d7a784bc6323450c76efedf670daaf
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
leaderboard_code: 090ead4dc65032196a165326eef368cedf4b4b173732dac508a9c0c7246ffc0a
