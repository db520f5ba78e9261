"""DINOv2 through timm: random state dicts IN THE OFFICIAL KEY LAYOUT, written to a file and
read back through the real loader; ViT-S forward checked against a plain-torch reference
implementation of the DINOv2 forward computed from the official state dict itself."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from pipeline.models.descriptors.dinov2 import (
    DINOV2_ARCHS,
    Dinov2Descriptor,
    convert_official_state_dict,
    load_dinov2,
)
from pipeline.models.random_checkpoints import dinov2_layout, dinov2_random_state
from tests.models.dino_reference import check_checkpoint_errors, check_describe, reference_blocks


def reference_forward(sd: dict, x: torch.Tensor, heads: int) -> torch.Tensor:
    """DINOv2 ViT forward in plain torch from the official state dict: tokens [B, 1 + P, D]
    after the final LayerNorm (eps 1e-6, exact GELU, pos_embed bicubic to the patch grid)."""
    b = x.shape[0]
    d = sd["cls_token"].shape[-1]
    t = F.conv2d(x, sd["patch_embed.proj.weight"], sd["patch_embed.proj.bias"], stride=14)
    g = t.shape[-1]
    t = t.flatten(2).transpose(1, 2)
    pe = sd["pos_embed"]
    grid = pe[:, 1:].reshape(1, 37, 37, d).permute(0, 3, 1, 2)
    grid = F.interpolate(grid, size=(g, g), mode="bicubic", align_corners=False)
    grid = grid.permute(0, 2, 3, 1).reshape(1, g * g, d)
    t = torch.cat([sd["cls_token"].expand(b, -1, -1), t], 1) + torch.cat([pe[:, :1], grid], 1)
    return reference_blocks(sd, t, heads, eps=1e-6)


def test_vits14_official_file_loads_and_matches_reference_forward(tmp_path):
    sd = dinov2_random_state("dinov2_vits14")
    path = tmp_path / "dinov2_vits14_pretrain.pth"
    torch.save(sd, path)
    desc = Dinov2Descriptor(str(path), model="dinov2_vits14", batch_size=2)
    assert (desc.crop_size, desc.grid, desc.dim) == (224, 16, 384)
    v = check_describe(desc, sd, reference_forward, 6, 1, np.random.default_rng(0))
    # valid patches: rows 20..119 -> patch rows 2..7 fully (14 * 2 = 28 > 20 ... 8 * 14 = 112)
    assert v[2:8, 3:14].all() and not v[0].any() and not v[:, 15].any()


def test_vitl14_official_layout_strict_load(tmp_path):
    # exact ViT-L/14 architecture; half-precision random tensors halve the file (~0.6 GB)
    path = tmp_path / "dinov2_vitl14_pretrain.pth"
    torch.save(dinov2_random_state("dinov2_vitl14", dtype=torch.float16, fill="empty"), path)
    model = load_dinov2("dinov2_vitl14", str(path))
    assert model.pos_embed.shape == (1, 257, 1024) and len(model.blocks) == 24
    assert all(p.dtype == torch.float32 for p in model.parameters())


@pytest.mark.parametrize("name", sorted(DINOV2_ARCHS))
def test_every_arch_key_layout_matches_timm(name):
    """Meta-device check (no memory) that the official layout converts to timm's keys."""
    import timm

    with torch.device("meta"):
        model = timm.create_model(DINOV2_ARCHS[name][0], pretrained=False, img_size=224,
                                  num_classes=0)
        sd = {k: torch.empty(s) for k, s in dinov2_layout(name).items()}
    conv = convert_official_state_dict(sd, model)
    assert "mask_token" not in conv
    model.load_state_dict(conv, strict=True, assign=True)


def test_wrong_or_missing_checkpoint(tmp_path):
    check_checkpoint_errors(tmp_path, load_dinov2, dinov2_random_state, "dinov2_vits14",
                            "dinov2_vitb14", "dinov2_vitl14",
                            r"dinov2_vitl14_pretrain.pth.*dl.fbaipublicfiles.com", "ls1.gamma")
