"""The oracle segmenter: GT visible masks as proposals (an upper bound isolating matching).

It reads ``mask_visib`` of every GT instance of the image through ``ctx.dataset``
(``pipeline.bop.dataset.BopDataset.read_mask(scene_id, im_id, gt_id, visib=True,
undistort=False)``: raw pixels, like the test image the stages read). Instances whose
visible mask is empty are skipped (the BOP toolkit skips
them too); ``min_visib_fract`` can drop barely visible ones. Score = 1 for every proposal.
The same size filters as the other segmenters apply, so the oracle bounds exactly what a
perfect segmenter could pass on.
"""

from __future__ import annotations

import numpy as np

from pipeline.formats.proposals import Proposals
from pipeline.models.segmenters.base import ImageContext, Segmenter, size_filter


class OracleSegmenter(Segmenter):
    name = "oracle"
    reads_gt = True

    def __init__(
        self,
        *,
        min_visib_fract: float,
        apply_size_filter: bool,
        min_box_frac: float,
        min_mask_frac: float,
        device: str = "cpu",
    ) -> None:
        """
        Args:
            min_visib_fract: skip GT instances with ``visib_fract`` below this (0 keeps all).
            apply_size_filter: apply the CNOS box / mask size filters to the GT masks.
            min_box_frac: CNOS box filter, box area fraction must exceed min_box_frac ** 2.
            min_mask_frac: CNOS mask filter, mask area fraction must exceed this.
            device: ignored (reads files only).
        """
        self.min_visib_fract = float(min_visib_fract)
        self.apply_size_filter = bool(apply_size_filter)
        self.min_box_frac = float(min_box_frac)
        self.min_mask_frac = float(min_mask_frac)

    def propose(self, image: np.ndarray, ctx: ImageContext) -> Proposals:
        if ctx.dataset is None:
            raise ValueError("segmentor=oracle needs the dataset (GT masks) in "
                             "ImageContext.dataset")
        H, W = image.shape[:2]
        masks = []
        for inst in ctx.dataset.gt(ctx.scene_id, ctx.im_id):
            info = inst.info or {}
            if float(info.get("visib_fract", 1.0)) < self.min_visib_fract:
                continue
            m = np.asarray(ctx.dataset.read_mask(ctx.scene_id, ctx.im_id, inst.gt_id, visib=True,
                                                 undistort=False), dtype=bool)
            if m.shape != (H, W):
                raise ValueError(f"oracle: GT mask of scene {ctx.scene_id} image {ctx.im_id} "
                                 f"gt {inst.gt_id} is {m.shape}, the image is {(H, W)}")
            if m.any():
                masks.append(m)
        if not masks:
            return Proposals.empty(H, W)
        props = Proposals.from_masks(np.stack(masks), np.ones(len(masks), np.float32))
        if self.apply_size_filter:
            props = size_filter(props, self.min_box_frac, self.min_mask_frac)
        return props
