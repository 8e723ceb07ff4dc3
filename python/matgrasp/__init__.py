"""matgrasp: grasp planning for known objects from the medial axis transform.

After Przybylski, Asfour and Dillmann, "A Skeleton-Based Approach to Grasp Known Objects
with a Humanoid Robot" (Humanoids 2012). Units are metres and radians throughout.
"""

from matgrasp._core import MeshError, SphereGrid, TriangleMesh, MeshReport, MedialAxis, SurfaceSamples
from matgrasp.mesh import load_mesh, validate_mesh, sample_surface, points_inside, closest_points
from matgrasp.medial import medial_axis
from matgrasp.candidates import local_symmetry, candidate_grasps, CLASS_NAMES
from matgrasp.hand import HandModel, load_hand, bundled_hands
from matgrasp.quality import grasp_quality, epsilon_from_wrenches
from matgrasp.grasp_test import test_grasps, GraspTestResults

from matgrasp.graspset import GraspSet
from matgrasp.planner import plan_grasps
from matgrasp.fingerprint import mesh_hash

__version__ = "0.1.0"

__all__ = [
    "MeshError", "TriangleMesh", "MeshReport", "SurfaceSamples", "MedialAxis", "SphereGrid",
    "load_mesh", "validate_mesh", "sample_surface", "points_inside", "closest_points",
    "medial_axis", "local_symmetry", "candidate_grasps", "CLASS_NAMES",
    "HandModel", "load_hand", "bundled_hands",
    "grasp_quality", "epsilon_from_wrenches",
    "test_grasps", "GraspTestResults",
    "GraspSet", "plan_grasps", "mesh_hash",
]
