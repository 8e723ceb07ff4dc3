"""Online recognition: stereo pair -> [Detection(name, pose, score, symmetry)].

Per region pair (segmentation.pair_regions): triangulate the region centroids for a first
position; turn the camera virtually so its optical axis passes through that point (the views
were learned on the axis), warp the region's outline into that virtual camera and normalise
it; the universal eigenspace ranks the objects, each candidate's own eigenspace gives its
nearest views (rotations); the stored centroid offset of a view corrects the position (Azad
et al., IROS 2009); the contour ICP on both images refines each hypothesis, and the best fit
is kept. A region whose best fit covers the silhouette poorly is reported as unknown rather
than forced onto the nearest model.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Dict, List, Tuple

import numpy as np

from matgrasp.perception.refine import observe, refine_pose, silhouette_iou
from matgrasp.perception.segmentation import pair_regions, segment
from matgrasp.perception.symmetry import ObjectSymmetry, axis_angle
from matgrasp.perception.views import mask_contours, normalise
from matgrasp.planning.resting import rotation_to_z


@dataclasses.dataclass
class Detection:
    """A recognised region pair. name is "unknown" when no model fits; pose (4,4) is the
    object frame in the robot frame (the best fit, also for unknown), score the silhouette IoU
    of the fit (0..1), symmetry the object's rotational symmetry (None when unknown)."""

    name: str
    pose: np.ndarray
    score: float
    symmetry: ObjectSymmetry | None
    colour: str = ""
    best_guess: str = ""
    view_index: int = -1
    left_region: object = None
    right_region: object = None
    seconds: float = 0.0  # wall-clock time spent on this region pair
    cpu_seconds: float = 0.0  # the process's CPU time for it (steadier on a shared machine)


def _virtual_rotation(ray: np.ndarray) -> np.ndarray:
    """R_cv: the smallest rotation taking the optical axis (0, 0, 1) onto `ray`."""
    z = np.array([0.0, 0.0, 1.0])
    r = ray / np.linalg.norm(ray)
    axis = np.cross(z, r)
    s, c = np.linalg.norm(axis), float(z @ r)
    if s < 1e-12:
        return np.eye(3)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]]) / s
    return np.eye(3) + s * k + (1 - c) * k @ k


def _query(region, camera, point, size):
    """The normalised view of `region` in the virtual camera through `point`, with R_cv and
    the homography from real to virtual pixels."""
    t_cr = np.linalg.inv(camera.pose)
    ray = t_cr[:3, :3] @ point + t_cr[:3, 3]
    r_cv = _virtual_rotation(ray)
    K = camera.K
    H = K @ r_cv.T @ np.linalg.inv(K)
    contours = []
    # the outlines of the region's box with a margin: those of the whole mask, found faster
    x, y, w, h = region.bbox
    x0, y0 = max(x - 2, 0), max(y - 2, 0)
    for c in mask_contours(np.ascontiguousarray(region.mask[y0:y + h + 2, x0:x + w + 2]), offset=(x0, y0)):
        p = np.concatenate([c, np.ones((len(c), 1))], axis=1) @ H.T
        contours.append(p[:, :2] / p[:, 2:3])
    return normalise(contours, size), r_cv, H


