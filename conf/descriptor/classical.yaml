# Weight-free colour + gradient histogram descriptors (global and 16 x 16 patches)
name: classical
_target_: pipeline.models.descriptors.classical.ClassicalDescriptor
crop_size: 224
patch_size: 14
hue_bins: 12
sat_bins: 4
value_bins: 8
orient_bins: 8
layout: 4                    # spatial grid of the global layout / HOG blocks
w_colour: 1.0
w_layout: 1.0
w_hog: 1.0
valid_thresh: 0.5
batch_size: 32
