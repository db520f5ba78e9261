"""``fastsam``: FastSAM (a YOLOv8-seg network) exported to ONNX, run by ONNX Runtime.

The pipeline never imports ultralytics and never unpickles its checkpoints: FastSAM-x.pt is
exported once to ONNX (``scripts/export_fastsam_onnx.py``, docs/CHECKPOINTS.md) and this
back-end reads the ``.onnx`` file with ``onnxruntime.InferenceSession``. Pre/post-processing
(letterbox, confidence filter, NMS, mask assembly and upsampling) lives in
``pipeline.models.segmenters.yolo_seg``. The configured confidence is used as given (CNOS's
wrapper silently replaced it; we do not).

Providers: ``device=cuda`` asks for ``CUDAExecutionProvider`` (needs onnxruntime-gpu) and
fails with a clear message when it is not available; ``device=cpu`` uses the CPU provider.
Post-processing runs in torch on the same device.
"""

from __future__ import annotations

import numpy as np

from pipeline.models.checkpoints import require_checkpoint
from pipeline.models.segmenters.base import ImageContext, Proposals, Segmenter, size_filter
from pipeline.models.segmenters.yolo_seg import decode, letterbox, to_input

INPUT_NAME = "images"
OUTPUT_NAMES = ("output0", "output1")


def make_session(path: str, device: str = "cpu", intra_op_threads: int = 0):
    """An ``onnxruntime.InferenceSession`` on ``device``; checks FastSAM's I/O names."""
    import onnxruntime as ort

    avail = ort.get_available_providers()
    if device.startswith("cuda"):
        if "CUDAExecutionProvider" not in avail:
            raise RuntimeError(
                f"segmentor=fastsam with device={device}: onnxruntime has no "
                f"CUDAExecutionProvider (available: {avail}). Install onnxruntime-gpu matching "
                "your CUDA, or run with device=cpu.")
        providers = ["CUDAExecutionProvider", "CPUExecutionProvider"]
    else:
        providers = ["CPUExecutionProvider"]
    opts = ort.SessionOptions()
    if intra_op_threads:
        opts.intra_op_num_threads = int(intra_op_threads)
    sess = ort.InferenceSession(str(path), sess_options=opts, providers=providers)
    ins = [i.name for i in sess.get_inputs()]
    outs = [o.name for o in sess.get_outputs()]
    if ins != [INPUT_NAME] or tuple(outs[:2]) != OUTPUT_NAMES:
        raise RuntimeError(f"{path}: expected a YOLOv8-seg export with input {INPUT_NAME!r} and "
                           f"outputs {OUTPUT_NAMES}, got inputs {ins} outputs {outs}; re-export "
                           "with scripts/export_fastsam_onnx.py")
    return sess


class FastSamSegmenter(Segmenter):
    name = "fastsam"

    def __init__(
        self,
        checkpoint: str,
        model_name: str = "fastsam_x",
        imgsz: int = 640,
        conf: float = 0.25,
        iou: float = 0.9,
        max_det: int = 200,
        mask_threshold: float = 0.5,
        num_masks: int = 32,
        letterbox_fill: int = 114,
        intra_op_threads: int = 0,
        min_box_frac: float = 0.05,
        min_mask_frac: float = 3e-4,
        device: str = "cpu",
    ) -> None:
        """
        Args:
            checkpoint: the exported ONNX file (``FastSAM-x.onnx``).
            model_name: ``fastsam_x`` or ``fastsam_s`` (for the missing-file message only).
            imgsz: letterbox side S the graph was exported at (CNOS 640).
            conf: keep anchors whose confidence exceeds this (CNOS 0.25).
            iou: NMS IoU between boxes (CNOS 0.9).
            max_det: keep at most this many detections after NMS (CNOS 200).
            mask_threshold: a pixel is in the mask when sigmoid(logit) exceeds this.
            num_masks: mask coefficients per anchor (YOLOv8-seg: 32).
            letterbox_fill: grey value of the letterbox padding (ultralytics 114).
            intra_op_threads: ONNX Runtime CPU threads (0 = its default).
            min_box_frac: CNOS box filter, box area fraction must exceed min_box_frac ** 2.
            min_mask_frac: CNOS mask filter, mask area fraction must exceed this.
            device: ``cpu`` or ``cuda``.
        """
        path = require_checkpoint(checkpoint, "segmentor.checkpoint", model_name)
        self.session = make_session(str(path), device, intra_op_threads)
        shape = self.session.get_inputs()[0].shape
        if len(shape) == 4 and isinstance(shape[2], int) and shape[2] != imgsz:
            raise ValueError(f"{path} was exported at imgsz {shape[2]}, config segmentor.imgsz="
                             f"{imgsz}: set segmentor.imgsz={shape[2]} or re-export")
        self.imgsz = int(imgsz)
        self.conf = float(conf)
        self.iou = float(iou)
        self.max_det = int(max_det)
        self.mask_threshold = float(mask_threshold)
        self.num_masks = int(num_masks)
        self.letterbox_fill = int(letterbox_fill)
        self.min_box_frac = float(min_box_frac)
        self.min_mask_frac = float(min_mask_frac)
        self.device = "cuda" if device.startswith("cuda") else "cpu"

    def raw(self, image: np.ndarray):
        """Letterbox + graph: (output0 [1, 37, A], output1 [1, 32, S/4, S/4], Letterbox)."""
        if image.ndim == 2:
            image = np.repeat(image[..., None], 3, axis=2)
        lb_img, lb = letterbox(image, self.imgsz, self.letterbox_fill)
        out0, out1 = self.session.run(list(OUTPUT_NAMES), {INPUT_NAME: to_input(lb_img)})[:2]
        return out0, out1, lb

    def propose(self, image: np.ndarray, ctx: ImageContext) -> Proposals:
        import torch

        out0, out1, lb = self.raw(image)
        det = decode(torch.from_numpy(out0).to(self.device), torch.from_numpy(out1).to(self.device),
                     lb, conf=self.conf, iou=self.iou, max_det=self.max_det,
                     mask_threshold=self.mask_threshold, num_masks=self.num_masks)
        masks = det.masks.cpu().numpy()
        props = Proposals.from_masks(masks, det.scores.cpu().numpy())
        props = size_filter(props, self.min_box_frac, self.min_mask_frac)
        return props.select(np.argsort(-props.scores, kind="stable"))
