# The CPU demo's templates: the paper's 162 views, rendered at 160 px instead of 224. The
# weight-free descriptor crops them to 112 px (conf/descriptor/classical.yaml), so 160 px keeps
# every object above the crop size while the rasterizer, whose cost grows with the pixel count,
# does half the work (the DAG's longest stage on 2 cores). DINOv2 runs use `default` (224).
defaults:
  - default
  - _self_

size: 160