def recognize(db, left, right, stereo, min_score: float = 0.9, max_candidates: int = 3,
              views_per_candidate: int = 2, segmentation: dict | None = None,
              iterations: int = 8, coarse_iterations: int = 4, finalists: int = 2, upright=None,
              occlusion_threshold: float = 0.05, occluded_candidates: int = 8,
              occluded_extra_views: int = 2, occluded_upright_yaws: int = 12) -> list:
    """Detections, one per region pair, in the order of the pairs (largest regions first).
    upright: {object name: (3,) object-frame axis known to point up, or (K, 3) axes of which one
    does} (how the objects can rest on the table: one axis for an object stood up, the normals
    of its stable resting poses for one put down as it fell); hypotheses of such an object none
    of whose axes points within 45 deg of the vertical are dropped when any other is left
    (silhouettes cannot tell a mug from the same mug upside down and turned about).
    A region more than `occlusion_threshold` of whose outline (in either image) runs along
    another region or the image border is cut: its hypotheses come from the
    `occluded_candidates` objects nearest in the universal eigenspace, however far, with
    `occluded_extra_views` more views each (chosen on the development occlusion frames, seed 1:
    at 70-90 % visible 14 of 24 identified without this, 21 with it, with 5 or 8 candidates;
    never a wrong object; benchmarks/README_perception.md). With `upright`, a cut region also
    gets, for each of those objects and each of its up axes, `occluded_upright_yaws` hypotheses
    standing on that axis at evenly spaced yaws, centred at the triangulated point (on the same
    frames told that the objects stand as modelled, 5 candidates: 19 of 24 without them, 21
    with 12 yaws, 19 and 20 with 6 and 24; 8 candidates and 12 yaws: 22, the default)."""
    for name, img in (("left", left), ("right", right)):
        a = np.asarray(img)
        if a.ndim != 3 or a.shape[2] != 3 or a.dtype != np.uint8:
            raise ValueError(f"{name}: expected an (H, W, 3) uint8 RGB image, got {a.shape} {a.dtype}")
        if a.shape[:2] != (stereo.left.height, stereo.left.width):
            raise ValueError(f"{name}: image {a.shape[:2]} does not match the camera "
                             f"({stereo.left.height}, {stereo.left.width})")
    if not 0 <= min_score <= 1:
        raise ValueError(f"min_score: expected 0..1, got {min_score}")
    if not 0 <= occlusion_threshold <= 1:
        raise ValueError(f"occlusion_threshold: expected 0..1, got {occlusion_threshold}")
    if occluded_upright_yaws < 0:
        raise ValueError(f"occluded_upright_yaws must be >= 0, got {occluded_upright_yaws}")
    if occluded_candidates < 1 or occluded_extra_views < 0:
        raise ValueError(f"occluded_candidates must be >= 1 and occluded_extra_views >= 0, got "
                         f"{occluded_candidates} and {occluded_extra_views}")
    seg = segmentation or {}
    regions_l, regions_r = segment(left, **seg), segment(right, **seg)
    pairs = pair_regions(regions_l, regions_r, stereo)
    union_l = _union(regions_l, left.shape[:2])
    union_r = _union(regions_r, right.shape[:2])
    size = db.options.image_size
    out = []
    for a, b in pairs:
        t0, c0 = time.perf_counter(), time.process_time()
        occ_l = _border(union_l & (a.mask == 0))
        occ_r = _border(union_r & (b.mask == 0))
        obs = [observe(stereo.left, a.mask, occ_l), observe(stereo.right, b.mask, occ_r)]
        p0 = stereo.triangulate(a.centroid, b.centroid)[0]
        q_l, rcv_l, _ = _query(a, stereo.left, p0, size)
        q_r, rcv_r, _ = _query(b, stereo.right, p0, size)
        # identity: the nearest stored views of every object in the universal eigenspace
        coords = db.universal.project(q_l)[0]
        idx, dist = db.universal.nearest(coords, k=min(400, len(db.labels)))
        best: Dict[int, float] = {}  # object index: its nearest view's squared distance
        for i, d in zip(db.labels[idx, 0], dist):
            best.setdefault(int(i), float(d))
        ranked = sorted(best.items(), key=lambda kv: kv[1])
        cut = max(ob.occluded for ob in obs) > occlusion_threshold
        if cut:  # a cut silhouette's nearest views are often another object's
            cands = [i for i, _ in ranked][:occluded_candidates]
        else:
            cands = [i for i, d in ranked if d <= 1.5 * ranked[0][1] + 1e-6][:max_candidates]
        hyps: List[Tuple[int, int, np.ndarray]] = []  # (object, view, initial pose (4, 4))
        for i in cands:
            obj = db.objects[i]
            for cam, q, r_cv in ((stereo.left, q_l, rcv_l), (stereo.right, q_r, rcv_r)):
                k = (views_per_candidate if cam is stereo.left else 1) + (occluded_extra_views if cut else 0)
                views, _ = obj.eigenspace.nearest(obj.eigenspace.project(q)[0], k=k)
                region = a if cam is stereo.left else b
                hyps.extend((i, int(v), _initial_pose(obj, int(v), cam, r_cv, region, p0)) for v in views)
        if cut and upright and occluded_upright_yaws:
            # a cut silhouette's views are often wrong however many: for an object that can only
            # rest on a few faces, also each of those up at evenly spaced yaws, its volume
            # centroid at the triangulated point (the refinement moves it from there)
            turns = [axis_angle((0.0, 0.0, 1.0), 2 * np.pi * k / occluded_upright_yaws)
                     for k in range(occluded_upright_yaws)]
            for i in cands:
                obj = db.objects[i]
                axes = upright.get(obj.name)
                if axes is None:
                    continue
                for axis in np.atleast_2d(np.asarray(axes, dtype=float)):
                    standing = rotation_to_z(axis / np.linalg.norm(axis))
                    for turn in turns:
                        pose = np.eye(4)
                        pose[:3, :3] = turn @ standing
                        pose[:3, 3] = p0 - pose[:3, :3] @ obj.silhouette.centroid
                        hyps.append((i, -1, pose))
        # every hypothesis a few steps on the simplified mesh; the best `finalists` by contour
        # residual converge on the full mesh and compete on silhouette overlap (two by default:
        # with one, 1600 benchmark frames ran ~25 % faster but the p95 rotation error rose from
        # 2 to 69 deg, mostly mugs with the handle hidden turned the wrong way)
        fits = []
        for i, v, pose in hyps:
            res = refine_pose(db.objects[i].silhouette.coarse(), pose, obs, iterations=coarse_iterations)
            fits.append((res.rms_px if np.isfinite(res.rms_px) else 1e9, i, v, res.pose))
        if upright:
            def stands(f):
                axes = upright.get(db.objects[f[1]].name)
                return axes is None or np.max((np.atleast_2d(np.asarray(axes, dtype=float)) @ f[3][:3, :3].T)[:, 2]) \
                    >= np.cos(np.pi / 4)
            fits = [f for f in fits if stands(f)] or fits
        fits.sort(key=lambda f: f[0])
        scored = []
        for _, i, v, pose in [f for f in fits if f[0] <= 1.5 * fits[0][0]][:finalists]:
            sil = db.objects[i].silhouette
            pose = refine_pose(sil, pose, obs, iterations=iterations).pose
            scored.append((silhouette_iou(sil.coarse(), pose, obs), i, v, pose))
        score, i, v, pose = max(scored, key=lambda s: s[0])
        obj = db.objects[i]
        known = score >= min_score
        out.append(Detection(obj.name if known else "unknown", pose, float(score),
                             obj.symmetry if known else None, a.colour, obj.name, v, a, b,
                             time.perf_counter() - t0, time.process_time() - c0))
    return out


