"""Colour segmentation of single-coloured objects and pairing of regions across a stereo pair.

A pixel belongs to a colour class when it is saturated and bright enough and its hue lies
within `hue_tolerance` of the class's hue (OpenCV HSV: hue 0..180). Each class is cleaned by
a morphological opening and closing and split into connected components; a region is one
component. Regions of the left and right image are paired when they have the same colour,
the right centroid lies near the epipolar line of the left one and their areas agree.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from matgrasp.perception._opencv import cv2

# Hues (OpenCV units, degrees / 2) of the colour classes told apart by default.
DEFAULT_HUES = {"red": 0, "yellow": 30, "green": 60, "cyan": 90, "blue": 120, "magenta": 150}


@dataclasses.dataclass
class Region:
    """One connected single-coloured region: its colour class, the full-image mask (H, W)
    uint8, area (pixels), centroid (2,) (x, y) and bounding box (x, y, w, h)."""

    colour: str
    mask: np.ndarray
    area: int
    centroid: np.ndarray
    bbox: tuple

    @property
    def touches_border(self) -> bool:
        x, y, w, h = self.bbox
        H, W = self.mask.shape
        return x <= 0 or y <= 0 or x + w >= W or y + h >= H


def segment(image, hues=None, hue_tolerance: int = 10, min_saturation: int = 90,
            min_value: int = 40, min_area: int = 150) -> list:
    """Regions of single-coloured objects in an RGB image (H, W, 3) uint8, largest first."""
    img = np.asarray(image)
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
        raise ValueError(f"image: expected (H, W, 3) uint8 RGB, got {img.shape} {img.dtype}")
    hues = DEFAULT_HUES if hues is None else hues
    cv = cv2()
    hsv = cv.cvtColor(img, cv.COLOR_RGB2HSV)
    kernel = cv.getStructuringElement(cv.MORPH_ELLIPSE, (3, 3))
    regions = []
    H, W = img.shape[:2]
    for name, hue in hues.items():
        lo, hi = int(hue) - hue_tolerance, int(hue) + hue_tolerance
        m = cv.inRange(hsv, (max(lo, 0), min_saturation, min_value), (min(hi, 179), 255, 255))
        if lo < 0:  # hue is circular: red also sits just below 180
            m |= cv.inRange(hsv, (180 + lo, min_saturation, min_value), (179, 255, 255))
        if hi > 179:
            m |= cv.inRange(hsv, (0, min_saturation, min_value), (hi - 180, 255, 255))
        if cv.countNonZero(m) < min_area:
            continue
        # work in the bounding box of the class's pixels (a margin for the morphology)
        bx, by, bw, bh = cv.boundingRect(m)
        x0, y0 = max(bx - 4, 0), max(by - 4, 0)
        x1, y1 = min(bx + bw + 4, W), min(by + bh + 4, H)
        sub = m[y0:y1, x0:x1]
        sub = cv.morphologyEx(sub, cv.MORPH_OPEN, kernel)
        sub = cv.morphologyEx(sub, cv.MORPH_CLOSE, kernel)
        n, labels, stats, cents = cv.connectedComponentsWithStats(sub, connectivity=8)
        for i in range(1, n):
            area = int(stats[i, cv.CC_STAT_AREA])
            if area < min_area:
                continue
            x, y, w, hh = (int(stats[i, j]) for j in (cv.CC_STAT_LEFT, cv.CC_STAT_TOP,
                                                        cv.CC_STAT_WIDTH, cv.CC_STAT_HEIGHT))
            full = np.zeros((H, W), np.uint8)
            full[y0:y1, x0:x1][labels == i] = 255
            regions.append(Region(name, full, area, np.asarray(cents[i], dtype=float) + (x0, y0),
                                  (x + x0, y + y0, w, hh)))
    regions.sort(key=lambda r: -r.area)
    return regions


def fundamental_matrix(stereo) -> np.ndarray:
    """(3, 3) F with x_r^T F x_l = 0 for matching pixels (Hartley and Zisserman, eq. 9.2)."""
    rel = np.linalg.inv(stereo.right.pose) @ stereo.left.pose  # left optical -> right optical
    r, t = rel[:3, :3], rel[:3, 3]
    tx = np.array([[0, -t[2], t[1]], [t[2], 0, -t[0]], [-t[1], t[0], 0]])
    return np.linalg.inv(stereo.right.K).T @ tx @ r @ np.linalg.inv(stereo.left.K)


def pair_regions(left: list, right: list, stereo, max_epipolar_px: float = 12.0,
                 max_area_ratio: float = 1.6) -> list:
    """[(left_region, right_region)] matched one-to-one, best first: same colour, the right
    centroid within max_epipolar_px of the left centroid's epipolar line, areas within a
    factor max_area_ratio, and a triangulated point in front of both cameras."""
    if max_epipolar_px <= 0 or max_area_ratio < 1:
        raise ValueError("max_epipolar_px must be > 0 and max_area_ratio >= 1")
    F = fundamental_matrix(stereo)
    cands = []
    for i, a in enumerate(left):
        line = F @ np.array([a.centroid[0], a.centroid[1], 1.0])
        norm = np.hypot(line[0], line[1])
        for j, b in enumerate(right):
            if a.colour != b.colour:
                continue
            dist = abs(line @ np.array([b.centroid[0], b.centroid[1], 1.0])) / norm
            ratio = max(a.area, b.area) / max(min(a.area, b.area), 1)
            if dist > max_epipolar_px or ratio > max_area_ratio:
                continue
            p = stereo.triangulate(a.centroid, b.centroid)[0]
            if not all((np.linalg.inv(c.pose) @ np.append(p, 1.0))[2] > 0 for c in (stereo.left, stereo.right)):
                continue
            cands.append((dist / max_epipolar_px + np.log(ratio) / np.log(max_area_ratio), i, j))
    out, used_l, used_r = [], set(), set()
    for _, i, j in sorted(cands):
        if i not in used_l and j not in used_r:
            used_l.add(i)
            used_r.add(j)
            out.append((left[i], right[j]))
    return out
