"""Descriptor inputs: masked, box-cropped, longest-side-resized, padded square crops.

For each proposal (CNOS ``CropResizePad``): pixels outside its mask are set to 0 (black), the
image is cropped to the proposal's box ``[x, y, w, h]``, resized (bilinear) so that its longest
side is ``size`` (scale s = size / max(w, h), new size round(w s) x round(h s), at least 1),
and padded with zeros to ``size x size``, centred (left = (size - w') // 2). The crop's mask
goes through the same steps (resized bilinearly, > 0.5).
"""

from __future__ import annotations

import cv2
import numpy as np


def make_crops(
    image: np.ndarray,  # uint8 [H, W, 3] or [H, W]
    masks: np.ndarray,  # bool [B, H, W]
    boxes: np.ndarray,  # float [B, 4] xywh
    size: int = 224,
    apply_mask: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Returns crops float32 [B, 3, size, size] in [0, 1] and crop masks bool [B, size, size]."""
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=2)
    H, W = image.shape[:2]
    b = len(masks)
    crops = np.zeros((b, 3, size, size), np.float32)
    cmasks = np.zeros((b, size, size), bool)
    for i in range(b):
        x, y, w, h = (int(round(float(v))) for v in boxes[i])
        x0, y0 = max(0, x), max(0, y)
        x1, y1 = min(W, x + max(w, 1)), min(H, y + max(h, 1))
        if x1 <= x0 or y1 <= y0:
            continue
        m = masks[i, y0:y1, x0:x1]
        patch = image[y0:y1, x0:x1]
        if apply_mask:
            patch = patch * m[..., None]
        ch, cw = y1 - y0, x1 - x0
        s = size / max(ch, cw)
        nw, nh = max(1, min(size, int(round(cw * s)))), max(1, min(size, int(round(ch * s))))
        rp = cv2.resize(np.ascontiguousarray(patch), (nw, nh), interpolation=cv2.INTER_LINEAR)
        rm = cv2.resize(m.astype(np.float32), (nw, nh), interpolation=cv2.INTER_LINEAR) > 0.5
        top, left = (size - nh) // 2, (size - nw) // 2
        crops[i, :, top:top + nh, left:left + nw] = rp.transpose(2, 0, 1) / np.float32(255.0)
        cmasks[i, top:top + nh, left:left + nw] = rm
    return crops, cmasks


def to_model_image(image: np.ndarray, color: str) -> np.ndarray:
    """The uint8 [H, W, 3] image a model gets: ``color == "gray"`` (HOT3D: gray onboarding)
    converts RGB to gray (ITU-R 601 luma, as cv2) and repeats it to 3 channels; ``rgb`` keeps
    RGB (a gray image is repeated)."""
    if color not in ("rgb", "gray"):
        raise ValueError(f"dataset.color={color!r}: expected rgb or gray")
    if image.ndim == 3 and color == "gray":
        image = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=2)
    return np.ascontiguousarray(image)
