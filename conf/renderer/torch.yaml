# Pure-PyTorch EWA rasterizer (CPU or GPU; pinhole and equidistant fisheye).
backend: torch
_target_: pipeline.gaussians.rasterize.TorchRasterizer
eps2d: 0.3               # low-pass added to the 2D covariance (px^2), as gsplat
near_plane: 0.01         # mm
far_plane: 1.0e10        # mm: Gaussians outside (near_plane, far_plane) camera z are culled
tile_size: 16            # tile side (px) of the tiled compositor
max_chunk_elems: 16777216  # pixel x Gaussian pairs blended at once (memory bound)
compositor: sparse       # sparse (fastest on the CPU) | tiled | dense (reference, tests only)
