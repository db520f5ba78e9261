"""DINOv2 through timm: random state dicts IN THE OFFICIAL KEY LAYOUT, written to a file and
read back through the real loader; ViT-S forward checked against a plain-torch reference
implementation of the DINOv2 forward computed from the official state dict itself."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from pipeline.models.checkpoints import MissingCheckpointError
from pipeline.models.descriptors.dinov2 import (
    DINOV2_ARCHS,
    Dinov2Descriptor,
    convert_official_state_dict,
    load_dinov2,
)
from pipeline.models.random_checkpoints import dinov2_layout, dinov2_random_state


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
    n = t.shape[1]
    depth = 1 + max(int(k.split(".")[1]) for k in sd if k.startswith("blocks."))
    for i in range(depth):
        p = f"blocks.{i}."
        h = F.layer_norm(t, (d,), sd[p + "norm1.weight"], sd[p + "norm1.bias"], eps=1e-6)
        qkv = F.linear(h, sd[p + "attn.qkv.weight"], sd[p + "attn.qkv.bias"])
        q, k, v = qkv.reshape(b, n, 3, heads, d // heads).permute(2, 0, 3, 1, 4)
        a = ((q @ k.transpose(-2, -1)) * (d // heads) ** -0.5).softmax(-1)
        o = F.linear((a @ v).transpose(1, 2).reshape(b, n, d), sd[p + "attn.proj.weight"],
                     sd[p + "attn.proj.bias"])
        t = t + sd[p + "ls1.gamma"] * o
        h = F.layer_norm(t, (d,), sd[p + "norm2.weight"], sd[p + "norm2.bias"], eps=1e-6)
        h = F.linear(F.gelu(F.linear(h, sd[p + "mlp.fc1.weight"], sd[p + "mlp.fc1.bias"])),
                     sd[p + "mlp.fc2.weight"], sd[p + "mlp.fc2.bias"])
        t = t + sd[p + "ls2.gamma"] * h
    return F.layer_norm(t, (d,), sd["norm.weight"], sd["norm.bias"], eps=1e-6)


def test_vits14_official_file_loads_and_matches_reference_forward(tmp_path):
    sd = dinov2_random_state("dinov2_vits14")
    path = tmp_path / "dinov2_vits14_pretrain.pth"
    torch.save(sd, path)
    desc = Dinov2Descriptor(str(path), model="dinov2_vits14", batch_size=2)
    rng = np.random.default_rng(0)
    crops = rng.random((3, 3, 224, 224)).astype(np.float32)
    masks = np.zeros((3, 224, 224), bool)
    masks[:, 20:120, 30:200] = True
    cls, patches, valid = desc.describe(crops, masks)
    assert cls.shape == (3, 384) and patches.shape == (3, 256, 384) and valid.shape == (3, 256)
    torch.testing.assert_close(cls.norm(dim=-1), torch.ones(3))
    mean = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
    std = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)
    with torch.no_grad():
        ref = reference_forward(sd, (torch.from_numpy(crops) - mean) / std, heads=6)
    torch.testing.assert_close(cls, F.normalize(ref[:, 0], dim=-1), atol=2e-4, rtol=0)
    torch.testing.assert_close(patches, F.normalize(ref[:, 1:], dim=-1), atol=2e-4, rtol=0)
    # valid patches: rows 20..119 -> patch rows 2..7 fully (14 * 2 = 28 > 20 ... 8 * 14 = 112)
    v = valid[0].reshape(16, 16)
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
    with pytest.raises(MissingCheckpointError, match=r"descriptor.checkpoint.*"
                       r"dinov2_vitl14_pretrain.pth.*dl.fbaipublicfiles.com"):
        load_dinov2("dinov2_vitl14", str(tmp_path / "none.pth"))
    sd = dinov2_random_state("dinov2_vits14", fill="empty")
    del sd["blocks.3.ls1.gamma"]
    torch.save(sd, tmp_path / "broken.pth")
    with pytest.raises(RuntimeError, match="ls1.gamma"):
        load_dinov2("dinov2_vits14", str(tmp_path / "broken.pth"))
    torch.save(dinov2_random_state("dinov2_vits14", fill="empty"), tmp_path / "s.pth")
    with pytest.raises(RuntimeError, match="does not match dinov2_vitb14"):
        load_dinov2("dinov2_vitb14", str(tmp_path / "s.pth"))
