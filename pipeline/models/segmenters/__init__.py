"""Segmenters: class-agnostic object proposals for a test image.

``sam`` (segment-anything AMG), ``fastsam`` (ONNX Runtime), ``classical`` (weight-free
selective search on Felzenszwalb regions), ``oracle`` (GT visible masks). Model back-ends import
their heavy dependencies lazily, inside their constructors.
"""

from pipeline.models.segmenters.base import ImageContext, Segmenter, size_filter

__all__ = ["ImageContext", "Segmenter", "size_filter"]
