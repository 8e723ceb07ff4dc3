"""Training views and the normalisation shared by training and recognition.

After Azad, Asfour and Dillmann ("Accurate Shape-based 6-DoF Pose Estimation of
Single-colored Objects", IROS 2009): an object's appearance is learned from silhouettes over
a dense set of rotations, each normalised (cropped to its region, scaled to a fixed size,
intensity normalised) so that a view can be compared by correlation whatever its distance.

A view is a rotation R_co of the object in a camera frame whose optical axis passes through
the object's volume centroid. Rotating the object about that axis rotates its image about the
principal point, so the in-plane rolls of one view direction come from rotating the contour
of one rendered silhouette: one rendering per direction.
"""

from __future__ import annotations

import numpy as np

from matgrasp.perception._opencv import cv2
from matgrasp.perception.silhouette import SilhouetteModel, fibonacci_sphere

_SUPERSAMPLE = 2  # the normalised image is drawn 2x larger, then area-averaged down


def look_rotation(direction) -> np.ndarray:
    """(3,3) R_co: the object's rotation in the frame of a camera that sees it from
    `direction` (object frame, pointing from the object to the camera), with the camera's
    image-up as close to the object's +z as possible."""
    d = np.asarray(direction, dtype=float)
    z = -d / np.linalg.norm(d)  # optical axis, in the object frame
    up = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.99 else np.array([0.0, 1.0, 0.0])
    x = np.cross(z, up)  # image right; +y (image down) then points away from `up`
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1).T


def roll(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def view_rotations(n_directions: int, n_rolls: int) -> np.ndarray:
    """(n_directions * n_rolls, 3, 3) R_co, direction-major: every view direction of a
    Fibonacci sphere, each at n_rolls in-plane rotations."""
    if n_rolls < 1:
        raise ValueError(f"n_rolls: expected >= 1, got {n_rolls}")
    base = [look_rotation(d) for d in fibonacci_sphere(n_directions)]
    rolls = [roll(a) for a in 2 * np.pi * np.arange(n_rolls) / n_rolls]
    return np.array([rz @ b for b in base for rz in rolls])


def mask_contours(mask: np.ndarray, offset=(0, 0)) -> list:
    """Outer and hole contours of a uint8 mask as float (N, 2) pixel arrays in the full image
    (offset = the mask's top-left pixel)."""
    found, _ = cv2().findContours(mask, cv2().RETR_CCOMP, cv2().CHAIN_APPROX_SIMPLE)
    off = np.asarray(offset, dtype=float)
    return [c.reshape(-1, 2).astype(float) + off for c in found if len(c) >= 1]


def normalise(contours, size: int) -> np.ndarray:
    """(size*size,) float32 unit-norm, zero-mean image of the region bounded by `contours`
    (holes by the even-odd rule), cropped to its bounding box, longest side scaled to size."""
    if not contours:
        raise ValueError("contours: the region is empty")
    pts = np.concatenate(contours)
    lo, hi = pts.min(0), pts.max(0)
    span = max(float(np.max(hi - lo)), 1.0)
    big = size * _SUPERSAMPLE
    scale = (big - 2 * _SUPERSAMPLE) / span
    centre = 0.5 * (lo + hi)
    canvas = np.zeros((big, big), np.uint8)
    polys = [np.round(((c - centre) * scale + 0.5 * big) * 16).astype(np.int32) for c in contours]
    cv2().fillPoly(canvas, polys, 255, cv2().LINE_8, 4)
    img = cv2().resize(canvas, (size, size), interpolation=cv2().INTER_AREA).astype(np.float32)
    img = img.ravel() - img.mean()
    n = float(np.linalg.norm(img))
    return img / n if n > 0 else img


def render_direction_contours(model: SilhouetteModel, r_co: np.ndarray, focal: float,
                              distance: float) -> list:
    """Contours (pixel coordinates about a principal point at (0, 0)) of the object at
    rotation r_co, its centroid on the optical axis at `distance` metres."""
    pose = np.eye(4)
    pose[:3, :3] = r_co
    pose[:3, 3] = np.array([0.0, 0.0, distance]) - r_co @ model.centroid
    half = int(np.ceil(focal * model.diameter / max(distance - model.diameter, 1e-3))) + 4
    K = np.array([[focal, 0.0, half], [0.0, focal, half], [0.0, 0.0, 1.0]])
    mask = model.coarse().render(pose, K, (2 * half + 1, 2 * half + 1))
    return mask_contours(mask, offset=(-half, -half))


def training_views(model: SilhouetteModel, n_directions: int, n_rolls: int, size: int,
                   focal: float = 530.0, distance: float = 0.75):
    """The views an object is trained on (ObjectDatabase.train): (N, size*size) float32
    normalised views, N = n_directions * n_rolls, in the order of view_rotations; their
    rotations R_co (N, 3, 3); and each view's silhouette-centroid offset (N, 2) from the
    principal point, at unit depth and unit focal length. One render per direction: a roll
    about the optical axis rotates its contour."""
    n = n_directions * n_rolls
    views = np.empty((n, size * size), np.float32)
    rots = np.empty((n, 3, 3))
    offsets = np.empty((n, 2))
    angles = 2 * np.pi * np.arange(n_rolls) / n_rolls
    k = 0
    for d in fibonacci_sphere(n_directions):
        r_co = look_rotation(d)
        contours = render_direction_contours(model, r_co, focal, distance)
        # silhouette centroid relative to the principal point (where the 3D centroid projects)
        canvas_off = np.concatenate(contours).min(0) - 2
        extent = (np.concatenate(contours).max(0) - canvas_off + 3).astype(int)
        mask = np.zeros((extent[1], extent[0]), np.uint8)
        cv2().fillPoly(mask, [np.round(c - canvas_off).astype(np.int32) for c in contours], 255)
        m = cv2().moments(mask, binaryImage=True)
        centre = np.array([m["m10"] / m["m00"], m["m01"] / m["m00"]]) + canvas_off
        for a in angles:
            c, s = np.cos(a), np.sin(a)
            rot2 = np.array([[c, s], [-s, c]])  # row vectors: p' = Rz(a)[:2,:2] p
            views[k] = normalise([p @ rot2 for p in contours], size)
            rots[k] = roll(a) @ r_co
            offsets[k] = (centre @ rot2) / focal * distance
            k += 1
    return views, rots, offsets
