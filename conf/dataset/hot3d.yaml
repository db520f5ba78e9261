# Real HOT3D (BOP-H3): 33 objects; Quest3 gray fisheye 1280x1024 (gray1, gray2) and Aria
# fisheye RGB 1408x1408 (rgb, gray1, gray2), FISHEYE624 cam_model entries, per-modality files.
# Test GT is private; BOP 2024 ships HOT3D training clips *with* GT, in the split folders
# train_quest3 / train_aria (scenewise). Local scoring reads train_quest3 by default
# (dataset.split=train_aria for Aria: rgb first, then gray1). Onboarding is gray Quest3
# (unconfirmed folder name: check your download; override dataset.onboarding_split).
name: hot3d
kind: real
root: ${oc.env:BOP_ROOT,/data/bop}/hot3d
split: train_quest3
modalities: [rgb, gray1]
image_ext: jpg
color: gray
crop_fill: 0                      # grey (0-255) outside the mask in descriptor crops; 0 = black (CNOS).
                                  # synth_hot3d demo, CAD templates, classical descriptor, AP 0 -> 128:
                                  # oracle proposals 20.3 -> 28.1, classical proposals 12.9 -> 9.9
                                  # (10 images, 32 GT): mixed, so black stays the default
camera_model: equidistant
targets_file: test_targets_bop24.json
onboarding_split: object_ref_quest3_static
onboarding_modalities: [gray1]
