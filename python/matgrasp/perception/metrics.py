"""Pose error measures, symmetry-aware, as the BOP benchmark defines them (Hodan et al.,
"BOP Challenge 2020 on 6D Object Localization", ECCV Workshops 2020; bop_toolkit's
pose_error.py) and the older ADD-S of Hinterstoisser et al. (ACCV 2012)."""

from __future__ import annotations

import numpy as np

# BOP's MSSD thresholds: 0.05 .. 0.50 of the object's diameter
MSSD_THRESHOLDS = np.arange(0.05, 0.501, 0.05)


def _apply(pose, points):
    return points @ pose[:3, :3].T + pose[:3, 3]


def centroid_error(pose_est, pose_gt, centroid) -> float:
    """Distance (m) between the object's volume centroid under the two poses: a translation
    error that does not depend on the choice of object origin nor on symmetry about it."""
    c = np.asarray(centroid, dtype=float)
    return float(np.linalg.norm(_apply(pose_est, c[None]) - _apply(pose_gt, c[None])))


def add_s(pose_est, pose_gt, points) -> float:
    """Mean over model points of the distance to the closest model point of the other pose (m)."""
    from matgrasp.perception.symmetry import nearest_distances

    return float(nearest_distances(_apply(pose_est, points), _apply(pose_gt, points)).mean())


def mssd(pose_est, pose_gt, points, symmetry) -> float:
    """Maximum symmetry-aware surface distance (m): the largest vertex displacement, minimised
    over the object's symmetry transforms (continuous ones sampled every 5 degrees)."""
    gt = _apply(pose_gt, points)
    best = np.inf
    for s in symmetry.transforms():
        e = np.max(np.linalg.norm(_apply(pose_est @ s, points) - gt, axis=1))
        best = min(best, float(e))
    return best


def mssd_recall(errors, diameter: float) -> float:
    """BOP's average recall: the fraction of errors below each threshold x diameter, averaged
    over the thresholds 0.05..0.5."""
    e = np.asarray(errors, dtype=float)
    if len(e) == 0:
        return float("nan")
    return float(np.mean([(e < t * diameter).mean() for t in MSSD_THRESHOLDS]))
