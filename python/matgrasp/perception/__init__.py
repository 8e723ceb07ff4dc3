"""Identification and 6D pose of known single-coloured objects from a stereo pair.

After Azad, Asfour and Dillmann, "Accurate Shape-based 6-DoF Pose Estimation of
Single-colored Objects" (IROS 2009), the perception stage of Przybylski et al. (Humanoids
2012, Sec. II-B): silhouette views learned offline into eigenspaces, colour segmentation and
stereo triangulation online, then refinement against both images. Needs OpenCV
(pip install opencv-contrib-python-headless). Maintainer notes: docs/perception.md.

    db = ObjectDatabase.train({"mug": mesh, ...})      # seconds per object
    db.save("objects.npz"); db = ObjectDatabase.load("objects.npz")
    for det in db.recognize(left_rgb, right_rgb, stereo_camera):
        det.name, det.pose (4, 4) in the robot frame, det.score, det.symmetry
"""

from matgrasp.perception.database import ObjectDatabase, ObjectModel, TrainOptions
from matgrasp.perception.recognition import Detection, recognize
from matgrasp.perception.segmentation import DEFAULT_HUES, Region, pair_regions, segment
from matgrasp.perception.silhouette import SilhouetteModel
from matgrasp.perception.symmetry import ObjectSymmetry, detect_symmetry

__all__ = ["ObjectDatabase", "ObjectModel", "TrainOptions", "Detection", "recognize",
           "DEFAULT_HUES", "Region", "segment", "pair_regions", "SilhouetteModel",
           "ObjectSymmetry", "detect_symmetry"]
