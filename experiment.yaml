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
    code: 14d85063514bb9cbf5890aea6e9d59ee327896647e087343889545970dd0446d
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 14d85063514bb9cbf5890aea6e9d59ee327896647e087343889545970dd0446d
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 14d85063514bb9cbf5890aea6e9d59ee327896647e087343889545970dd0446d
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ''
    code: 36d9b14448b1d49056dc78f994425a377e8b3718d31ec88e67998558da9fdd01
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 36d9b14448b1d49056dc78f994425a377e8b3718d31ec88e67998558da9fdd01
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 36d9b14448b1d49056dc78f994425a377e8b3718d31ec88e67998558da9fdd01
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ''
    code: 13ab09a77c92c70243babae871130d6c61f72946c77d6e5ecc57da1d494d0f64
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 13ab09a77c92c70243babae871130d6c61f72946c77d6e5ecc57da1d494d0f64
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 13ab09a77c92c70243babae871130d6c61f72946c77d6e5ecc57da1d494d0f64
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ' templates=demo'
    code: 9485a42ec71e9ab134934a96e71f7a1805c434b643bd4a5eb6828b6ee84e0fcc
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ' templates=demo'
    code: 9485a42ec71e9ab134934a96e71f7a1805c434b643bd4a5eb6828b6ee84e0fcc
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ' templates=demo'
    code: 9485a42ec71e9ab134934a96e71f7a1805c434b643bd4a5eb6828b6ee84e0fcc
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ' templates=demo'
    code: 9485a42ec71e9ab134934a96e71f7a1805c434b643bd4a5eb6828b6ee84e0fcc
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ' templates=demo'
    code: 9485a42ec71e9ab134934a96e71f7a1805c434b643bd4a5eb6828b6ee84e0fcc
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ' templates=demo'
    code: 9485a42ec71e9ab134934a96e71f7a1805c434b643bd4a5eb6828b6ee84e0fcc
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
    code: 89274b1d10d284dcf21c9cad7724a4a62490637038be9070b3faa53903c0d181
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 89274b1d10d284dcf21c9cad7724a4a62490637038be9070b3faa53903c0d181
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 89274b1d10d284dcf21c9cad7724a4a62490637038be9070b3faa53903c0d181
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 89274b1d10d284dcf21c9cad7724a4a62490637038be9070b3faa53903c0d181
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 89274b1d10d284dcf21c9cad7724a4a62490637038be9070b3faa53903c0d181
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 89274b1d10d284dcf21c9cad7724a4a62490637038be9070b3faa53903c0d181
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2
    args: ''
    code: dbf68bd38876e7e07f68d7fd9657d9b999968430cf3ca656e98df4550c877473
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2
    args: ''
    code: 95e3c9f744278cad8ba70fe0f38a1b91ad90c53b172090656ed04448be7c8d5d
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal
    args: ''
    code: dbf68bd38876e7e07f68d7fd9657d9b999968430cf3ca656e98df4550c877473
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal
    args: ''
    code: 95e3c9f744278cad8ba70fe0f38a1b91ad90c53b172090656ed04448be7c8d5d
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d
    args: ''
    code: dbf68bd38876e7e07f68d7fd9657d9b999968430cf3ca656e98df4550c877473
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d
    args: ''
    code: 95e3c9f744278cad8ba70fe0f38a1b91ad90c53b172090656ed04448be7c8d5d
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: d387fc03fd406714839e97efc16870314b5a6af1460e4951c4a5fefac9dc4afa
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
    code: 4dd7f59d04b709c82cb7f68cc827a28de2a6b0b7c2ad84b0cb4c4abfa02d58cf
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
leaderboard_code: 1007af53d7024a392da6494a6b199ddeff861bc42bc89c01b73ef54613e544e2
