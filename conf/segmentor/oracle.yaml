# GT visible masks as proposals: an upper bound that isolates matching quality
name: oracle
_target_: pipeline.models.segmenters.oracle.OracleSegmenter
min_visib_fract: 0.0
apply_size_filter: true
min_box_frac: 0.05
min_mask_frac: 3.0e-4
