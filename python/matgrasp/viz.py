"""Figures: medial spheres like the paper's Fig. 5 (matplotlib, saved as PNG)."""

from __future__ import annotations

import os
import tempfile

import numpy as np


def _pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("matgrasp figures need matplotlib: pip install 'matgrasp[viz]'") from e
    return plt


def save_figure(fig, path) -> str:
    """Write a figure atomically: a temporary file beside the target, then a rename, so an
    interrupted run never leaves a half-written PNG."""
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=directory)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=110, bbox_inches="tight")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path


def _equal_axes(ax, pts):
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))


def plot_spheres(ax, centers, radii, r_max=None, size=4.0):
    """Sphere centres coloured by radius, red (small) to blue (big), as in the paper."""
    r_max = r_max or (radii.max() if len(radii) else 1.0)
    ax.scatter(centers[:, 0], centers[:, 1], centers[:, 2], c=radii / r_max, cmap="jet_r",
               vmin=0, vmax=1, s=size, depthshade=False, linewidths=0)


def medial_axis_figure(ma, title="", path=None, k_values=(0.3, 0.5, 0.7), min_angle_deg=120.0,
                       max_points=6000, seed=0):
    """Fig. 5 of the paper: all spheres; alpha_o >= 120 deg; and r >= k r_max for each k.
    Large sets are subsampled (seeded) to max_points per panel for legibility."""
    plt = _pyplot()
    rng = np.random.default_rng(seed)
    c, r, a = ma.centers, ma.radii, ma.object_angles
    r_max = r.max() if len(r) else 1.0
    keep = a >= np.deg2rad(min_angle_deg)
    panels = [("all spheres", np.ones(len(r), bool)), (f"alpha_o >= {min_angle_deg:g} deg", keep)]
    panels += [(f"+ r >= {k:g} r_max", keep & (r >= k * r_max)) for k in k_values]
    fig = plt.figure(figsize=(3.2 * len(panels), 3.6))
    for i, (label, mask) in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), i + 1, projection="3d")
        idx = np.flatnonzero(mask)
        if len(idx) > max_points:
            idx = np.sort(rng.choice(idx, max_points, replace=False))
        plot_spheres(ax, c[idx], r[idx], r_max)
        _equal_axes(ax, c if len(c) else np.zeros((1, 3)))
        ax.set_title(f"{label}\n{mask.sum()} spheres", fontsize=9)
        ax.set_axis_off()
    if title:
        fig.suptitle(title)
    if path is not None:
        save_figure(fig, path)
        plt.close(fig)
    return fig
