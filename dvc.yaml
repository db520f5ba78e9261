# The DAG over the built-in synthetic datasets with the weight-free back-ends (runs on any CPU):
# `dvc repro` (or `make demo`) runs it; `dvc metrics show` / `dvc plots show` read the scores.
# Every output is rebuilt from config + seed, so none is copied into DVC's cache (cache: false:
# 375 MB less on disk, no copy after each stage); per-unit stages persist their outputs so that
# an interrupted run resumes where it stopped;
# each stage empties an output folder that was made under another config
# (pipeline.engine.state). Real datasets and model back-ends run the same stages by hand
# (README), e.g. `python -m stages.propose dataset=hopev2 segmentor=sam device=cuda`.
#
# Template sources: `static` = Gaussian objects fitted on the static onboarding videos
# (GFreeDet, results `gfreedet-<seg>`), `cad` = the dataset's CAD mesh (the CNOS baseline,
# results `cnos-<seg>`); their scores land in scores/<seg>/ and scores/<seg>-cad/.
# Results carry time -1 (BOP's "not recorded", matching.fixed_time) so that two runs give
# byte-identical results and scores; the measured times are in results/<method>/report.json,
# which the leaderboard's "s / image" column reads.
vars:
  - datasets: [synth_hopev2, synth_handal, synth_hot3d]
  - segmentors: [classical, oracle]
  - sources:
      - {name: static, onboarding: static_demo, method: gfreedet, run: ""}
      - {name: cad, onboarding: cad, method: cnos, run: "-cad"}

stages:
  data:
    matrix:
      ds: ${datasets}
    cmd: python -m stages.data dataset=${item.ds}
    deps:
      - stages/data.py
      - pipeline/synth
      - pipeline/bop
      - pipeline/render/raycast.py
      - pipeline/report/dataset_summary.py
      - assets/objects
    params:
      - conf/dataset/${item.ds}.yaml:
    outs:
      - outputs/bop/${item.ds}:
          cache: false

  onboard_masks:
    matrix:
      ds: ${datasets}
    cmd: python -m stages.onboard_masks dataset=${item.ds} engine.workers=2
    deps:
      - outputs/bop/${item.ds}
      - stages/onboard_masks.py
      - pipeline/onboarding
    params:
      - conf/onboard_masks/grabcut_hull.yaml:
    outs:
      - outputs/${item.ds}/onboarding_masks:
          persist: true
          cache: false

  fit_gaussians:
    matrix:
      ds: ${datasets}
    # fits on the masks onboard_masks estimated from the images and poses alone (model-free;
    # `onboarding.masks=gt` fits on the masks the dataset ships instead)
    cmd: python -m stages.fit_gaussians dataset=${item.ds} onboarding=static_demo engine.workers=2
    deps:
      - outputs/bop/${item.ds}
      - outputs/${item.ds}/onboarding_masks
      - stages/fit_gaussians.py
      - pipeline/gaussians
    params:
      - conf/onboarding/static.yaml:
      - conf/onboarding/static_demo.yaml:
      - conf/renderer/torch.yaml:
    outs:
      - outputs/${item.ds}/gaussians:
          persist: true
          cache: false

  render_static_templates:
    matrix:
      ds: ${datasets}
    cmd: >-
      python -m stages.render_templates dataset=${item.ds} onboarding=static_demo templates=demo
      engine.workers=2
    deps:
      - outputs/${item.ds}/gaussians
      - stages/render_templates.py
      - pipeline/render
      - pipeline/gaussians
    params:
      - conf/templates/default.yaml:
      - conf/templates/demo.yaml:
    outs:
      - outputs/${item.ds}/templates/static:
          persist: true
          cache: false

  render_cad_templates:
    matrix:
      ds: ${datasets}
    cmd: >-
      python -m stages.render_templates dataset=${item.ds} onboarding=cad templates=demo
      engine.workers=2
    deps:
      - outputs/bop/${item.ds}
      - stages/render_templates.py
      - pipeline/render
    params:
      - conf/templates/default.yaml:
      - conf/templates/demo.yaml:
      - conf/onboarding/cad.yaml:
    outs:
      - outputs/${item.ds}/templates/cad:
          persist: true
          cache: false

  describe_templates:
    matrix:
      ds: ${datasets}
      source: ${sources}
    cmd: >-
      python -m stages.describe_templates dataset=${item.ds} descriptor=classical
      onboarding=${item.source.onboarding}
    deps:
      - outputs/${item.ds}/templates/${item.source.name}
      - stages/describe_templates.py
      - pipeline/models
    params:
      - conf/descriptor/classical.yaml:
    outs:
      - outputs/${item.ds}/descriptors/classical/${item.source.name}:
          cache: false

  propose:
    matrix:
      ds: ${datasets}
      seg: ${segmentors}
    cmd: python -m stages.propose dataset=${item.ds} segmentor=${item.seg}
    deps:
      - outputs/bop/${item.ds}
      - stages/propose.py
      - pipeline/models
    params:
      - conf/segmentor/${item.seg}.yaml:
    outs:
      - outputs/${item.ds}/proposals/${item.seg}:
          persist: true
          cache: false

  match:
    matrix:
      ds: ${datasets}
      seg: ${segmentors}
      source: ${sources}
    cmd: >-
      python -m stages.match dataset=${item.ds} segmentor=${item.seg} descriptor=classical
      onboarding=${item.source.onboarding} matching.fixed_time=-1
    deps:
      - outputs/${item.ds}/proposals/${item.seg}
      - outputs/${item.ds}/descriptors/classical/${item.source.name}
      - stages/match.py
      - pipeline/matching
    params:
      - conf/matching/default.yaml:
    outs:
      - outputs/${item.ds}/results/${item.source.method}-${item.seg}_${item.ds}-test.json:
          cache: false

  score:
    matrix:
      ds: ${datasets}
      seg: ${segmentors}
      source: ${sources}
    cmd: >-
      python -m stages.score dataset=${item.ds} segmentor=${item.seg}
      onboarding=${item.source.onboarding} score.write_leaderboard=false
    deps:
      - outputs/${item.ds}/results/${item.source.method}-${item.seg}_${item.ds}-test.json
      - outputs/bop/${item.ds}
      - stages/score.py
      - pipeline/metrics
      - pipeline/report/plots.py
    params:
      - conf/score/default.yaml:
    metrics:  # the headline numbers (dvc metrics show / diff); scores.json holds them all
      - outputs/${item.ds}/scores/${item.seg}${item.source.run}/metrics.json:
          cache: false
    plots:
      - outputs/${item.ds}/scores/${item.seg}${item.source.run}/pr_curve.csv:
          x: recall
          y: precision_iou50
          template: linear
          cache: false
      - outputs/${item.ds}/scores/${item.seg}${item.source.run}/per_object_ap.csv:
          x: AP
          y: obj_id
          template: bar_horizontal
          cache: false
    outs:
      - outputs/${item.ds}/scores/${item.seg}${item.source.run}/scores.json:
          cache: false
      - outputs/${item.ds}/scores/${item.seg}${item.source.run}/pr_curve.png:
          cache: false
      - outputs/${item.ds}/scores/${item.seg}${item.source.run}/per_object_ap.png:
          cache: false

  leaderboard:
    cmd: python -m pipeline.report.leaderboard
    deps:
      - outputs/synth_hopev2/scores
      - outputs/synth_handal/scores
      - outputs/synth_hot3d/scores
      - pipeline/report/leaderboard.py
      - docs/PAPER_NUMBERS.md
    outs:
      - outputs/leaderboard.md:
          cache: false
      - outputs/leaderboard.html:
          cache: false
