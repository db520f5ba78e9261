# Built-in synthetic HOT3D-like dataset: the four real HOT3D scans (puzzle toy, mouse, keyboard,
# cellphone) plus procedural mugs, seen by FISHEYE624 cameras, written with HOT3D's
# per-modality files: a Quest3-like gray scene (gray1, 16 parameters) and an Aria-like RGB
# scene (rgb, 15 parameters); gray Quest3-like onboarding (mild distortion). The test cameras'
# radial distortion (k0 0.25 / 0.30, of the order of real Aria calibrations) moves the raw box
# of an instance 4.4 px on average from its box in the ideal equidistant camera at demo size
# (pipeline.synth.verify.raw_vs_ideal_box_shift), so a raw / ideal frame mix-up cannot hide.
# Build: python -m stages.data dataset=synth_hot3d [dataset.synth.size=large]
name: synth_hot3d
bop_name: hot3d                  # in the files a user hands to the BOP toolkit: the dataset folder
                                  # (bop/hot3d), results and submission names (toolkit's dataset_params)
kind: synthetic
root: ${synth_dataset_root:}  # DatasetPaths.synth_dataset: <outputs_root>/<paths.bop>/<name>/<bop_name>
split: test
modalities: [rgb, gray1]          # per scene: the first whose scene_camera_<m>.json exists
image_ext: jpg
color: gray                       # onboarding is gray: models get gray (RGB tests converted)
crop_fill: 0                      # grey (0-255) outside the template mask and in its padding (CNOS:
                                  # 0 = black, grey on HOT3D). CNOS's proposals carry the ImageNet
                                  # mean (0 once normalised) whatever this is. synth_hot3d demo, CAD
                                  # templates, classical descriptor, with the crops before c5f1f85
                                  # (this fill on proposals too), AP 0 -> 128:
                                  # oracle proposals 20.3 -> 28.1, classical proposals 12.9 -> 9.9
                                  # (10 images, 32 GT): mixed, so black stays the default
