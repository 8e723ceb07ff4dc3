"""Figures like the paper's (Fig. 5 medial spheres, Fig. 6 candidates, Fig. 7 parameter grid)
and the tried grasps, with matplotlib.

Every figure is an explicit ``matplotlib.figure.Figure``: nothing here touches pyplot or the
backend, so a notebook's inline backend keeps working (the figure functions return the
figure, which Jupyter shows) and scripts save PNGs without a display. Lengths on the axes
are in centimetres.
"""

from __future__ import annotations

import os

import numpy as np

from matgrasp.fileio import atomic_write


def new_figure(width: float, height: float):
    """A Figure not managed by pyplot (no backend change, no global figure list)."""
    try:
        from matplotlib.figure import Figure
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("matgrasp figures need matplotlib: pip install 'matgrasp[viz]'") from e
    import mpl_toolkits.mplot3d  # noqa: F401  (registers the 3d projection)
    return Figure(figsize=(width, height), layout="constrained")


def save_figure(fig, path) -> str:
    """Write a figure atomically: a temporary file beside the target, then a rename, so an
    interrupted run never leaves a half-written PNG."""
    path = os.fspath(path)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with atomic_write(path) as f:
        fig.savefig(f, dpi=110, format="png")
    return path


VIEW = dict(elev=12, azim=-72)  # from the front (-y) and a little to the side


def _finish(fig, title, path):
    """Common end of the figure functions: suptitle, then written (and closed) if a path is
    given, else returned open for a notebook to show."""
    if title:
        fig.suptitle(title)
    if path is not None:
        save_figure(fig, path)
    return fig


def cm_label(v, _pos=None) -> str:
    """Tick label of a length v in metres, in centimetres with as many decimals as it needs:
    0.025 -> "2.5", -0.03 -> "-3", 0.0125 -> "1.25" (never rounded to a value the tick is not
    at; float noise below 1e-6 cm dropped, no "-0")."""
    text = f"{round(100.0 * float(v), 6):.12g}"
    return "0" if text == "-0" else text


def _equal_axes(ax, pts):
    """Equal scales on the three axes around the points, ticks labelled in centimetres."""
    from matplotlib.ticker import FuncFormatter, MaxNLocator
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(**VIEW)
    cm = FuncFormatter(cm_label)
    for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y"), (ax.zaxis, "z")):
        axis.set_major_locator(MaxNLocator(4))
        axis.set_major_formatter(cm)
        axis.set_tick_params(labelsize=6, pad=0)
    ax.set_xlabel("x (cm)", fontsize=7, labelpad=-6)
    ax.set_ylabel("y (cm)", fontsize=7, labelpad=-6)
    ax.set_zlabel("z (cm)", fontsize=7, labelpad=-6)
    for pane in (ax.xaxis.pane, ax.yaxis.pane, ax.zaxis.pane):
        pane.set_alpha(0.08)


