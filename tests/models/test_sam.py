"""SAM: official-format state dicts of random networks through the real loader (ViT-B with an
AMG forward, ViT-H build + strict load only)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pipeline.models.checkpoints import MissingCheckpointError
from pipeline.models.random_checkpoints import sam_random_state
from pipeline.models.segmenters.base import ImageContext
from pipeline.models.segmenters.sam import SamSegmenter, load_sam


@pytest.fixture(scope="module")
def vit_b_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("sam") / "sam_vit_b_01ec64.pth"
    torch.save(sam_random_state("vit_b"), path)
    return path


def test_vit_b_loader_equals_library_loader_and_amg_runs(vit_b_file):
    from segment_anything import sam_model_registry

    ours = load_sam("vit_b", str(vit_b_file))
    lib = sam_model_registry["vit_b"](checkpoint=str(vit_b_file))  # the library's own path
    ref = lib.state_dict()
    for k, v in ours.state_dict().items():
        assert torch.equal(v, ref[k]), k
    assert torch.equal(ours.pixel_mean, lib.pixel_mean) and torch.equal(ours.pixel_std,
                                                                        lib.pixel_std)
    seg = SamSegmenter(str(vit_b_file), model_type="vit_b", points_per_side=2,
                       points_per_batch=4, pred_iou_thresh=0.0, stability_score_thresh=0.0,
                       resize_width=160, min_box_frac=0.0, min_mask_frac=0.0)
    rng = np.random.default_rng(0)
    img = rng.integers(0, 255, (120, 200, 3)).astype(np.uint8)
    props = seg.propose(img, ImageContext(1, 0))
    assert props.masks.shape[1:] == (120, 200)
    assert np.all(np.diff(props.scores) <= 0)
    for m, b in zip(props.masks, props.boxes_xywh, strict=True):
        ys, xs = np.nonzero(m)
        assert (xs.min(), ys.min()) == (b[0], b[1])


def test_vit_h_strict_load(tmp_path):
    # exact ViT-H architecture; uninitialised half-precision tensors keep the file at ~1.3 GB
    path = tmp_path / "sam_vit_h_4b8939.pth"
    torch.save(sam_random_state("vit_h", torch.float16, random=False), path)
    sam = load_sam("vit_h", str(path))
    assert len(sam.image_encoder.blocks) == 32
    assert sam.image_encoder.pos_embed.dtype == torch.float32
    assert sam.pixel_mean.flatten().tolist() == pytest.approx([123.675, 116.28, 103.53])


def test_sam_errors(tmp_path, vit_b_file):
    with pytest.raises(MissingCheckpointError, match=r"segmentor.checkpoint.*sam_vit_h_4b8939"
                       r".*dl.fbaipublicfiles.com/segment_anything"):
        load_sam("vit_h", str(tmp_path / "missing.pth"))
    with pytest.raises(RuntimeError, match="does not match SAM vit_h.*model_type"):
        load_sam("vit_h", str(vit_b_file))
    with pytest.raises(ValueError, match="model_type"):
        load_sam("vit_x", str(vit_b_file))
