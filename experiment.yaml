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
    code: 2def767ac53ae1f8cc07fe01e8f55f24faf7976ff9fce4c944d9511c9fbb2769
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: 2def767ac53ae1f8cc07fe01e8f55f24faf7976ff9fce4c944d9511c9fbb2769
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: 2def767ac53ae1f8cc07fe01e8f55f24faf7976ff9fce4c944d9511c9fbb2769
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 632a926fe3e8008fb8b725d3e9aab874c4cd98a24f4f70650bcd76d9ed9aab73
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 632a926fe3e8008fb8b725d3e9aab874c4cd98a24f4f70650bcd76d9ed9aab73
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 632a926fe3e8008fb8b725d3e9aab874c4cd98a24f4f70650bcd76d9ed9aab73
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 570a0660dbcb0e16e7c2d9debe2a899be3cd863c687639e3a7acd260f94482e5
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 570a0660dbcb0e16e7c2d9debe2a899be3cd863c687639e3a7acd260f94482e5
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 570a0660dbcb0e16e7c2d9debe2a899be3cd863c687639e3a7acd260f94482e5
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 2364a55b8f4b352cea7d95b1dba08301064eb4b83942e4646c6cbaa47b5c9a2b
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 2364a55b8f4b352cea7d95b1dba08301064eb4b83942e4646c6cbaa47b5c9a2b
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 2364a55b8f4b352cea7d95b1dba08301064eb4b83942e4646c6cbaa47b5c9a2b
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: 2364a55b8f4b352cea7d95b1dba08301064eb4b83942e4646c6cbaa47b5c9a2b
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: 2364a55b8f4b352cea7d95b1dba08301064eb4b83942e4646c6cbaa47b5c9a2b
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: 2364a55b8f4b352cea7d95b1dba08301064eb4b83942e4646c6cbaa47b5c9a2b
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
    code: ff9da6de59464c401ce22e7986d403b39deb697a8f00d515251450fc169c2666
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: ff9da6de59464c401ce22e7986d403b39deb697a8f00d515251450fc169c2666
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: ff9da6de59464c401ce22e7986d403b39deb697a8f00d515251450fc169c2666
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: ff9da6de59464c401ce22e7986d403b39deb697a8f00d515251450fc169c2666
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: ff9da6de59464c401ce22e7986d403b39deb697a8f00d515251450fc169c2666
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: ff9da6de59464c401ce22e7986d403b39deb697a8f00d515251450fc169c2666
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 8d32d8efa0386d0cd5b709412db8264acc74a47e73286a8281bffee731548bbb
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 2d806bcc6d98151ae6eac54bbb94e0bde76a22b33bb4bc965660734151006cda
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 8d32d8efa0386d0cd5b709412db8264acc74a47e73286a8281bffee731548bbb
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 2d806bcc6d98151ae6eac54bbb94e0bde76a22b33bb4bc965660734151006cda
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 8d32d8efa0386d0cd5b709412db8264acc74a47e73286a8281bffee731548bbb
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 2d806bcc6d98151ae6eac54bbb94e0bde76a22b33bb4bc965660734151006cda
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: 629407ab1ba47a8eb4925d8f1395d9cffce7ad5442e9d3fae8c6e66d4888862e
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
    code: 732539255cdac888e70bd3231a94610f1065f9f734daf27df599d92dd31db3c0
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
leaderboard_code: 5972cde8b51134fe1e1a62e87a9683c38118c7e7c5aa1313f8675dac263a950e
