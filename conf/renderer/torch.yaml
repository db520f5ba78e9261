# Pure-PyTorch EWA rasterizer (CPU or GPU; pinhole and equidistant fisheye).
backend: torch
eps2d: 0.3               # low-pass added to the 2D covariance (px^2), as gsplat
near_plane: 0.01         # mm
tile_size: 16
max_chunk_elems: 16777216  # pixel x Gaussian pairs blended at once (memory bound)
compositor: sparse       # sparse (fastest on the CPU) | tiled | dense (reference, tests only)
