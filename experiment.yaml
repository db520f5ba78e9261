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
    data: outputs/bop/synth_hopev2
    args: ''
    code: f6d1b80e5c8e4faee59f317a4b697cdcf719d0871ad2022c72df33e6b24f9e73
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: f6d1b80e5c8e4faee59f317a4b697cdcf719d0871ad2022c72df33e6b24f9e73
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: f6d1b80e5c8e4faee59f317a4b697cdcf719d0871ad2022c72df33e6b24f9e73
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ''
    code: 2719d40eeb9b990dd6b4e05cc441f41800c6c750d6496edd789d70b5a214330f
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 2719d40eeb9b990dd6b4e05cc441f41800c6c750d6496edd789d70b5a214330f
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 2719d40eeb9b990dd6b4e05cc441f41800c6c750d6496edd789d70b5a214330f
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ''
    code: 761774484aa802d397ed1baf10f8fbc455a1d19ee392ae64b74e0ce0c2c5d4fd
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 761774484aa802d397ed1baf10f8fbc455a1d19ee392ae64b74e0ce0c2c5d4fd
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 761774484aa802d397ed1baf10f8fbc455a1d19ee392ae64b74e0ce0c2c5d4fd
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ' templates=demo'
    code: 21ab1d842e4ea9ef23261d76bf0f966c07bb99557a051f553da43eb61fb41400
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ' templates=demo'
    code: 21ab1d842e4ea9ef23261d76bf0f966c07bb99557a051f553da43eb61fb41400
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ' templates=demo'
    code: 21ab1d842e4ea9ef23261d76bf0f966c07bb99557a051f553da43eb61fb41400
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ' templates=demo'
    code: 21ab1d842e4ea9ef23261d76bf0f966c07bb99557a051f553da43eb61fb41400
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ' templates=demo'
    code: 21ab1d842e4ea9ef23261d76bf0f966c07bb99557a051f553da43eb61fb41400
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ' templates=demo'
    code: 21ab1d842e4ea9ef23261d76bf0f966c07bb99557a051f553da43eb61fb41400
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
    code: fb37f45875d09f12e6d86fea109cd4793cf106d93edcc1ad9d4641c996f51dfc
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: fb37f45875d09f12e6d86fea109cd4793cf106d93edcc1ad9d4641c996f51dfc
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: fb37f45875d09f12e6d86fea109cd4793cf106d93edcc1ad9d4641c996f51dfc
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: fb37f45875d09f12e6d86fea109cd4793cf106d93edcc1ad9d4641c996f51dfc
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: fb37f45875d09f12e6d86fea109cd4793cf106d93edcc1ad9d4641c996f51dfc
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: fb37f45875d09f12e6d86fea109cd4793cf106d93edcc1ad9d4641c996f51dfc
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2
    args: ''
    code: 6196e1c49def4303f0d507c5369b39ab656ff53bf1c885ca26d53fae41c6bcbc
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2
    args: ''
    code: 14cb8344c9f0d7edfb60b240b76a110cffda3b0dafbbe136c8936731ad340901
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal
    args: ''
    code: 6196e1c49def4303f0d507c5369b39ab656ff53bf1c885ca26d53fae41c6bcbc
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal
    args: ''
    code: 14cb8344c9f0d7edfb60b240b76a110cffda3b0dafbbe136c8936731ad340901
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d
    args: ''
    code: 6196e1c49def4303f0d507c5369b39ab656ff53bf1c885ca26d53fae41c6bcbc
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d
    args: ''
    code: 14cb8344c9f0d7edfb60b240b76a110cffda3b0dafbbe136c8936731ad340901
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 1b24812a34ca998bbbc28dc18c16e1eb812ca8c8dddbf640a65cb152b173c3a7
score:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    fit:
    - outputs/synth_hopev2/gaussians/report.json
    - outputs/synth_hopev2/gaussians/metrics.json
    - outputs/synth_hopev2/onboarding_masks/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    fit:
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    fit:
    - outputs/synth_hopev2/gaussians/report.json
    - outputs/synth_hopev2/gaussians/metrics.json
    - outputs/synth_hopev2/onboarding_masks/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    fit:
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    - outputs/synth_hopev2/templates/cad/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    fit:
    - outputs/synth_handal/gaussians/report.json
    - outputs/synth_handal/gaussians/metrics.json
    - outputs/synth_handal/onboarding_masks/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    fit:
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    fit:
    - outputs/synth_handal/gaussians/report.json
    - outputs/synth_handal/gaussians/metrics.json
    - outputs/synth_handal/onboarding_masks/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    fit:
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    - outputs/synth_handal/templates/cad/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    fit:
    - outputs/synth_hot3d/gaussians/report.json
    - outputs/synth_hot3d/gaussians/metrics.json
    - outputs/synth_hot3d/onboarding_masks/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    fit:
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    fit:
    - outputs/synth_hot3d/gaussians/report.json
    - outputs/synth_hot3d/gaussians/metrics.json
    - outputs/synth_hot3d/onboarding_masks/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    fit:
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    - outputs/synth_hot3d/templates/cad/report.json
    args: ''
    code: 224f15393a106aa6c1f2fefeb190ef39ef0450a377899d418f9df288a97b59fb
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
leaderboard_code: 30fd9bb64ee270fb36daebedb47189d1fdc22d44017eb50cb7052913bbe91901