def _initial_pose(obj, view, cam, r_cv, region, p0) -> np.ndarray:
    """The pose of a view hypothesis: its rotation, and the volume centroid on the ray of the
    region centroid corrected by the view's stored offset, at the triangulated depth."""
    r_ro = cam.pose[:3, :3] @ r_cv @ obj.rotations[view]
    t_cr = np.linalg.inv(cam.pose)
    ray_c = t_cr[:3, :3] @ p0 + t_cr[:3, 3]
    depth = float(np.linalg.norm(ray_c))
    # region centroid in the virtual camera (its axis passes through p0), minus the offset
    K = cam.K
    Hv = K @ r_cv.T @ np.linalg.inv(K)
    c = Hv @ np.array([region.centroid[0], region.centroid[1], 1.0])
    c = c[:2] / c[2] - obj.offsets[view] * cam.fx / depth
    dir_v = np.array([(c[0] - K[0, 2]) / K[0, 0], (c[1] - K[1, 2]) / K[1, 1], 1.0])
    dir_c = r_cv @ dir_v
    centre_c = dir_c / np.linalg.norm(dir_c) * depth
    centre_r = cam.pose[:3, :3] @ centre_c + cam.pose[:3, 3]
    pose = np.eye(4)
    pose[:3, :3] = r_ro
    pose[:3, 3] = centre_r - r_ro @ obj.silhouette.centroid
    return pose


def _union(regions, shape) -> np.ndarray:
    m = np.zeros(shape, bool)
    for r in regions:
        m |= r.mask > 0
    return m


def _border(occ: np.ndarray, width: int = 2) -> np.ndarray:
    """Occluders plus the image border (an object cut by the border is not outlined there)."""
    o = occ.copy()
    o[:width], o[-width:], o[:, :width], o[:, -width:] = True, True, True, True
    return o