def draw_object(ax, mesh, alpha=0.18, max_faces=20000):
    """The object as a translucent grey surface (faces subsampled above max_faces)."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    if len(F) > max_faces:
        F = F[np.linspace(0, len(F) - 1, max_faces).astype(int)]
    ax.add_collection3d(Poly3DCollection(V[F], facecolor=(0.55, 0.55, 0.6, alpha), edgecolor="none"))
    return V


def plot_spheres(ax, centers, radii, r_max=None, size=4.0):
    """Sphere centres coloured by radius, red (small) to blue (big), as in the paper."""
    r_max = r_max or (radii.max() if len(radii) else 1.0)
    ax.scatter(centers[:, 0], centers[:, 1], centers[:, 2], c=radii / r_max, cmap="jet_r",
               vmin=0, vmax=1, s=size, depthshade=False, linewidths=0)


def medial_axis_figure(ma, title="", path=None, k_values=(0.3, 0.5, 0.7), min_angle_deg=120.0,
                       max_points=6000, seed=0):
    """Fig. 5 of the paper: all spheres; alpha_o >= 120 deg; and r >= k r_max for each k, in
    two rows, centres coloured by radius (colour bar in mm). Large sets are subsampled
    (seeded) to max_points per panel for legibility."""
    rng = np.random.default_rng(seed)
    c, r, a = ma.centers, ma.radii, ma.object_angles
    r_max = r.max() if len(r) else 1.0
    keep = a >= np.deg2rad(min_angle_deg)
    panels = [("all spheres", np.ones(len(r), bool)), (f"alpha_o >= {min_angle_deg:g} deg", keep)]
    panels += [(f"+ r >= {k:g} r_max", keep & (r >= k * r_max)) for k in k_values]
    cols = (len(panels) + 1) // 2
    fig = new_figure(4.2 * cols, 8.4)
    for i, (label, mask) in enumerate(panels):
        ax = fig.add_subplot(2, cols, i + 1, projection="3d")
        idx = np.flatnonzero(mask)
        if len(idx) > max_points:
            idx = np.sort(rng.choice(idx, max_points, replace=False))
        plot_spheres(ax, c[idx], r[idx], r_max)
        _equal_axes(ax, c if len(c) else np.zeros((1, 3)))
        ax.set_title(f"{label}\n{mask.sum():,} spheres", fontsize=9)
    _radius_colorbar(fig, r_max, fig.axes)
    return _finish(fig, title, path)


def _radius_colorbar(fig, r_max, axes):
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    sm = ScalarMappable(norm=Normalize(0, 1000 * r_max), cmap="jet_r")
    fig.colorbar(sm, ax=axes, shrink=0.5, label="sphere radius (mm): red small, blue big")


def draw_candidates(ax, ma, symmetry, candidates, max_rays=400, seed=0, colorbar=None, mesh=None):
    """Filtered sphere centres coloured by rho_N (blue 0 -> red 1), approach directions as rays
    toward the targets (orange from symmetry axes, green from plane rims) with short magenta
    marks along the hand orientation, on a 3D axes, over the object when ``mesh`` is given.
    Returns the number of rays drawn."""
    rng = np.random.default_rng(seed)
    if mesh is not None:
        draw_object(ax, mesh)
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
    from matgrasp._core import SymmetryClass
    axis = candidates.class_codes[idx] == int(SymmetryClass.axis)
    for mask, colour in ((axis, "tab:orange"), (~axis, "tab:green")):
        start = T[mask] - length * A[mask]
        for s_, t_ in zip(start, T[mask]):
            ax.plot(*np.stack([s_, t_]).T, color=colour, lw=0.6)
        for m in np.stack([start - 0.2 * length * O[mask], start + 0.2 * length * O[mask]], axis=1):
            ax.plot(*m.T, color="magenta", lw=0.8)
    base = np.vstack([ma.centers, np.asarray(mesh.vertices)]) if mesh is not None else ma.centers
    _equal_axes(ax, np.vstack([base, T - length * A]) if len(T) else base)
    return len(idx)


def _candidate_legend(ax):
    from matplotlib.lines import Line2D
    ax.legend(handles=[Line2D([], [], color="tab:orange", label="approach, symmetry axis"),
                       Line2D([], [], color="tab:green", label="approach, plane rim"),
                       Line2D([], [], color="magenta", label="hand orientation (+y)"),
                       Line2D([], [], color="tab:blue", marker="o", lw=0, ms=3,
                              label="sphere centre, by rho_N")],
              loc="upper left", fontsize=7, frameon=False)


def candidates_figure(ma, symmetry, candidates, title="", path=None, max_rays=400, seed=0, mesh=None):
    """Fig. 6 of the paper for one setting (see draw_candidates), over the object."""
    from matgrasp._core import SymmetryClass
    fig = new_figure(7.5, 7)
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    drawn = draw_candidates(ax, ma, symmetry, candidates, max_rays, seed, colorbar=fig, mesh=mesh)
    codes = np.asarray(candidates.class_codes)
    n_axis, n_rim = int(np.sum(codes == int(SymmetryClass.axis))), int(np.sum(codes == int(SymmetryClass.plane_rim)))
    ax.set_title(f"{title}\n{len(candidates):,} candidates: {n_axis:,} axis, {n_rim:,} rim"
                 + (f" ({drawn} drawn)" if drawn < len(candidates) else ""), fontsize=9)
    _candidate_legend(ax)
    return _finish(fig, "", path)


def parameter_grid_figure(ma, r_n_values=(0.01, 0.03), k_values=(0.0, 0.3, 0.5, 0.7), title="",
                          path=None, max_rays=150, seed=0, mesh=None):
    """Fig. 7 of the paper: approach directions for each r_N (rows) and r_min = k r_max
    (columns)."""
    import matgrasp
    fig = new_figure(3.4 * len(k_values), 3.6 * len(r_n_values))
    for i, r_n in enumerate(r_n_values):
        for j, k in enumerate(k_values):
            sym = matgrasp.local_symmetry(ma, r_n=r_n, k=k)
            cands = matgrasp.candidate_grasps(ma, r_n=r_n, k=k, symmetry=sym)
            ax = fig.add_subplot(len(r_n_values), len(k_values), i * len(k_values) + j + 1, projection="3d")
            draw_candidates(ax, ma, sym, cands, max_rays, seed, mesh=mesh)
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
    if shape.type == ShapeType.mesh:  # the convex hull's edges, each once
        V, F = np.asarray(shape.vertices), np.asarray(shape.faces)
        edges = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
        return V[edges]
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


def draw_grasp(ax, mesh, hand, grasp_set, g, normals: bool = True, lw: float = 0.7):
    """Grasp ``g`` of ``grasp_set`` on a 3D axis: the object (grey), the hand's collision shapes at
    the grasp's pose and joint values (blue wireframe), its contacts (red) with their inward
    normals when ``normals``; the axes fitted to all of it. Returns the contact points (C, 3)."""
    V = np.asarray(mesh.vertices)
    draw_object(ax, mesh, alpha=0.35)
    pose = grasp_set.poses[g]
    pts = [V]
    for shape, local in zip(hand.collision_shapes, hand.shape_poses(grasp_set.joint_values[g])):
        T = pose @ local
        segs = _shape_edges(shape) @ T[:3, :3].T + T[:3, 3]
        for s in segs:
            ax.plot(*s.T, color="tab:blue", lw=lw)
        pts.append(segs.reshape(-1, 3))
    p, nrm = grasp_set.contacts(g)
    if len(p):
        ax.scatter(*p.T, color="red", s=18 if normals else 14, depthshade=False)
        if normals:
            scale = 0.15 * np.ptp(V, axis=0).max()
            for a, d in zip(p, nrm):
                ax.plot(*np.stack([a, a + scale * d]).T, color="red", lw=1)
    _equal_axes(ax, np.vstack(pts))
    return p


def grasp_figure(mesh, hand, grasp_set, indices=None, title="", path=None, columns=3):
    """Tried grasps: the object (grey), the hand's collision shapes at the final pose and
    joint values (blue wireframe), contacts (red) with inward normals; status and epsilon in
    each title. indices: any grasps of the set (default: the three best force-closure ones,
    or the first three), ``columns`` panels per row."""
    from matplotlib.lines import Line2D
    if indices is None:
        indices = list(grasp_set.best(3)) or list(range(min(3, len(grasp_set))))
    indices = [int(g) for g in indices]
    for g in indices:
        if not 0 <= g < len(grasp_set):
            raise ValueError(f"grasp_figure: grasp {g} is not in the set (0..{len(grasp_set) - 1})")
    cols = max(1, min(columns, len(indices)))
    rows = max(1, -(-len(indices) // cols))
    fig = new_figure(4.6 * cols, 4.8 * rows)
    for n, g in enumerate(indices):
        ax = fig.add_subplot(rows, cols, n + 1, projection="3d")
        p = draw_grasp(ax, mesh, hand, grasp_set, g)
        ax.set_title(f"grasp {g}: {grasp_set.status[g]}\nepsilon {grasp_set.epsilon[g]:.4f}, {len(p)} contacts", fontsize=9)
    if indices:
        fig.axes[0].legend(handles=[Line2D([], [], color="tab:blue", label=f"{hand.name} collision shapes"),
                                    Line2D([], [], color="red", marker="o", ms=4, label="contact, inward normal")],
                           loc="upper left", fontsize=7, frameon=False)
    return _finish(fig, title, path)
