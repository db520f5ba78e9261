# Built-in synthetic HANDAL-like dataset: graspable tools and kitchen objects in pinhole RGB (JPEG).
# Build: python -m stages.data dataset=synth_handal [dataset.synth.size=large]
name: synth_handal
bop_name: handal                  # in the files a user hands to the BOP toolkit: the dataset folder
                                  # (bop/handal), results and submission names (toolkit's dataset_params)
kind: synthetic
root: ${synth_dataset_root:}  # DatasetPaths.synth_dataset: <outputs_root>/<paths.bop>/<name>/<bop_name>
split: test
modalities: null
image_ext: jpg
color: rgb
camera_model: pinhole
targets_file: test_targets_bop24.json
onboarding_split: onboarding_static
onboarding_modalities: null
max_image_pixels: 50000000   # an image (or mask) with more pixels is refused from its header, before decoding
synth:
  name: ${..name}
  bop_name: ${..bop_name}
  split: ${..split}
  onboarding_split: ${..onboarding_split}
  seed: 2
  size: demo              # demo | large | tiny | h3: the entry of `sizes` merged over this block
  workers: 2              # processes rendering onboarding / test units (output unchanged)
  objects_dir: assets/objects   # scanned models (assets/objects/README.md); relative to the repository root
  objects:
    - {name: hammer, kind: hammer}
    - {name: screwdriver, kind: screwdriver}
    - {name: screwdriver_lookalike, lookalike_of: screwdriver}
    - {name: mug, kind: mug}
    - {name: spatula, kind: spatula}
    - {name: measuring_cup, kind: mug, params: {radius_mm: 38, height_mm: 70}}
  object_count: null      # more: procedural objects of fill_kinds after the list (size h3)
  fill_kinds: [hammer, screwdriver, spatula, mug]
  depth_scale: 0.1        # depth PNG value * depth_scale = mm
  jpg_quality: 95
  image_scale: 1.0       # scales every camera's image size (focal lengths follow the FOV)
  ignore_visib_fract: 0.1         # scene_gt_coco `ignore` below this visib_fract (BOP toolkit)
  targets_min_visib_fract: 0.1    # test_targets_bop19.json lists objects at least this visible
  lighting: {elevation_deg: [25, 85], ambient: [0.25, 0.5], diffuse: [0.5, 0.8], tint: 0.1}
  effects:                # capture effects (pipeline/synth/effects.py) of a phone-like RGB camera; drawn per frame from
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
    motion_blur: [0.0, 0.06]   # onboarding: exposure as a share of the camera's way to the next frame
    defocus_px: [0.3, 0.7]     # defocus: Gaussian sigma (px)
    vignetting: 0.2       # light lost at the image corners (1 - vignetting * r^2)
    exposure: 0.15        # exposure drift: std of the frames' log2 gain
    white_balance: 0.04   # white-balance drift: std of the red and blue log2 gains (colour only)
    drift_corr: 0.8       # onboarding: a frame's drift correlates this much with the previous one's
    noise_read: 1.5       # sensor noise: std sqrt(noise_read^2 + noise_shot * level) grey levels
    noise_shot: 0.1
    jpeg_quality: [80, 92]     # onboarding frames JPEG-compressed at a quality in this range
  onboarding:
    frames: 24            # per sequence (_up and _down each)
    image_ext: jpg
    write_depth: true
    fill: 0.75            # bounding-sphere diameter / image width
    elevation_deg: [20, 60]
    camera: {model: pinhole, width: 320, height: 320, fov_deg: 45, color: rgb}
  test:
    scenes: 2
    images_per_scene: 5
    empty_images_per_scene: 1     # the last image(s) of a scene hold no dataset object
    objects_per_image: [3, 5]
    duplicate_prob: 0.25          # chance per chosen object of a second instance
    distractors: [2, 4]
    occluder_prob: 0.6            # hand-held occluder in front of one object
    occluder_fraction: [0.15, 0.35]   # its place on the way from the object to the camera
    occluder_scale: 0.5           # size relative to table distractors
    hidden_per_scene: 1           # images per scene with a target hidden behind an occluder
    hidden_occluder_fraction: 0.5
    hidden_occluder_scale: 1.0
    lying_prob: 0.3
    upside_down_prob: 0.1
    spread_mm: 230                # objects lie in a disc of this radius on the table
    elevation_deg: [30, 70]
    distance_mm: [650, 850]
    look_jitter_mm: 60
    image_ext: jpg
    write_depth: true
    cameras:                      # cycled over scenes
      - {model: pinhole, width: 640, height: 480, fov_deg: 52, color: rgb}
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
      # HANDAL: 40 objects (tools, kitchen objects), 6643 test images
      # (/work/shared/REFERENCE.md, from the BOP Challenge 2024 paper's dataset table).
      # The scanned models above, then procedural objects of fill_kinds up to object_count;
      # two static onboarding sequences per object (_up, _down) as at every size; 200 test
      # images (20 scenes of 10, one empty each: the issue's minimum, not the real split's
      # count). Image scale: the demo's cameras (image_scale 1.0), not the real sensors'.
      object_count: 40
      test: {scenes: 20, images_per_scene: 10, empty_images_per_scene: 1}
