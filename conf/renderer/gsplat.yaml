# gsplat (CUDA only; pip extra `gsplat`), classic EWA mode.
backend: gsplat
_target_: pipeline.gaussians.rasterize.GsplatRasterizer
eps2d: 0.3
near_plane: 0.01         # mm
far_plane: 1.0e10        # mm
packed: false            # gsplat's packed mode
