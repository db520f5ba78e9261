"""The onboarding masks (stage ``onboard_masks`` -> ``fit_gaussians``).

``outputs/<ds>/onboarding_masks/obj_XXXXXX_<side>/NNNNNN.png``: one 8-bit PNG per onboarding
frame, 255 = object, 0 = not, in the pixels of the frame's ideal camera; read back as object
where the value is above 127. The sequence's ``iou.json`` (written last: the unit is done)
is ``pipeline.onboarding.masks``'.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from pipeline.bop import io
from pipeline.utils.files import FileFormatError
from pipeline.utils.inputs import note_input


def write_onboarding_mask(path: str | Path, mask: np.ndarray) -> Path:
    """Write bool [H, W] as 0 / 255 (atomic)."""
    return io.write_mask(path, mask)


def read_onboarding_mask(path: str | Path) -> np.ndarray:
    """bool [H, W] of an onboarding mask PNG; ``FileFormatError`` when it is missing."""
    p = Path(path)
    m = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
    note_input(p)
    if m is None:
        raise FileFormatError(f"onboarding mask not found: {p} (run "
                              "`python -m stages.onboard_masks` or set "
                              "fit.masks=gt)")
    return m > 127
