# The GT-free check of the onboarding masks (pipeline/onboarding/quality.py), from the images
# and poses alone: per frame, how much of its mask falls inside the visual hull carved from the
# other frames' masks, and how much of that hull's silhouette it covers. A frame scoring under
# `frame_threshold` is flagged (named in a warning; the fit leaves it out); a sequence scoring
# under `threshold` is estimated again; one with too few good frames left (`min_good_share`) or
# whose score stays under `drop_below` after the retries is flagged as a whole, and the fit
# leaves it out while the object's other sequence passes.
_target_: pipeline.onboarding.quality.QualityCheck
enabled: true
threshold: 0.975        # sequence score (inside - area_cv_weight * area_cv) under this: the
                        # masks are estimated again with onboard_masks.retry's settings (set on
                        # synth_hard seed 11 without
                        # effects: its 5 sequences under IoU 0.8 scored <= 0.970, its others
                        # >= 0.983; with effects, seeds 31-33 (then held out): both sequences under
                        # 0.8 score <= 0.932, the others >= 0.977)
drop_below: 0.935       # a sequence still scoring under this after the retries is left out as a
                        # whole (between it and `threshold`: only its flagged frames are). Set
                        # with capture effects on synth_hard seeds 11 and 31-33 and the built-in
                        # datasets: sequences under mean IoU 0.8 scored <= 0.932, those over 0.84
                        # >= 0.941 (0.975 left out whole sequences at IoU 0.89-0.93, their good
                        # frames with them); seeds 41-43 held out
frame_threshold: 0.9    # a frame scoring min(inside, cover / neighbours' cover) under this:
                        # flagged (left out of the fit). Set on synth_hard seed 11 and
                        # synth_hopev2, capture effects on: of seed 11's 8 frames under IoU
                        # 0.8, 6 flagged, with 13 others (0.85: 5 with 7); seeds 41-43 held out
cover_neighbours: 4     # neighbours: the frames whose cameras look from the nearest directions
border_max: 0.02        # a frame whose mask runs along more of the image border: flagged (an
                        # onboarding video frames its object; a mask there took the desk in)
min_good_share: 0.5     # a sequence with fewer good frames than this share: flagged, left out
work_max_side: 320      # masks and images shrunk to this longest side (px) for the check (160
                        # flagged thin tools, a few px wide there, that their hull then lost)
coarse_n: 32            # coarse grid (voxels on the longest side of +-field half-width) ...
fine_n: 64              # ... then the fine grid over the kept voxels' box
tol_px: 1.0             # a voxel centre within this many px of a mask is inside it
footprint: false        # true: also within the voxel's projected radius (a looser hull)
miss_frac: 0.15         # a voxel may fall outside this fraction of the masks that see it ...
min_miss: 1             # ... and at least this many
min_seen_share: 0.5     # a voxel needs this share of the frames to see it
area_cv_weight: 0.1     # weight of the spread of mask area / hull silhouette area over frames
band_px: 3              # colour separability: bands this wide (working px) in / out the mask
bins: 8                 # ... histogram bins a channel
clip_below: 0.9         # a frame with less of its mask than this inside the hull of the other
                        # frames has its mask cut to that hull (kept where the score gains;
                        # 0: off): one frame that ran onto the desk among good ones ...
clip_max_share: 0.125   # ... as long as at most this share of the frames leak (3 of 24); more:
                        # the sequence's fault, left to the check to flag
