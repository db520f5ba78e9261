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
    code: b94c3d1d4da0d5f15ec713702e8a870b3c2763492b25d5984f2db8b40c16c516
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: b94c3d1d4da0d5f15ec713702e8a870b3c2763492b25d5984f2db8b40c16c516
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: b94c3d1d4da0d5f15ec713702e8a870b3c2763492b25d5984f2db8b40c16c516
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: b58627c971e082f7ab9296f5e1709ee1d1b29dc37d2e5255bde9ee54d9a43924
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: b58627c971e082f7ab9296f5e1709ee1d1b29dc37d2e5255bde9ee54d9a43924
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: b58627c971e082f7ab9296f5e1709ee1d1b29dc37d2e5255bde9ee54d9a43924
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: c3b35f45928cd6a36d5d90f4c7329c129151270b017d1c358cf242cd393a76c3
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: c3b35f45928cd6a36d5d90f4c7329c129151270b017d1c358cf242cd393a76c3
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: c3b35f45928cd6a36d5d90f4c7329c129151270b017d1c358cf242cd393a76c3
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: e6f52c2b1de6353c1a86e63b4a9423e32fa0236305ebbdf7562ffbbf8bbac146
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: e6f52c2b1de6353c1a86e63b4a9423e32fa0236305ebbdf7562ffbbf8bbac146
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: e6f52c2b1de6353c1a86e63b4a9423e32fa0236305ebbdf7562ffbbf8bbac146
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: e6f52c2b1de6353c1a86e63b4a9423e32fa0236305ebbdf7562ffbbf8bbac146
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: e6f52c2b1de6353c1a86e63b4a9423e32fa0236305ebbdf7562ffbbf8bbac146
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: e6f52c2b1de6353c1a86e63b4a9423e32fa0236305ebbdf7562ffbbf8bbac146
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
    code: 204fc68e859979798209610d3dc43ba6db73d5d0b9ace84bef9b831b541f0ae6
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 204fc68e859979798209610d3dc43ba6db73d5d0b9ace84bef9b831b541f0ae6
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 204fc68e859979798209610d3dc43ba6db73d5d0b9ace84bef9b831b541f0ae6
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 204fc68e859979798209610d3dc43ba6db73d5d0b9ace84bef9b831b541f0ae6
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 204fc68e859979798209610d3dc43ba6db73d5d0b9ace84bef9b831b541f0ae6
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 204fc68e859979798209610d3dc43ba6db73d5d0b9ace84bef9b831b541f0ae6
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 7f16423ccaf16b5b58aa0fd298d920b8a6ca88598f428dd9b028db8789be4f4d
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: e27e73f16078c02071fd6d9ff680e8ba4bcd627134cef2c3767bb1cf7a5d3e73
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 7f16423ccaf16b5b58aa0fd298d920b8a6ca88598f428dd9b028db8789be4f4d
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: e27e73f16078c02071fd6d9ff680e8ba4bcd627134cef2c3767bb1cf7a5d3e73
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 7f16423ccaf16b5b58aa0fd298d920b8a6ca88598f428dd9b028db8789be4f4d
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: e27e73f16078c02071fd6d9ff680e8ba4bcd627134cef2c3767bb1cf7a5d3e73
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: df2d948a1536c61e07bc86310ce56869e92efd1b928636290d1697862ef1d3ac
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
    code: b51691f0b25f81c04b873cabddda37309f2387b9c2549d13a6bae78bb64b9197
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
leaderboard_code: 54c2dbfa80840bc248a0f8119e036849e016e34b8939f01412d895d611d47a65
