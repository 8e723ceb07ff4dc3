"""Pose refinement by aligning the model's occluding contour with the observed silhouettes.

Azad et al. (IROS 2009) correct the coupling of position and orientation by projecting the 3D
model at the estimate and comparing it with the images. Here that comparison is a 2D ICP on
both stereo images at once: every observed contour pixel is paired with the nearest projected
silhouette-edge midpoint of the model, and a Gauss-Newton step on the 6D pose minimises the
point-to-line distances (the observed contour's normal), as in contour-based trackers (Drummond
and Cipolla, "Real-time visual tracking of complex structures", PAMI 2002). Contour pixels next
to another object's region or the image border are occlusion edges, not the object's outline,
and are left out.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from matgrasp import _core
from matgrasp.perception._opencv import cv2
from matgrasp.perception.silhouette import SilhouetteModel


@dataclasses.dataclass
class Observation:
    """One image's view of one region: the camera, the region mask (H, W) uint8, the pixels
    that may hide the object (other regions and the image border, (H, W) bool) and the
    region's outline pixels (M, 2) with unit normals (M, 2), occlusion edges removed, and the
    fraction of the outline those were."""

    camera: object
    mask: np.ndarray
    occluders: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    bbox: tuple = (0, 0, 0, 0)
    occluded: float = 0.0


def observe(camera, mask: np.ndarray, occluders: np.ndarray, max_points: int = 200) -> Observation:
    """The Observation of a region: its outer and hole outlines, subsampled evenly."""
    # the region's bounding box with a margin: the same outlines as the whole image gives (its
    # outer pixel row counts as background either way) and the same 5 x 5 dilation at them,
    # at a fraction of the pixels
    bbox = cv2().boundingRect(mask)
    h, w = mask.shape
    x0, y0 = max(bbox[0] - 3, 0), max(bbox[1] - 3, 0)
    x1, y1 = min(bbox[0] + bbox[2] + 3, w), min(bbox[1] + bbox[3] + 3, h)
    found, _ = cv2().findContours(np.ascontiguousarray(mask[y0:y1, x0:x1]), cv2().RETR_CCOMP,
                                  cv2().CHAIN_APPROX_NONE, offset=(x0, y0))
    near = cv2().dilate(occluders[y0:y1, x0:x1].astype(np.uint8), np.ones((5, 5), np.uint8),
                        borderType=cv2().BORDER_CONSTANT, borderValue=0) > 0   # the window's pixels
    pts, nrm = [], []
    total = 0
    for c in found:
        p = c.reshape(-1, 2).astype(float)
        if len(p) < 8:
            continue
        tangent = np.roll(p, -2, axis=0) - np.roll(p, 2, axis=0)
        n = np.stack([tangent[:, 1], -tangent[:, 0]], axis=1)
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
        # point the normals outward, then move the points half a pixel out: a boundary
        # pixel's centre lies on average half a pixel inside the true outline, a bias of
        # ~1 % in apparent size (and so in depth) if left in
        probe = np.round(p + 1.5 * n).astype(int)
        probe[:, 0] = np.clip(probe[:, 0], 0, w - 1)
        probe[:, 1] = np.clip(probe[:, 1], 0, h - 1)
        n[mask[probe[:, 1], probe[:, 0]] > 0] *= -1
        ok = ~near[p[:, 1].astype(int) - y0, p[:, 0].astype(int) - x0]
        total += len(p)
        pts.append(p[ok] + 0.5 * n[ok])
        nrm.append(n[ok])
    points = np.concatenate(pts) if pts else np.zeros((0, 2))
    normals = np.concatenate(nrm) if nrm else np.zeros((0, 2))
    if len(points) > max_points:
        keep = np.linspace(0, len(points) - 1, max_points).astype(int)
        points, normals = points[keep], normals[keep]
    occluded = 1.0 - sum(len(q) for q in pts) / total if total else 0.0
    return Observation(camera, mask, occluders, points, normals, bbox, occluded)


@dataclasses.dataclass
class RefineResult:
    pose: np.ndarray
    rms_px: float
    inliers: int
    iterations: int


def refine_pose(model: SilhouetteModel, pose: np.ndarray, observations, iterations: int = 15,
                max_model_points: int = 450, damping: float = 1e-3) -> RefineResult:
    """Refines `pose` (4,4, object in the robot frame) so that the model's projected
    occluding contour fits the outlines of all `observations`.

    Per iteration and image: the model's silhouette edges seen from the camera (at most
    `max_model_points`, spread evenly), each outline pixel paired with the nearest projected
    edge midpoint within a gate (40 px, then 3 x the median gap, at least 4 px), then one
    Gauss-Newton step on the point-to-line distances, damped by `damping` x the normal
    matrix's diagonal (Marquardt), for a small rotation about the model's centroid and a
    translation in the robot frame. Stops when a step is under 0.03 deg and 0.1 mm. The loop
    is C++ (``_core._refine_contour_pose``, cpp/src/perception/contour_refine.cpp)."""
    views = [(np.asarray(ob.camera.pose, dtype=float), float(ob.camera.fx), float(ob.camera.fy),
              float(ob.camera.cx), float(ob.camera.cy), np.asarray(ob.points, dtype=float).reshape(-1, 2),
              np.asarray(ob.normals, dtype=float).reshape(-1, 2)) for ob in observations]
    t, rms, used, it = _core._refine_contour_pose(model.contour_model(), np.asarray(pose, dtype=float), views,
                                                  int(iterations), int(max_model_points), float(damping))
    return RefineResult(np.asarray(t), float(rms), int(used), int(it))


def silhouette_iou(model: SilhouetteModel, pose: np.ndarray, observations) -> float:
    """Mean over the observations of the IoU between the model rendered at `pose` and the
    region, counting no pixel that an occluder covers."""
    ious = []
    for ob in observations:
        cam = ob.camera
        bx, by, bw, bh = ob.bbox
        h, w = ob.mask.shape
        pad = 30
        x0, y0 = max(bx - pad, 0), max(by - pad, 0)
        x1, y1 = min(bx + bw + pad, w), min(by + bh + pad, h)
        t_co = np.linalg.inv(cam.pose) @ pose
        try:
            rendered = _render_pixel_centres(model, t_co, cam.K, (y1 - y0, x1 - x0), (x0, y0))
        except ValueError:
            return 0.0
        seen = ob.mask[y0:y1, x0:x1] > 0
        free = ~ob.occluders[y0:y1, x0:x1]
        inter = np.count_nonzero(rendered & seen & free)
        union = np.count_nonzero((rendered | seen) & free)
        # model pixels outside the window count against it too
        outside = _outside_pixels(model, t_co, cam, (x0, y0, x1, y1))
        ious.append(inter / max(int(union) + outside, 1))
    return float(np.mean(ious)) if ious else 0.0


def _render_pixel_centres(model, t_co, K, shape, offset, factor: int = 4) -> np.ndarray:
    """(H, W) bool: pixels at least half covered by the model, counted on factor x factor
    samples per pixel (matgrasp._core._silhouette_coverage). A camera integrates light over the
    pixel and MuJoCo's OpenGL samples its centre; both set about these pixels. The coverage is
    computed in C++: one cv2.fillConvexPoly call per triangle at 4x resolution took ~2.8 ms per
    window, ~11 ms of recognition's ~24 ms per object, and also set every pixel an edge grazes."""
    h, w = shape
    return _core._silhouette_coverage(model.vertices, model.faces, np.asarray(t_co, dtype=float),
                                      np.asarray(K, dtype=float), int(h), int(w), int(offset[0]),
                                      int(offset[1]), int(factor)) > 0


def _outside_pixels(model, t_co, cam, window) -> int:
    """Rough count of model pixels outside the window (0 when the projection stays inside)."""
    x0, y0, x1, y1 = window
    pc = model.vertices @ t_co[:3, :3].T + t_co[:3, 3]
    u = cam.fx * pc[:, 0] / pc[:, 2] + cam.cx
    v = cam.fy * pc[:, 1] / pc[:, 2] + cam.cy
    if u.min() >= x0 and v.min() >= y0 and u.max() < x1 and v.max() < y1:
        return 0
    bw = (u.max() - u.min()) * (v.max() - v.min())
    inside = (np.clip(u.max(), x0, x1) - np.clip(u.min(), x0, x1)) * (np.clip(v.max(), y0, y1) - np.clip(v.min(), y0, y1))
    return int(max(bw - inside, 0))
