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
    code: 2947bd94d82cb53ea6b79356fef0a30607492105e6bd6e1380e1bbb8fde6d856
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: 2947bd94d82cb53ea6b79356fef0a30607492105e6bd6e1380e1bbb8fde6d856
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: 2947bd94d82cb53ea6b79356fef0a30607492105e6bd6e1380e1bbb8fde6d856
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: fa3ac323378e20cebaaae12391ec119a21a910efa5190441f9e08fc536789030
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: fa3ac323378e20cebaaae12391ec119a21a910efa5190441f9e08fc536789030
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: fa3ac323378e20cebaaae12391ec119a21a910efa5190441f9e08fc536789030
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: b051c60d8edf4278f565c5eb9aa4c2380684c9f0c6bbbfe69fc5d4608734cd7b
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: b051c60d8edf4278f565c5eb9aa4c2380684c9f0c6bbbfe69fc5d4608734cd7b
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: b051c60d8edf4278f565c5eb9aa4c2380684c9f0c6bbbfe69fc5d4608734cd7b
render_static_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: daf78391d7a6281554ebc9a148629ee6a6a4e95c89a1ed4359a42b5f0b84583a
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: daf78391d7a6281554ebc9a148629ee6a6a4e95c89a1ed4359a42b5f0b84583a
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: daf78391d7a6281554ebc9a148629ee6a6a4e95c89a1ed4359a42b5f0b84583a
render_cad_templates:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ' templates=demo'
    code: daf78391d7a6281554ebc9a148629ee6a6a4e95c89a1ed4359a42b5f0b84583a
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ' templates=demo'
    code: daf78391d7a6281554ebc9a148629ee6a6a4e95c89a1ed4359a42b5f0b84583a
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ' templates=demo'
    code: daf78391d7a6281554ebc9a148629ee6a6a4e95c89a1ed4359a42b5f0b84583a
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
    code: 3b26c71b36c7431be93b9f90ad9bbf565aee715e65ee3fd39b98e4c2cd634f55
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 3b26c71b36c7431be93b9f90ad9bbf565aee715e65ee3fd39b98e4c2cd634f55
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 3b26c71b36c7431be93b9f90ad9bbf565aee715e65ee3fd39b98e4c2cd634f55
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 3b26c71b36c7431be93b9f90ad9bbf565aee715e65ee3fd39b98e4c2cd634f55
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 3b26c71b36c7431be93b9f90ad9bbf565aee715e65ee3fd39b98e4c2cd634f55
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 3b26c71b36c7431be93b9f90ad9bbf565aee715e65ee3fd39b98e4c2cd634f55
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 4e405ea2ded90ae978317452f439b5e2db01a5787b9bd474020b4c434b706518
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: da9e8e02a147495c201d1e43f37b3e31a7b9ad1a8fa0028b6189b2d9da3f6969
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 4e405ea2ded90ae978317452f439b5e2db01a5787b9bd474020b4c434b706518
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: da9e8e02a147495c201d1e43f37b3e31a7b9ad1a8fa0028b6189b2d9da3f6969
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 4e405ea2ded90ae978317452f439b5e2db01a5787b9bd474020b4c434b706518
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: da9e8e02a147495c201d1e43f37b3e31a7b9ad1a8fa0028b6189b2d9da3f6969
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: 61c94ed6646132c9e35689092e9616677c781cb1465e1e5f94b6c5b61b764e98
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
    code: bd7d5289fd1cb65166abb582d49cd868ae34d5c7f8bc996bd71d612ede04e770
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
leaderboard_code: 1dfddd117e11ae588355bd4e8339324496b643ee2f72032198f893f883ebda46
