"""BOP datasets: cameras, file formats (``io``) and read access (``dataset``)."""

from pipeline.bop.camera import Camera, Fisheye624, transform_points, undistort_image
from pipeline.bop.dataset import BopDataset, BopScene, GtInstance

__all__ = ["BopDataset", "BopScene", "Camera", "Fisheye624", "GtInstance", "transform_points",
           "undistort_image"]
