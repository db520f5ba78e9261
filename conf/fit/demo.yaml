# CPU demo settings of the Gaussian fit: the paper's recipe (default.yaml), shortened so that one
# object (fit + 162 templates) onboards in well under 90 s on 2 CPU cores.
defaults:
  - default
  - _self_

crop_size: 64
hull_coarse_res: 24
hull_res: 40
init_max_points: 3000
init_opacity: 0.5
iterations: 300
log_every: 100
sh_degree: 1
sh_increase_every: 150
opacity_reset_every: 0   # no reset in a run this short
densify_until: 0         # no densification either
lr:
  means: 4.0e-4
  means_final_factor: 0.1
  quats: 2.0e-3
  scales: 1.0e-2
  opacities: 5.0e-2
  sh0: 5.0e-2
  shN: 2.5e-3
densify:
  max_gaussians: 6000
