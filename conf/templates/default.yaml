# Template viewpoints and rendering (CNOS / SAM-6D: icosphere level 1 = 162 views).
source: static           # static: rendered from the Gaussian objects (fit) | cad: ray-cast from the
                         # dataset's models/obj_XXXXXX.ply (the CNOS baseline; no fit needed)
sources:                 # the class of each source, by name (pipeline/render/sources.py)
  static: {_target_: pipeline.render.sources.GaussianTemplates}
  cad: {_target_: pipeline.render.sources.CadTemplates}
level: 1                 # 0: 42, 1: 162, 2: 642 viewpoints
size: 224                # template width = height (px)
fov_deg: 40.0            # full field of view of the template camera
radius_factor: 1.1       # camera distance = radius_factor x bounding radius / sin(fov / 2)
camera_model: ${dataset.camera_model}   # pinhole | equidistant (HOT3D-like data)
up: [0.0, 0.0, 1.0]      # object-frame up: image "up" points along it (see viewpoints.py)
depth_scale_mm: 0.1      # depth PNG units
mask_alpha_threshold: 0.5
min_opacity_extent: 0.05 # Gaussians above this opacity define the bounding sphere
batch: 4                 # templates rendered per rasterize call (memory: pairs x views)
contact_sheet:
  n_objects: 4
  template_ids: [0, 20, 40, 80, 120, 161]
  tile: 96
