"""Descriptor inputs: masked, box-cropped, longest-side-resized, padded square crops.

Two styles (``descriptor.crop_style``), both returning crops in [0, 1] (the descriptor
normalises them) and their crop masks:

``cnos`` (the default: CNOS bfa5a25 ``src/model/dinov2.py`` ``process_rgb_proposals`` and
``src/utils/bbox_utils.py`` ``CropResizePad``; its template loader ``src/dataloader/bop.py``):

- a proposal is masked *after* DINOv2's ImageNet normalisation, so outside its mask and in the
  padding it carries 0 in normalised space: the ImageNet mean colour ``CNOS_PROPOSAL_FILL``
  (0.485, 0.456, 0.406) in [0, 1], whatever ``fill`` is;
- its box is CNOS's inclusive integer box ``(x1, y1, x2, y2) = (x, y, x + w - 1, y + h - 1)``
  (``w = max col - min col + 1``), sliced as ``image[y1:y2, x1:x2]``: the last row and column
  of the box are left out, as CNOS's slicing does;
- a template (``template=True``) is masked *before* normalisation with ``fill`` (CNOS: black,
  its HOT3D loader grey) and sliced with PIL's exclusive box ``image[y:y + h, x:x + w]``
  (``Image.getbbox``: nothing left out); its padding is ``fill`` too;
- resize: ``F.interpolate(scale_factor=s)`` in nearest mode, s = ``size / max(box w, box h)``
  (box w = x2 - x1) as torch computes it for an integer tensor: float32(1 / max) * size;
  output ``int(h_in * s)`` x ``int(w_in * s)``, output row i reads input row
  ``min(floor(i * float32(1 / s)), h_in - 1)`` (PyTorch's nearest rule), columns alike;
- pad to ``size`` (top = max((size - h') // 2, 0), the rest at the bottom; left likewise)
  unless h' = w', then CNOS's second nearest resize by size / h' (a no-op after padding);
- the crop mask goes through the same indices (nearest: exact 0 / 1).
  Where CNOS would fail (a side resized to 0 px, or a square crop its second resize leaves at
  size - 1 px), a side of 1 px is kept, or the last row / column padded.

``project`` (the project's earlier way, kept for comparison): pixels outside the mask set to
``fill`` before normalisation, the box ``[x, y, w, h]`` kept whole, resized bilinearly (cv2) so
that its longest side is ``size`` (scale s = size / max(w, h), new size round(w s) x round(h s),
at least 1), padded with ``fill``, centred (left = (size - w') // 2); the crop mask resized
bilinearly, > 0.5.
"""

from __future__ import annotations

import cv2
import numpy as np

CROP_STYLES = ("cnos", "project")
# 0 after DINOv2's ImageNet normalisation: what CNOS's proposals carry outside their mask
CNOS_PROPOSAL_FILL = (0.485, 0.456, 0.406)


def _nearest_index(n_in: int, scale: float, n_out: int | None = None) -> np.ndarray:
    """PyTorch's nearest rule for ``F.interpolate(scale_factor=scale)``: int64 [n_out] source
    indices (``n_out`` default ``int(n_in * scale)``, at least 1)."""
    if n_out is None:
        n_out = max(1, int(n_in * scale))
    inv = np.float32(1.0 / scale)
    idx = np.floor(np.arange(n_out, dtype=np.float32) * inv).astype(np.int64)
    return np.minimum(idx, n_in - 1)


