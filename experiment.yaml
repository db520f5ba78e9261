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
    code: 321a2dec347914f0695ba7f2d2a00a64162efecc6be2d3e9f7bea77db1f54680
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    base: synth_handal
    code: 321a2dec347914f0695ba7f2d2a00a64162efecc6be2d3e9f7bea77db1f54680
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    base: synth_hot3d
    code: 321a2dec347914f0695ba7f2d2a00a64162efecc6be2d3e9f7bea77db1f54680
dataset_index: {}
onboard_masks_units:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 127bf4110bbbe1f69345be50622ff76eaf75b6d5d8b7bfe826b3b389e8746146
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 127bf4110bbbe1f69345be50622ff76eaf75b6d5d8b7bfe826b3b389e8746146
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 127bf4110bbbe1f69345be50622ff76eaf75b6d5d8b7bfe826b3b389e8746146
fit_gaussians:
  synth_hopev2:
    ds: synth_hopev2
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: 0427bd63db5224789386cccca4241428fef4f5b1e66e39dc5ffb510773e90a9a
  synth_handal:
    ds: synth_handal
    data: outputs/bop/synth_handal/handal
    args: ''
    code: 0427bd63db5224789386cccca4241428fef4f5b1e66e39dc5ffb510773e90a9a
  synth_hot3d:
    ds: synth_hot3d
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: 0427bd63db5224789386cccca4241428fef4f5b1e66e39dc5ffb510773e90a9a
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
    code: 1553a0c4531eada91dc4dcb9d62f816ba2ed4f761c8e3ef82df9c80fe338a664
  synth_hopev2-source1:
    ds: synth_hopev2
    source: &id002
      name: cad
      index: 1
      method: cnos
      run: -cad
      args: ' templates.source=cad'
    args: ''
    code: 1553a0c4531eada91dc4dcb9d62f816ba2ed4f761c8e3ef82df9c80fe338a664
  synth_handal-source0:
    ds: synth_handal
    source: *id001
    args: ''
    code: 1553a0c4531eada91dc4dcb9d62f816ba2ed4f761c8e3ef82df9c80fe338a664
  synth_handal-source1:
    ds: synth_handal
    source: *id002
    args: ''
    code: 1553a0c4531eada91dc4dcb9d62f816ba2ed4f761c8e3ef82df9c80fe338a664
  synth_hot3d-source0:
    ds: synth_hot3d
    source: *id001
    args: ''
    code: 1553a0c4531eada91dc4dcb9d62f816ba2ed4f761c8e3ef82df9c80fe338a664
  synth_hot3d-source1:
    ds: synth_hot3d
    source: *id002
    args: ''
    code: 1553a0c4531eada91dc4dcb9d62f816ba2ed4f761c8e3ef82df9c80fe338a664
propose:
  synth_hopev2-classical:
    ds: synth_hopev2
    seg: classical
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: c625158c9ed6c8859a80616d29f8d03992db97cfbffcd675246db573a6285cf9
  synth_hopev2-oracle:
    ds: synth_hopev2
    seg: oracle
    data: outputs/bop/synth_hopev2/hopev2
    args: ''
    code: dc3c78cfd11f86854e29809a7fab9832c2ed2ee2927c498bb63dcd58aaecbb1c
  synth_handal-classical:
    ds: synth_handal
    seg: classical
    data: outputs/bop/synth_handal/handal
    args: ''
    code: c625158c9ed6c8859a80616d29f8d03992db97cfbffcd675246db573a6285cf9
  synth_handal-oracle:
    ds: synth_handal
    seg: oracle
    data: outputs/bop/synth_handal/handal
    args: ''
    code: dc3c78cfd11f86854e29809a7fab9832c2ed2ee2927c498bb63dcd58aaecbb1c
  synth_hot3d-classical:
    ds: synth_hot3d
    seg: classical
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: c625158c9ed6c8859a80616d29f8d03992db97cfbffcd675246db573a6285cf9
  synth_hot3d-oracle:
    ds: synth_hot3d
    seg: oracle
    data: outputs/bop/synth_hot3d/hot3d
    args: ''
    code: dc3c78cfd11f86854e29809a7fab9832c2ed2ee2927c498bb63dcd58aaecbb1c
match:
  synth_hopev2-classical-source0:
    ds: synth_hopev2
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-classical_hopev2-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hopev2-classical-source1:
    ds: synth_hopev2
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-classical_hopev2-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hopev2-oracle-source0:
    ds: synth_hopev2
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/gfreedet-oracle_hopev2-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hopev2-oracle-source1:
    ds: synth_hopev2
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hopev2/hopev2
    results: outputs/synth_hopev2/results/cnos-oracle_hopev2-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_handal-classical-source0:
    ds: synth_handal
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-classical_handal-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_handal-classical-source1:
    ds: synth_handal
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-classical_handal-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_handal-oracle-source0:
    ds: synth_handal
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/gfreedet-oracle_handal-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_handal-oracle-source1:
    ds: synth_handal
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_handal/handal
    results: outputs/synth_handal/results/cnos-oracle_handal-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hot3d-classical-source0:
    ds: synth_hot3d
    seg: classical
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-classical_hot3d-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hot3d-classical-source1:
    ds: synth_hot3d
    seg: classical
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-classical_hot3d-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hot3d-oracle-source0:
    ds: synth_hot3d
    seg: oracle
    source: *id001
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/gfreedet-oracle_hot3d-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
  synth_hot3d-oracle-source1:
    ds: synth_hot3d
    seg: oracle
    source: *id002
    split: test
    data: outputs/bop/synth_hot3d/hot3d
    results: outputs/synth_hot3d/results/cnos-oracle_hot3d-test.json
    args: ''
    code: ed4d753f4e5e3bb026353ab6ce5c3b45c9a3f4bf2babd6a17816ac727e545d23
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
    code: c6b79660ba1dffe0c5980077e98aa53368fe4be00a911a376ea7e56a1c018b9c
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
leaderboard_code: caa3d74c34ced59dbfd6106c4260c46b9f6b04bbaf560fbe12ae583efd5eaf11
