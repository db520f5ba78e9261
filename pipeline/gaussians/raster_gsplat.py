"""gsplat back-end (CUDA only; ``gsplat`` is an optional extra, imported on first use).

Calls ``gsplat.rasterization`` (1.5) in its classic EWA mode with the same conventions as
``raster_torch``: ``eps2d`` low-pass, ``render_mode="RGB+ED"`` (expected depth), SH evaluated by
gsplat from ``sh_degree`` and ``camera_model="pinhole" | "fisheye"`` (equidistant). gsplat puts
pixel centres at half-integers, this pipeline at integers, so ``cx, cy`` are shifted by +0.5.
"""

from __future__ import annotations

import torch

from pipeline.bop.camera import Camera


def gsplat_Ks(camera: Camera, n: int, device: torch.device) -> torch.Tensor:
    """[n, 3, 3] intrinsics in gsplat's pixel convention (centre of pixel (0, 0) at (0.5, 0.5))."""
    K = torch.tensor([[camera.fx, 0.0, camera.cx + 0.5], [0.0, camera.fy, camera.cy + 0.5],
                      [0.0, 0.0, 1.0]], dtype=torch.float32, device=device)
    return K[None].expand(n, 3, 3).contiguous()


def rasterize_gsplat(
    means: torch.Tensor,       # [N, 3]
    quats: torch.Tensor,       # [N, 4]
    scales: torch.Tensor,      # [N, 3]
    opacities: torch.Tensor,   # [N]
    sh: torch.Tensor,          # [N, K, 3]
    sh_degree: int,
    viewmats: torch.Tensor,    # [C, 4, 4]
    camera: Camera,
    background: torch.Tensor,  # [3]
    eps2d: float = 0.3,
    near_plane: float = 0.01,
    far_plane: float = 1e10,
    packed: bool = False,
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, dict]:
    """RGB [C, H, W, 3], alpha [C, H, W, 1], expected depth [C, H, W, 1] and gsplat's meta."""
    if not means.is_cuda:
        raise RuntimeError("renderer backend 'gsplat' needs CUDA tensors; use renderer=torch "
                           "on the CPU (device=cpu)")
    try:
        import gsplat
    except ImportError as e:  # optional extra
        raise ImportError("renderer=gsplat needs the gsplat package: pip install "
                          "'gfreedet-pipeline[gsplat]' (gsplat>=1.5), or use renderer=torch") from e
    C = viewmats.shape[0]
    render, alpha, meta = gsplat.rasterization(
        means, quats, scales, opacities, sh, viewmats, gsplat_Ks(camera, C, means.device),
        camera.width, camera.height, near_plane=near_plane, far_plane=far_plane, eps2d=eps2d,
        sh_degree=sh_degree, packed=packed, backgrounds=background[None].expand(C, 3),
        render_mode="RGB+ED", rasterize_mode="classic",
        camera_model="pinhole" if camera.model == "pinhole" else "fisheye")
    return render[..., :3], alpha, render[..., 3:4], meta