def cnos_crop_index(boxes: np.ndarray, size: int, height: int, width: int,
                    template: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """CNOS's crop as gathers (module doc): int64 rows [B, size] and cols [B, size], the image
    row / column each crop pixel reads, -1 in the padding (a box outside the image: all -1).

    ``boxes`` [B, 4] xywh (BOP: ``w = max col - min col + 1``); ``template``: PIL's exclusive
    box (CNOS's templates) instead of the inclusive box of its proposals."""
    boxes = np.asarray(boxes, np.float64).reshape(-1, 4)
    rows = np.full((len(boxes), size), -1, np.int64)
    cols = np.full((len(boxes), size), -1, np.int64)
    cut = 0 if template else 1
    for i, (x, y, w, h) in enumerate(boxes):
        x1, y1 = int(np.floor(x)), int(np.floor(y))
        x2, y2 = int(np.floor(x + w)) - cut, int(np.floor(y + h)) - cut
        bw, bh = x2 - x1, y2 - y1
        sx0, sy0, sx1, sy1 = max(0, x1), max(0, y1), min(width, x2), min(height, y2)
        if max(bw, bh) <= 0 or sx1 <= sx0 or sy1 <= sy0:
            continue
        # CNOS: ``target_max / box_sizes.max()``, which torch computes as reciprocal * size
        scale = float((np.float32(1.0) / np.float32(max(bw, bh))) * np.float32(size))
        ri = sy0 + _nearest_index(sy1 - sy0, scale)
        ci = sx0 + _nearest_index(sx1 - sx0, scale)
        for idx, out in ((ri, rows), (ci, cols)):
            n = len(idx)
            if len(ri) != len(ci):  # CNOS pads (its aspect ratio differs from the target's)
                lead = max((size - n) // 2, 0)
                out[i, lead:lead + min(n, size)] = idx[:size]
            else:  # square: CNOS's second resize by size / n
                second = idx[_nearest_index(n, size / n)][:size]
                out[i, :len(second)] = second
    return rows, cols


def _cnos_crops(image: np.ndarray, masks: np.ndarray, boxes: np.ndarray, size: int,
                fill: int, template: bool) -> tuple[np.ndarray, np.ndarray]:
    H, W = image.shape[:2]
    rows, cols = cnos_crop_index(boxes, size, H, W, template)
    bg = (np.full(3, np.float32(fill) / np.float32(255.0), np.float32) if template
          else np.asarray(CNOS_PROPOSAL_FILL, np.float32))
    b = len(masks)
    crops = np.empty((b, size, size, 3), np.float32)
    cmasks = np.zeros((b, size, size), bool)
    for i in range(b):
        r, c = rows[i], cols[i]
        inside = (r >= 0)[:, None] & (c >= 0)[None, :]
        rr, cc = np.maximum(r, 0)[:, None], np.maximum(c, 0)[None, :]
        m = masks[i][rr, cc] & inside
        crops[i] = np.where(m[..., None], image[rr, cc] / np.float32(255.0), bg)
        cmasks[i] = m
    return np.ascontiguousarray(crops.transpose(0, 3, 1, 2)), cmasks


def make_crops(
    image: np.ndarray,  # uint8 [H, W, 3] or [H, W]
    masks: np.ndarray,  # bool [B, H, W]
    boxes: np.ndarray,  # float [B, 4] xywh
    size: int = 224,
    apply_mask: bool = True,
    fill: int = 0,
    style: str = "cnos",
    template: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Returns crops float32 [B, 3, size, size] in [0, 1] and crop masks bool [B, size, size]
    (module doc: ``style`` cnos or project; ``template``: the crop of a template, which CNOS
    makes differently from a proposal's; ``fill`` (0-255): the project's background and
    padding, CNOS's for templates; ``apply_mask`` False: the project style without masking)."""
    if not 0 <= int(fill) <= 255:
        raise ValueError(f"crop fill {fill}: expected a grey value 0..255")
    if style not in CROP_STYLES:
        raise ValueError(f"descriptor.crop_style={style!r}: expected one of {CROP_STYLES}")
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=2)
    if style == "cnos":
        if not apply_mask:
            raise ValueError("crop_style cnos always masks its crops")
        return _cnos_crops(image, np.asarray(masks, bool), boxes, size, fill, template)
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


def make_crops_torch(image, masks, boxes: np.ndarray, size: int = 224, fill: int = 0,
                     style: str = "cnos", template: bool = False):
    """``make_crops`` for tensors on any device (the GPU path), one batched gather.

    ``style`` cnos: the indices of ``cnos_crop_index`` gathered on the device (equal to
    ``make_crops``, nearest neighbour). ``style`` project:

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

    if style not in CROP_STYLES:
        raise ValueError(f"descriptor.crop_style={style!r}: expected one of {CROP_STYLES}")
    if image.ndim == 2:
        image = image[..., None].expand(-1, -1, 3)
    dev = image.device
    H, W = image.shape[:2]
    b = masks.shape[0]
    if style == "cnos":
        r, c = (torch.from_numpy(a).to(dev) for a in cnos_crop_index(
            np.asarray(boxes).reshape(-1, 4), size, H, W, template))
        inside = (r >= 0)[:, :, None] & (c >= 0)[:, None, :]  # [B, S, S]
        flat = r.clamp_min(0)[:, :, None] * W + c.clamp_min(0)[:, None, :]
        bidx = torch.arange(b, device=dev)[:, None, None]
        m = masks.reshape(b, H * W)[bidx, flat] & inside
        px = image.reshape(H * W, 3)[flat].float() / 255.0  # [B, S, S, 3]
        bg = (torch.full((3,), float(np.float32(fill) / np.float32(255.0)), device=dev)
              if template else torch.tensor(CNOS_PROPOSAL_FILL, device=dev))
        crop = torch.where(m[..., None], px, bg)
        return crop.permute(0, 3, 1, 2).contiguous(), m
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
