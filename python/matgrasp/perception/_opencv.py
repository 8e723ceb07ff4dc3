"""One place that imports OpenCV, with a message naming what to install."""

from __future__ import annotations


def cv2():
    try:
        import cv2 as _cv2
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "matgrasp.perception needs OpenCV with the contrib modules: "
            "pip install opencv-contrib-python-headless (or pip install matgrasp[perception]); "
            "do not install it beside opencv-python-headless") from e
    return _cv2
