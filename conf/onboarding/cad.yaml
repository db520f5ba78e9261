# CNOS-style baseline: templates rendered from the dataset's CAD meshes (models/obj_XXXXXX.ply)
# by the mesh ray caster; no Gaussian fit.
defaults:
  - static
  - _self_

source: cad
