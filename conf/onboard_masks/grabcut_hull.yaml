# Weight-free onboarding masks: desk plane + desk mosaic, visual hull, GrabCut, iterated.
# (pipeline/onboarding/grabcut_hull.py; lengths in pixels are at the stated resolutions)
method: grabcut_hull
_target_: pipeline.onboarding.masks.GrabCutHullMasks
max_frames: null        # keep at most this many frames per sequence, evenly spaced (null: all)
iterations: 3           # GrabCut -> re-carve rounds
work_max_side: 240      # working resolution (longest image side, px) for desk and hull
extrude_to_desk: true   # the hull stands on the desk: voxels under kept ones are object too
up_min_spread: 0.02     # camera x-axes spread below which `up` falls back to mean camera up
desk:
  n_views: 12           # frames used by the plane sweep (farthest viewing directions)
  sweep_below: 2.0      # sweep h from -sweep_below * field half-width ...
  sweep_above: 0.1      # ... to +sweep_above * field half-width (object origin at 0)
  below_origin: true    # a least cost above the origin is the object's own flat top (BOP
                        # origins are inside the object): take the best basin below it, if
                        # any (desk.desk_basin; false: the least cost, wherever it is)
  sweep_extent: 1.0     # swept plane patch half-size, in field half-widths
  cells_coarse: 32      # patch cells per side, coarse sweep (a wide basin)
  coarse_step_cells: 0.5  # coarse sweep step, in coarse patch cells
  cells_fine: [64, 128] # finer sweep levels (patch cells per side); the last one tilts too
  span_steps: 2.0       # a finer level sweeps +-span_steps steps of the previous level ...
  n_fine: 9             # ... in this many planes
  ncc_window: 5         # ZNCC window (patch cells) of the consistency cost
  ncc_min_std: 4.0      # windows with a flatter desk (grey levels) do not count
  tilt_deg: 2.0         # first normal tilt step; halved when no tilt improves
  tilt_rounds: 3
  tilt_min_gain: 0.03   # a tilt must lower the cost by this fraction to be taken
  tilt_cells: 64        # the tilts are tried on this sweep level (cells a side; null: the
                        # finest, 128: 4x the samples for the same tilt)
  min_contrast: 0.08    # sweep contrast below this: desk untextured, plane not used to carve
  retry_sweep_extent: 2.0  # ... unless a sweep over this wider patch reaches it (null: no retry)
  min_views: 3          # a mosaic cell needs this many frames that see it
  mosaic_extents: [1.5, 4.0]  # desk mosaics (near first, then farther ones): half-sizes in
                        # field half-widths; a farther one takes the rays that meet the desk
                        # beyond the nearer ones (over a tall object, the part of a wide one
                        # seen from low: with the near one alone, they were unknown, and the
                        # tops of standing tools and mugs were cut off the seeds)
  cells_mosaic: 192     # cells per side of the near desk mosaic
  far_cell_scale: 2.0   # a farther mosaic's cells: this many times the near one's (its 256^2
                        # cells instead of 512^2 hold the masks, at a quarter of the samples)
  gain_cells: 8192      # a mosaic's per-frame gains (lighting) from at most this many of its
                        # cells, evenly spread (null: all; a far mosaic has 250,000)
  vignetting_min: null  # the lens's vignetting (1 - a r^2), estimated on the near mosaic's desk
                        # samples, is divided out of the frames where a reaches this (null:
                        # off; on synth_hard seed 11 with effects, 0.02 cost mean IoU 0.007 on
                        # 4 sequences, on synth_hopev2 obj 4 up 0.008)
  envelope_px: 1        # desk difference tolerates this misregistration (working px)
  exclude_dilate_px: 3  # current silhouettes, dilated by this, are left out of the mosaic
  front_cos: 0.0        # a mosaic cell takes the frames of its own side of the object only
                        # (camera and cell azimuths about the origin within acos(front_cos);
                        # null: every frame); the far side sees the object in front of it
  front_min_r: 0.0      # cells within this many field half-widths of the origin: every frame
  hidden_unknown: true  # cells the current silhouettes hide from all but < min_views frames
                        # (under the object) are unknown, not filled with the object's colour
