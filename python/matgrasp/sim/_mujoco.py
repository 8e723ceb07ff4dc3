"""Import MuJoCo once, headless: without a display, rendering goes through EGL (Mesa's
llvmpipe on a machine without a GPU; Debian libegl1 + libgl1-mesa-dri). Set MUJOCO_GL
yourself (osmesa, glfw) to choose another backend; it must be set before mujoco is imported."""

from __future__ import annotations

import os

if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")
    os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])

try:
    import mujoco  # noqa: E402
except ImportError as e:  # pragma: no cover - depends on the installation
    raise ImportError("matgrasp.sim needs MuJoCo: pip install 'matgrasp[sim]' (mujoco, vhacdx, "
                      f"opencv-contrib-python-headless); import failed: {e}") from None

__all__ = ["mujoco"]
