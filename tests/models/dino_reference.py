"""Plain-torch reference of the DINO ViT blocks, from an official state dict, and the check of
a descriptor against it: what tests/models/test_dinov2.py and test_dinov3.py share."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from pipeline.models.checkpoints import MissingCheckpointError

IMAGENET_MEAN = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
IMAGENET_STD = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)


def reference_blocks(sd: dict, t: torch.Tensor, heads: int, eps: float,
                     qkv_bias: Callable[[str], torch.Tensor] | None = None,
                     rope: Callable[[torch.Tensor], torch.Tensor] | None = None) -> torch.Tensor:
    """Tokens [B, N, D] through every ``blocks.i`` of ``sd`` (pre-norm attention + MLP with
    LayerScale, exact GELU) and the final LayerNorm. ``qkv_bias(prefix)``: the bias of the qkv
    projection (default ``attn.qkv.bias``); ``rope``: applied to q and k [B, heads, N, dh]."""
    b, n, d = t.shape
    depth = 1 + max(int(k.split(".")[1]) for k in sd if k.startswith("blocks."))
    for i in range(depth):
        p = f"blocks.{i}."
        h = F.layer_norm(t, (d,), sd[p + "norm1.weight"], sd[p + "norm1.bias"], eps=eps)
        bias = sd[p + "attn.qkv.bias"] if qkv_bias is None else qkv_bias(p)
        qkv = F.linear(h, sd[p + "attn.qkv.weight"], bias)
        q, k, v = qkv.reshape(b, n, 3, heads, d // heads).permute(2, 0, 3, 1, 4)
        if rope is not None:
            q, k = rope(q), rope(k)
        a = ((q @ k.transpose(-2, -1)) * (d // heads) ** -0.5).softmax(-1)
        o = F.linear((a @ v).transpose(1, 2).reshape(b, n, d), sd[p + "attn.proj.weight"],
                     sd[p + "attn.proj.bias"])
        t = t + sd[p + "ls1.gamma"] * o
        h = F.layer_norm(t, (d,), sd[p + "norm2.weight"], sd[p + "norm2.bias"], eps=eps)
        h = F.linear(F.gelu(F.linear(h, sd[p + "mlp.fc1.weight"], sd[p + "mlp.fc1.bias"])),
                     sd[p + "mlp.fc2.weight"], sd[p + "mlp.fc2.bias"])
        t = t + sd[p + "ls2.gamma"] * h
    return F.layer_norm(t, (d,), sd["norm.weight"], sd["norm.bias"], eps=eps)


def check_describe(desc, sd: dict, forward: Callable, heads: int, n_prefix: int,
                   rng: np.random.Generator, n: int = 3) -> torch.Tensor:
    """``desc.describe`` of random crops with a rows 20..119 / cols 30..199 mask against the
    reference ``forward(sd, x, heads)`` (L2-normalised CLS and patch tokens, unit norms);
    returns the first crop's valid patches as a [grid, grid] grid."""
    s = desc.crop_size
    crops = rng.random((n, 3, s, s)).astype(np.float32)
    masks = np.zeros((n, s, s), bool)
    masks[:, 20:120, 30:200] = True
    cls, patches, valid = desc.describe(crops, masks)
    p = desc.grid * desc.grid
    assert cls.shape == (n, desc.dim) and patches.shape == (n, p, desc.dim)
    assert valid.shape == (n, p)
    torch.testing.assert_close(cls.norm(dim=-1), torch.ones(n))
    with torch.no_grad():
        ref = forward(sd, (torch.from_numpy(crops) - IMAGENET_MEAN) / IMAGENET_STD, heads=heads)
    torch.testing.assert_close(cls, F.normalize(ref[:, 0], dim=-1), atol=2e-4, rtol=0)
    torch.testing.assert_close(patches, F.normalize(ref[:, n_prefix:], dim=-1), atol=2e-4, rtol=0)
    return valid[0].reshape(desc.grid, desc.grid)


def check_checkpoint_errors(tmp_path, load: Callable, random_state: Callable, small: str,
                            other: str, missing: str, official: str, missing_key: str) -> None:
    """A loader's three errors: a missing file of model ``missing`` names the config key, the
    official file and where to get it (``official``: a regex of both); a state dict without a
    block's key names that key as the converter calls it (``missing_key``); the state dict of
    ``small`` loaded as ``other`` says which architecture it does not match."""
    with pytest.raises(MissingCheckpointError, match=r"descriptor.checkpoint.*" + official):
        load(missing, str(tmp_path / "none.pth"))
    sd = random_state(small, fill="empty")
    del sd["blocks.3.ls1.gamma"]
    torch.save(sd, tmp_path / "broken.pth")
    with pytest.raises(RuntimeError, match=missing_key):
        load(small, str(tmp_path / "broken.pth"))
    torch.save(random_state(small, fill="empty"), tmp_path / "s.pth")
    with pytest.raises(RuntimeError, match=f"does not match {other}"):
        load(other, str(tmp_path / "s.pth"))
