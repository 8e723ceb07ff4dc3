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


VIEW = dict(elev=12, azim=-72)  # from the front (-y) and a little to the side


def _finish(fig, title, path):
    """Common end of the figure functions: suptitle, then written (and closed) if a path is
    given, else returned open for a notebook to show."""
    if title:
        fig.suptitle(title)
    if path is not None:
        save_figure(fig, path)
        _pyplot().close(fig)
    return fig


def _equal_axes(ax, pts):
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(**VIEW)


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
    return _finish(fig, title, path)


def draw_candidates(ax, ma, symmetry, candidates, max_rays=400, seed=0, colorbar=None):
    """Filtered sphere centres coloured by rho_N (blue 0 -> red 1), approach directions as rays
    toward the targets (orange from symmetry axes, green from plane rims) with short magenta
    marks along the hand orientation, on a 3D axes. Returns the number of rays drawn."""
    rng = np.random.default_rng(seed)
    ok = symmetry.passed & np.isfinite(symmetry.rho)
    c = ma.centers[ok]
    sc = ax.scatter(c[:, 0], c[:, 1], c[:, 2], c=np.clip(symmetry.rho[ok], 0, 1), cmap="coolwarm",
                    vmin=0, vmax=1, s=3, depthshade=False, linewidths=0)
    if colorbar is not None:
        colorbar.colorbar(sc, ax=ax, shrink=0.6, label="rho_N = lambda2 / lambda1")
    length = 1.5 * (symmetry.r_max or 1.0)
    idx = np.arange(len(candidates))
    if len(idx) > max_rays:
        idx = np.sort(rng.choice(idx, max_rays, replace=False))
    T, A, O = candidates.targets[idx], candidates.approaches[idx], candidates.orientations[idx]
    axis = candidates.class_codes[idx] == 2
    for mask, colour in ((axis, "tab:orange"), (~axis, "tab:green")):
        start = T[mask] - length * A[mask]
        for s_, t_ in zip(start, T[mask]):
            ax.plot(*np.stack([s_, t_]).T, color=colour, lw=0.6)
        for m in np.stack([start - 0.2 * length * O[mask], start + 0.2 * length * O[mask]], axis=1):
            ax.plot(*m.T, color="magenta", lw=0.8)
    _equal_axes(ax, np.vstack([ma.centers, T - length * A]) if len(T) else ma.centers)
    ax.set_axis_off()
    return len(idx)


def candidates_figure(ma, symmetry, candidates, title="", path=None, max_rays=400, seed=0):
    """Fig. 6 of the paper for one setting (see draw_candidates)."""
    plt = _pyplot()
    fig = plt.figure(figsize=(6.5, 6))
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    drawn = draw_candidates(ax, ma, symmetry, candidates, max_rays, seed, colorbar=fig)
    n_axis, n_rim = int(np.sum(candidates.class_codes == 2)), int(np.sum(candidates.class_codes == 3))
    ax.set_title(f"{title}\n{n_axis} axis (orange) and {n_rim} rim (green) candidates"
                 + (f", {drawn} drawn" if drawn < len(candidates) else ""), fontsize=9)
    return _finish(fig, "", path)


def parameter_grid_figure(ma, r_n_values=(0.01, 0.03), k_values=(0.0, 0.3, 0.5, 0.7), title="",
                          path=None, max_rays=150, seed=0):
    """Fig. 7 of the paper: approach directions for each r_N (rows) and r_min = k r_max
    (columns)."""
    import matgrasp
    plt = _pyplot()
    fig = plt.figure(figsize=(3.0 * len(k_values), 3.2 * len(r_n_values)))
    for i, r_n in enumerate(r_n_values):
        for j, k in enumerate(k_values):
            sym = matgrasp.local_symmetry(ma, r_n=r_n, k=k)
            cands = matgrasp.candidate_grasps(ma, r_n=r_n, k=k, symmetry=sym)
            ax = fig.add_subplot(len(r_n_values), len(k_values), i * len(k_values) + j + 1, projection="3d")
            draw_candidates(ax, ma, sym, cands, max_rays, seed)
            ax.set_title(f"r_N = {100 * r_n:g} cm, r_min = {k:g} r_max\n{len(cands)} candidates", fontsize=8)
    return _finish(fig, title, path)


def _box_edges(size):
    """12 edges (2 points each) of a centred box with full edge lengths `size`."""
    h = np.asarray(size) / 2
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
    pairs = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
    return np.array([[corners[a], corners[b]] for a, b in pairs])


def _shape_edges(shape):
    """Wireframe segments of a hand collision shape in its own frame."""
    from matgrasp._core import ShapeType
    if shape.type == ShapeType.box:
        return _box_edges(shape.size)
    t = np.linspace(0, 2 * np.pi, 17)
    if shape.type == ShapeType.cylinder:
        r, length = shape.size[0], shape.size[1]
        ring = np.stack([r * np.cos(t), r * np.sin(t), np.zeros_like(t)], axis=1)
        segs = [np.stack([ring[i] + [0, 0, z], ring[i + 1] + [0, 0, z]]) for z in (-length / 2, length / 2)
                for i in range(16)]
        segs += [np.stack([ring[i] - [0, 0, length / 2], ring[i] + [0, 0, length / 2]]) for i in range(0, 16, 4)]
        return np.array(segs)
    r = shape.size[0]
    segs = []
    for axes in ((0, 1), (1, 2), (0, 2)):
        ring = np.zeros((17, 3))
        ring[:, axes[0]], ring[:, axes[1]] = r * np.cos(t), r * np.sin(t)
        segs += [np.stack([ring[i], ring[i + 1]]) for i in range(16)]
    return np.array(segs)


def grasp_figure(mesh, hand, grasps, indices=None, title="", path=None):
    """The chosen grasps: the object (grey), the hand's collision shapes at the final pose and
    joint values (blue wireframe), contacts (red) with inward normals; epsilon in each title.
    indices default to the three best force-closure grasps (or the first three)."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    plt = _pyplot()
    if indices is None:
        indices = list(grasps.best(3)) or list(range(min(3, len(grasps))))
    indices = list(indices)
    fig = plt.figure(figsize=(4.5 * max(1, len(indices)), 4.8))
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    shapes = hand.collision_shapes
    for n, g in enumerate(indices):
        ax = fig.add_subplot(1, max(1, len(indices)), n + 1, projection="3d")
        ax.add_collection3d(Poly3DCollection(V[F], facecolor=(0.7, 0.7, 0.7, 0.35), edgecolor="none"))
        pose = grasps.poses[g]
        poses = hand.shape_poses(grasps.joint_values[g])
        pts = [V]
        for shape, local in zip(shapes, poses):
            T = pose @ local
            segs = _shape_edges(shape) @ T[:3, :3].T + T[:3, 3]
            for s in segs:
                ax.plot(*s.T, color="tab:blue", lw=0.7)
            pts.append(segs.reshape(-1, 3))
        p, nrm = grasps.contacts(g)
        if len(p):
            ax.scatter(*p.T, color="red", s=18, depthshade=False)
            scale = 0.15 * np.ptp(V, axis=0).max()
            for a, d in zip(p, nrm):
                ax.plot(*np.stack([a, a + scale * d]).T, color="red", lw=1)
        _equal_axes(ax, np.vstack(pts))
        ax.set_axis_off()
        ax.set_title(f"grasp {g}: {grasps.status[g]}\nepsilon {grasps.epsilon[g]:.4f}, {len(p)} contacts", fontsize=9)
    return _finish(fig, title, path)
