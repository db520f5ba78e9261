# gsplat (CUDA only; pip extra `gsplat`), classic EWA mode.
backend: gsplat
eps2d: 0.3
near_plane: 0.01
tile_size: 16            # torch fall-back settings, unused by gsplat
max_chunk_elems: 16777216
compositor: sparse       # torch fall-back setting, unused by gsplat
