"""Descriptor inputs: masked, box-cropped, longest-side-resized, padded square crops.

For each proposal (CNOS ``CropResizePad``): pixels outside its mask are set to ``fill`` (0 =
black, CNOS; a grey value for gray data with dark objects, ``descriptor.crop_fill``), the
image is cropped to the proposal's box ``[x, y, w, h]``, resized (bilinear) so that its longest
side is ``size`` (scale s = size / max(w, h), new size round(w s) x round(h s), at least 1),
and padded with ``fill`` to ``size x size``, centred (left = (size - w') // 2). The crop's mask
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
    fill: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """Returns crops float32 [B, 3, size, size] in [0, 1] and crop masks bool [B, size, size];
    ``fill`` (0-255) outside the mask and in the padding."""
    if not 0 <= int(fill) <= 255:
        raise ValueError(f"crop fill {fill}: expected a grey value 0..255")
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=2)
    H, W = image.shape[:2]
    b = len(masks)
    crops = np.full((b, 3, size, size), np.float32(fill) / np.float32(255.0), np.float32)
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
            patch = np.where(m[..., None], patch, np.uint8(fill))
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


def crop_geometry(boxes: np.ndarray, size: int, height: int, width: int) -> np.ndarray:
    """Integer crop layout per box, as ``make_crops`` computes it: int64 [B, 8] rows
    ``(x0, y0, cw, ch, nw, nh, left, top)`` (the clipped box, resized size, padding offsets);
    ``cw = 0`` for a box outside the image."""
    out = np.zeros((len(boxes), 8), np.int64)
    for i, bx in enumerate(boxes):
        x, y, w, h = (int(round(float(v))) for v in bx)
        x0, y0 = max(0, x), max(0, y)
        x1, y1 = min(width, x + max(w, 1)), min(height, y + max(h, 1))
        if x1 <= x0 or y1 <= y0:
            continue
        cw, ch = x1 - x0, y1 - y0
        s = size / max(ch, cw)
        nw, nh = max(1, min(size, int(round(cw * s)))), max(1, min(size, int(round(ch * s))))
        out[i] = (x0, y0, cw, ch, nw, nh, (size - nw) // 2, (size - nh) // 2)
    return out


def make_crops_torch(image, masks, boxes: np.ndarray, size: int = 224, fill: int = 0):
    """``make_crops`` for tensors on any device (the GPU path), one batched gather.

    Same geometry as ``make_crops`` (``crop_geometry``); bilinear interpolation written out:
    output pixel u of a crop of width nw samples the box at x = (u - left + 0.5) cw / nw - 0.5,
    taps floor(x) and floor(x) + 1 clamped to the box (cv2's border replication inside the
    cropped patch), weights 1 - f and f; likewise in y. Crop = interpolated (image * mask),
    crop mask = interpolated mask > 0.5; with a ``fill`` f, crop + f * (1 - interpolated mask)
    (interpolation is linear: the same as interpolating image * mask + f * (1 - mask)), f in
    the padding. Differences to the cv2 reference: cv2 rounds to uint8 and uses fixed-point
    weights (within 2/255; tested).

    Args:
        image: uint8 tensor [H, W, 3] (or [H, W]).  masks: bool tensor [B, H, W].
        boxes: [B, 4] xywh (numpy).
    Returns:
        crops float32 [B, 3, S, S] in [0, 1], crop masks bool [B, S, S] (on the input device).
    """
    import torch

    if image.ndim == 2:
        image = image[..., None].expand(-1, -1, 3)
    dev = image.device
    H, W = image.shape[:2]
    b = masks.shape[0]
    geo = torch.from_numpy(crop_geometry(np.asarray(boxes).reshape(-1, 4), size, H, W)).to(dev)
    x0, y0, cw, ch, nw, nh, left, top = geo.unbind(1)  # each [B]
    u = torch.arange(size, device=dev, dtype=torch.float32)
    sx = (u[None] - left[:, None] + 0.5) * cw[:, None] / nw[:, None].clamp_min(1) - 0.5
    sy = (u[None] - top[:, None] + 0.5) * ch[:, None] / nh[:, None].clamp_min(1) - 0.5
    inside_x = (u[None] >= left[:, None]) & (u[None] < (left + nw)[:, None])  # [B, S]
    inside_y = (u[None] >= top[:, None]) & (u[None] < (top + nh)[:, None])
    fx0, fy0 = torch.floor(sx), torch.floor(sy)
    wx, wy = sx - fx0, sy - fy0  # [B, S]
    hi_x, hi_y = (cw - 1).clamp_min(0)[:, None], (ch - 1).clamp_min(0)[:, None]
    ix0 = fx0.long().clamp(min=0).minimum(hi_x) + x0[:, None]
    ix1 = (fx0.long() + 1).clamp(min=0).minimum(hi_x) + x0[:, None]
    iy0 = fy0.long().clamp(min=0).minimum(hi_y) + y0[:, None]
    iy1 = (fy0.long() + 1).clamp(min=0).minimum(hi_y) + y0[:, None]
    img = image.reshape(H * W, 3).float() / 255.0
    mflat = masks.reshape(b, H * W)
    bidx = torch.arange(b, device=dev)[:, None, None]

    def tap(iy, ix):  # iy [B, S], ix [B, S] -> image*mask [B, S, S, 3], mask [B, S, S]
        flat = iy[:, :, None] * W + ix[:, None, :]
        m = mflat[bidx, flat].float()
        return img[flat] * m[..., None], m

    a00, m00 = tap(iy0, ix0)
    a01, m01 = tap(iy0, ix1)
    a10, m10 = tap(iy1, ix0)
    a11, m11 = tap(iy1, ix1)
    wx_, wy_ = wx[:, None, :], wy[:, :, None]  # [B, 1, S], [B, S, 1]
    w00, w01 = (1 - wy_) * (1 - wx_), (1 - wy_) * wx_
    w10, w11 = wy_ * (1 - wx_), wy_ * wx_
    crop = (a00 * w00[..., None] + a01 * w01[..., None] + a10 * w10[..., None]
            + a11 * w11[..., None])
    cm = m00 * w00 + m01 * w01 + m10 * w10 + m11 * w11
    inside = inside_y[:, :, None] & inside_x[:, None, :] & (cw > 0)[:, None, None]
    f = float(fill) / 255.0
    if f:
        crop = torch.where(inside[..., None], crop + f * (1.0 - cm)[..., None],
                           torch.full_like(crop, f))
    else:
        crop = crop * inside[..., None]
    return crop.permute(0, 3, 1, 2).contiguous(), (cm > 0.5) & inside
