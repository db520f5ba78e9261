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
    base: synth_hopev2
    code: 2c6c7a7e2d47083eafc72cc5f2be23375c54d98ff12a2f552e366b236de07178
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    base: synth_handal
    code: 2c6c7a7e2d47083eafc72cc5f2be23375c54d98ff12a2f552e366b236de07178
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    base: synth_hot3d
    code: 2c6c7a7e2d47083eafc72cc5f2be23375c54d98ff12a2f552e366b236de07178
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ''
    code: 46e3be06eafb83e2b2844d32ecd94bbbe71011494e837a8c11d0b312959890ef
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 46e3be06eafb83e2b2844d32ecd94bbbe71011494e837a8c11d0b312959890ef
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 46e3be06eafb83e2b2844d32ecd94bbbe71011494e837a8c11d0b312959890ef
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ''
    code: 23a03348749d9759ae361d4d0ee45d612a09097450553df161f1e43efbb21761
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ''
    code: 23a03348749d9759ae361d4d0ee45d612a09097450553df161f1e43efbb21761
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ''
    code: 23a03348749d9759ae361d4d0ee45d612a09097450553df161f1e43efbb21761
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ' templates=demo'
    code: d6c92ae1d332e598ea8c5c93280f19b7b6ad6cf6100fb82c88573212ff49ef6b
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ' templates=demo'
    code: d6c92ae1d332e598ea8c5c93280f19b7b6ad6cf6100fb82c88573212ff49ef6b
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ' templates=demo'
    code: d6c92ae1d332e598ea8c5c93280f19b7b6ad6cf6100fb82c88573212ff49ef6b
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2
    args: ' templates=demo'
    code: d6c92ae1d332e598ea8c5c93280f19b7b6ad6cf6100fb82c88573212ff49ef6b
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal
    args: ' templates=demo'
    code: d6c92ae1d332e598ea8c5c93280f19b7b6ad6cf6100fb82c88573212ff49ef6b
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d
    args: ' templates=demo'
    code: d6c92ae1d332e598ea8c5c93280f19b7b6ad6cf6100fb82c88573212ff49ef6b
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
    code: 0646b7647af454950c646b070e5c982a1be3d03ac8220debceae938604fe6a3a
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 0646b7647af454950c646b070e5c982a1be3d03ac8220debceae938604fe6a3a
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 0646b7647af454950c646b070e5c982a1be3d03ac8220debceae938604fe6a3a
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 0646b7647af454950c646b070e5c982a1be3d03ac8220debceae938604fe6a3a
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 0646b7647af454950c646b070e5c982a1be3d03ac8220debceae938604fe6a3a
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 0646b7647af454950c646b070e5c982a1be3d03ac8220debceae938604fe6a3a
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2
    args: ''
    code: 02f94e485e7cc57bd8460ff4d20dd092f66fe842d0da3c599dcea65d70fade54
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2
    args: ''
    code: f6f3affe9cd05dc7e7112409cc096b37e028f5c33d1237f062b36e6f18d7156c
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal
    args: ''
    code: 02f94e485e7cc57bd8460ff4d20dd092f66fe842d0da3c599dcea65d70fade54
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal
    args: ''
    code: f6f3affe9cd05dc7e7112409cc096b37e028f5c33d1237f062b36e6f18d7156c
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d
    args: ''
    code: 02f94e485e7cc57bd8460ff4d20dd092f66fe842d0da3c599dcea65d70fade54
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d
    args: ''
    code: f6f3affe9cd05dc7e7112409cc096b37e028f5c33d1237f062b36e6f18d7156c
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d
    args: ''
    code: 000eb3146d74e99091a6559c08b3d32293de741beab7169116c817f2a990c27a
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
    code: 28d7b67d0832a13ee65f7fde7bb4d4f029a8e64efb8835b7e5d3386ed5f7708e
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
leaderboard_code: 47686bb68db8081c3c7625f225d6aa44955537c97f8fcf4da43de535d854819d
