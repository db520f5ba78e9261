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
    code: 8f63a220f0c7f6017fe7edf4f14b08c2d3745f2fecdda1fc76bf929ecde70a0c
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: 8f63a220f0c7f6017fe7edf4f14b08c2d3745f2fecdda1fc76bf929ecde70a0c
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: 8f63a220f0c7f6017fe7edf4f14b08c2d3745f2fecdda1fc76bf929ecde70a0c
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 02193bdd485e8814b6e88234ef09b3fecdcad83a5ea4cc08a3af785ec8dbdbef
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 02193bdd485e8814b6e88234ef09b3fecdcad83a5ea4cc08a3af785ec8dbdbef
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 02193bdd485e8814b6e88234ef09b3fecdcad83a5ea4cc08a3af785ec8dbdbef
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 88268c4bebf1e1536ea2c6e5e9e1a2600684eedf69e11a7ff237e666ee1ec219
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 88268c4bebf1e1536ea2c6e5e9e1a2600684eedf69e11a7ff237e666ee1ec219
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 88268c4bebf1e1536ea2c6e5e9e1a2600684eedf69e11a7ff237e666ee1ec219
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 823f25da41151d207bc437c86b6e54ce97502d8662f545248ebd3742d746ef10
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 823f25da41151d207bc437c86b6e54ce97502d8662f545248ebd3742d746ef10
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 823f25da41151d207bc437c86b6e54ce97502d8662f545248ebd3742d746ef10
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 823f25da41151d207bc437c86b6e54ce97502d8662f545248ebd3742d746ef10
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 823f25da41151d207bc437c86b6e54ce97502d8662f545248ebd3742d746ef10
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 823f25da41151d207bc437c86b6e54ce97502d8662f545248ebd3742d746ef10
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
    code: 3bf08064c35ab5c6f031d060f7622a98ab7b6e07e5400b947d9ed344daffe2f6
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 3bf08064c35ab5c6f031d060f7622a98ab7b6e07e5400b947d9ed344daffe2f6
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 3bf08064c35ab5c6f031d060f7622a98ab7b6e07e5400b947d9ed344daffe2f6
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 3bf08064c35ab5c6f031d060f7622a98ab7b6e07e5400b947d9ed344daffe2f6
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 3bf08064c35ab5c6f031d060f7622a98ab7b6e07e5400b947d9ed344daffe2f6
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 3bf08064c35ab5c6f031d060f7622a98ab7b6e07e5400b947d9ed344daffe2f6
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 670d6526746472e2a20308cd312e123317cf4039b4d4319e5b7b1d9307f9af3b
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 3761e0442965d52e4b70342b8415f38dcc7045f119a379aff23f3073a72b82ca
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 670d6526746472e2a20308cd312e123317cf4039b4d4319e5b7b1d9307f9af3b
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 3761e0442965d52e4b70342b8415f38dcc7045f119a379aff23f3073a72b82ca
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 670d6526746472e2a20308cd312e123317cf4039b4d4319e5b7b1d9307f9af3b
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 3761e0442965d52e4b70342b8415f38dcc7045f119a379aff23f3073a72b82ca
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: 4333fb1f667f5574cfb5db7825278fc8b8b3593e5460251119688253a40046dd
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
    code: 253d403da97e8a234fa2fa06a0fe7297c1cb1ae7db8fac329ffd804fcc47b173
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
leaderboard_code: e13da4aa50fed9af324d439c2b3cc62b4bb94de661340033de72ba13abe6e4a3