seed:
  rounds: 2             # seed/hull rounds (later ones leave the hull out of the mosaic)
  tau: 30.0             # desk difference (grey levels) above which a pixel differs ...
  window_px: 7         # ... in this fraction of a window_px box (working px):
  min_frac: 0.3         # seed where the fraction of such pixels reaches min_frac
  miss_frac: 0.5        # seed hulls: allowed misses (a soft hull; GrabCut rounds use hull.*).
                        # 0.25 (retry's first entry) where the check flags the masks: half the
                        # frames missing can let a wide can's seed hull fill the frames
                        # (synth_hopev2 obj 4 up with capture effects), yet as the default it
                        # cut synth_handal obj 2 down's hull short of the footprint rule
                        # (mean IoU 0.98 -> 0.02)
  open_px: 1            # morphological opening radius of the seeds (working px)
hull:
  coarse_extent: 1.0    # coarse grid: cube of +-coarse_extent field half-widths
  coarse_n: 40          # voxels along the coarse box's longest side
  fine_n: 64            # voxels along the refined box's longest side
  refine_pad: 1.0       # refined box = kept voxels' bounds padded by this many voxels
  tol_px: 1.0           # extra tolerance (working px) of the inside-mask test
  min_seen: 3           # a voxel needs this many frames that see it (on known pixels) ...
  min_seen_share: 0.375 # ... and this share of the sequence's frames (9 of 24) ...
  min_seen_frac: 0.0    # ... and this fraction of the frames it projects into
  miss_frac: 0.2        # allowed misses = max(min_miss, floor(miss_frac * n_seen))
  min_miss: 1
  min_component_frac: 0.2  # keep voxel blobs of >= this fraction of the largest (0: all)
  below_tol: 0.5        # keep voxels down to this many voxel sizes below the desk plane
  min_agree_iou: 0.1    # re-carved hull empty, or its silhouettes' mean IoU with the GrabCut
                        # masks it came from < this: the masks disagree, keep the previous hull
grabcut:
  max_side: 160         # GrabCut crop resolution (longest side, px)
  crop_margin: 0.15     # crop = silhouette box + this fraction of its longest side
  bg_margin_px: 6       # sure background beyond the silhouette dilated by this (crop px)
  fg_erode_px: 4        # sure foreground within the silhouette eroded by this (crop px) ...
  tau_object: 40.0      # ... where the desk difference exceeds this
  tau_desk: 12.0        # inside the silhouette, desk difference below this: probable background
  iterations: 2         # cv2.grabCut iterations
  min_component_frac: 0.1  # drop components smaller than this fraction of the largest
  fill_holes: true
  shadow_factors: [0.35, 0.55, 0.75]  # the sure background darkened by these joins GrabCut's
                        # background model (the object's shadow is the desk darkened)
  shadow_rows: 4        # ... in this many rows of the crop's width a factor (0: off)
  boundary:             # last round: the boundary placed again on a finer crop, within a band
    band_px: 2          # ... of this many px (full resolution) of the coarse one (0: off)
    max_side: 480       # finer crop's longest side (px); the built-in 320 px images: full res
    iterations: 2       # cv2.grabCut iterations
  min_sil_iou: 0.0      # last round: GrabCut mask with IoU < this vs the hull silhouette
                        # collapsed or flipped: keep the silhouette for that frame (0: off)
retry:                  # the GT-free check (conf/mask_check) flagged the masks, or no hull was
                        # found: estimate again with each of these merged over the settings
                        # above, in order, until one passes; the best-scoring masks are kept.
                        # A stricter seed hull (seed.miss_frac above); then lower desk-difference
                        # thresholds: a desk near the object's colours differs from it by
                        # little, and the seeds found only its label
  - {seed: {miss_frac: 0.25}}
  - {seed: {tau: 15.0}, grabcut: {tau_desk: 6.0, tau_object: 20.0}}
footprint:              # flat objects (pipeline/onboarding/footprint.py): GrabCut on the desk mosaic
  enabled: true
  extent: 1.0           # mosaic half-size, in field half-widths
  cells: 128            # mosaic cells per side
  core_px: 2.0          # sure object within this many cells of the origin's foot ...
  pr_fg_radius: 0.5     # ... probable object within this fraction of the mosaic half-size
  rim: 0.1              # sure desk on the outer rim (fraction of the half-size) and unseen cells
  iterations: 5         # cv2.grabCut iterations
  min_cells: 16         # a smaller footprint is no footprint
  min_hull_cover: 0.08  # start from the slab when the seed hull stands on less of the footprint
  retry_below_agree: 0.5  # seed hull's masks agree less with their re-carve (mean IoU): try
                        # again from slab + seed hull, keep the more consistent of the two
  height: 0.05          # slab height, in field half-widths (the GrabCut rounds then refine it)
