# The Gaussian fit of model-free onboarding at the paper's settings (GFreeDet / GaussianObject):
# one Gaussian object per object fitted to the static onboarding frames (up + down), which
# render_templates then renders (templates.source=static).
_target_: pipeline.gaussians.onboard.GaussianFit
masks: estimated        # estimated (onboard_masks stage) | gt (the dataset's mask_visib)
sides: [up, down]
skip_flagged: true      # estimated masks: leave out a sequence the GT-free mask check flagged
                        # while another one passes (conf/mask_check); false: fit from all
crop_size: 256          # masked, zoomed square crops (px)
crop_pad: 1.2           # crop side = longest mask bbox side x crop_pad
min_mask_px: 64         # frames whose mask is smaller are skipped
holdout_every: 8        # every k-th frame per side is held out for evaluation (0 = none)
background: [0.0, 0.0, 0.0]
# visual hull initialisation (GaussianObject)
hull_views: 8           # per sequence, farthest point sampling over rotations
hull_tolerance: 1       # keep voxels inside >= n - hull_tolerance of the n masks
hull_coarse_res: 32
hull_res: 64
hull_box_margin: 1.2
init_max_points: 20000
init_scale: 0.7         # initial std, in voxels
init_opacity: 0.1
# optimisation
iterations: 10000
views_per_step: 1       # views rendered per step, in one rasterizer call (each its own crop
                        # camera); the loss is their mean. 1: one view a step (3DGS)
log_every: 1000          # a progress line (step, loss, Gaussians, seconds) every this many steps; 0: none
sh_degree: 2
sh_increase_every: 1000  # SH degree raised by one every this many steps
opacity_reset_every: 1000
densify_until: 6000
max_bad_steps: 20       # consecutive non-finite steps before the unit fails
loss: {l1: 0.8, ssim: 0.2, silhouette: 0.01}
lr:                     # Adam, per parameter (3DGS / gsplat defaults)
  means: 1.6e-4         # x scene scale (hull radius, mm)
  means_final_factor: 0.01
  quats: 1.0e-3
  scales: 5.0e-3
  opacities: 5.0e-2
  sh0: 2.5e-3
  shN: 1.25e-4
densify:
  start: 500
  every: 100
  grow_grad2d: 2.0e-4   # accumulated view-space (NDC) gradient
  grow_scale3d: 0.01    # clone if max scale <= this x scene scale, else split
  prune_opacity: 0.005
  prune_scale3d: 0.1
  max_gaussians: 200000
eval_alpha_threshold: 0.5