camera_model: equidistant         # templates: ideal equidistant fisheye (test images are read raw)
targets_file: test_targets_bop24.json
onboarding_split: onboarding_static
onboarding_modalities: [gray1]
max_image_pixels: 50000000   # an image (or mask) with more pixels is refused from its header, before decoding
synth:
  name: ${..name}
  bop_name: ${..bop_name}
  split: ${..split}
  onboarding_split: ${..onboarding_split}
  seed: 3
  size: demo              # demo | large | tiny | h3: the entry of `sizes` merged over this block
  workers: 2              # processes rendering onboarding / test units (output unchanged)
  objects_dir: assets/objects   # scanned models (assets/objects/README.md); relative to the repository root
  objects:
    - {name: puzzle_toy, scan: hot3d/106957734975303.glb, up: +y}   # glTF: +y is up
    - {name: mouse, scan: hot3d/265826671143948.glb, up: +y}
    - {name: keyboard, scan: hot3d/37787722328019.glb, up: +y}
    - {name: cellphone, scan: hot3d/5462893327580.glb, up: +y}
    - {name: mug_white, kind: mug}
    - {name: mug_white_lookalike, lookalike_of: mug_white}
  object_count: null      # more: procedural objects of fill_kinds after the list (size h3)
  fill_kinds: [mug, box, can, bottle]
  depth_scale: 0.1
  jpg_quality: 95
  image_scale: 1.0       # scales every camera's image size (focal lengths follow the FOV)
  ignore_visib_fract: 0.1
  targets_min_visib_fract: 0.1
  lighting: {elevation_deg: [25, 85], ambient: [0.25, 0.5], diffuse: [0.5, 0.8], tint: 0.1}
  effects:                # capture effects (pipeline/synth/effects.py) of Quest3-like gray fisheye
                          # cameras (noisier, darker corners); drawn per frame from
                          # seeded streams of their own: the same config gives the same bytes, and
                          # the same scenes as without them
    clean: false          # false: the effects below, on by default (issue 39); true: the exact
                          # renders (what a test of the renderer or of a figure on exact edges asks for)
    parts: [onboarding, test]   # (test images: no motion blur, the dataset's own JPEG quality)
    fixed_light: true     # onboarding: the light stays put in the world (a room's lamp), not one a frame
    antialias: 3          # rays a side over each edge pixel, averaged (1: one ray a pixel)
    shadow: 0.8           # share of the direct light that the objects' cast shadows take (0: none)
    shadow_softness_deg: 2.0   # the light's angular radius: the shadows' penumbra
    shadow_rays: 4        # shadow rays a shaded point, spread over that radius
    motion_blur: [0.0, 0.08]   # onboarding: exposure as a share of the camera's way to the next frame
    defocus_px: [0.4, 0.9]     # defocus: Gaussian sigma (px)
    vignetting: 0.35       # light lost at the image corners (1 - vignetting * r^2)
    exposure: 0.2        # exposure drift: std of the frames' log2 gain
    white_balance: 0.0   # white-balance drift: std of the red and blue log2 gains (colour only)
    drift_corr: 0.8       # onboarding: a frame's drift correlates this much with the previous one's
    noise_read: 2.5       # sensor noise: std sqrt(noise_read^2 + noise_shot * level) grey levels
    noise_shot: 0.2
    jpeg_quality: [75, 90]     # onboarding frames JPEG-compressed at a quality in this range
  onboarding:
    frames: 24
    image_ext: jpg
    write_depth: false            # HOT3D ships no depth
    fill: 0.7
    elevation_deg: [20, 60]
    camera: {modality: gray1, color: gray, model: fisheye624, width: 320, height: 320,
             fov_deg: 90, k: [0.02, -0.01, 0.003, -0.0005, 0.0, 0.0], p: [2.0e-4, -1.0e-4],
             s: [3.0e-4, -1.0e-4, 2.0e-4, -1.0e-4], fy_ratio: 1.002}
  test:
    scenes: 2
    images_per_scene: 5
    empty_images_per_scene: 1
    objects_per_image: [3, 5]
    duplicate_prob: 0.0           # HOT3D holds one instance per object
    distractors: [2, 4]
    occluder_prob: 0.7
    occluder_fraction: [0.15, 0.35]   # its place on the way from the object to the camera
    occluder_scale: 0.5           # size relative to table distractors
    hidden_per_scene: 1           # images per scene with a target hidden behind an occluder
    hidden_occluder_fraction: 0.5
    hidden_occluder_scale: 1.0
    lying_prob: 0.2
    upside_down_prob: 0.1
    spread_mm: 170
    elevation_deg: [35, 75]
    distance_mm: [330, 460]
    look_jitter_mm: 50
    image_ext: jpg
    write_depth: false
    cameras:                      # cycled over scenes: Quest3-like gray, Aria-like RGB; scene ids
                                  # in HOT3D's ranges (the toolkit picks each scene's stream by id)
      - {modality: gray1, color: gray, model: fisheye624, width: 512, height: 512, fov_deg: 110,
         first_scene_id: 1288,
         k: [0.25, -0.07, 0.01, -0.001, 0.0, 0.0], p: [2.0e-4, -1.0e-4],
         s: [3.0e-4, -1.0e-4, 2.0e-4, -1.0e-4], fy_ratio: 1.002}
      - {modality: rgb, color: rgb, model: fisheye624, aria: true, width: 512, height: 512,
         first_scene_id: 3365,
         fov_deg: 120, k: [0.3, -0.09, 0.012, -0.001, 0.0, 0.0], p: [-1.5e-4, 2.0e-4],
         s: [-2.0e-4, 1.0e-4, 1.0e-4, -2.0e-4]}
  sizes:
    demo: {}
    large:
      onboarding: {frames: 48}
      test: {scenes: 6, images_per_scene: 10, empty_images_per_scene: 1}
    tiny:                         # seconds: for tests
      image_scale: 0.25
      onboarding: {frames: 3}
      test: {scenes: 2, images_per_scene: 2, empty_images_per_scene: 1}
    h3:                           # BOP-H3's object count: experiment h3_size
      # HOT3D: 33 objects (REFERENCE.md, from the BOP Challenge 2024 paper and HOT3D's page);
      # its test-image count is in neither REFERENCE.md nor the pages the search tool holds.
      # The scanned models above, then procedural objects of fill_kinds up to object_count;
      # two static onboarding sequences per object (_up, _down) as at every size; 200 test
      # images (20 scenes of 10, one empty each: the issue's minimum, not the real split's
      # count). Image scale: the demo's cameras (image_scale 1.0), not the real sensors'.
      object_count: 33
      test: {scenes: 20, images_per_scene: 10, empty_images_per_scene: 1}
