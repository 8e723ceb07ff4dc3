"""Interactive 3D views (plotly): the object, its medial spheres, candidates and grasps, to
turn around in a notebook or in a standalone HTML file (plotly.js embedded: works offline)."""

from __future__ import annotations

import os

import numpy as np

from matgrasp.fileio import atomic_write


def _plotly():
    try:
        import plotly.graph_objects as go
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("interactive views need plotly: pip install 'matgrasp[viz]'") from e
    return go


def interactive_view(mesh, medial_axis=None, candidates=None, grasps=None, hand=None, indices=None,
                     max_spheres=5000, max_rays=300, title=""):
    """A plotly Figure (metres shown in cm): the object; optionally medial sphere centres
    coloured by radius, candidate approach rays (orange axis, green rim), and the hand's
    collision shapes of some grasps (``indices`` of ``grasps``; default the best three)."""
    go = _plotly()
    V, F = 100 * np.asarray(mesh.vertices), np.asarray(mesh.faces)
    data = [go.Mesh3d(x=V[:, 0], y=V[:, 1], z=V[:, 2], i=F[:, 0], j=F[:, 1], k=F[:, 2], color="lightgrey",
                      opacity=0.45, name="object", showlegend=True, flatshading=True)]
    rng = np.random.default_rng(0)
    if medial_axis is not None and len(medial_axis):
        idx = np.arange(len(medial_axis))
        if len(idx) > max_spheres:
            idx = np.sort(rng.choice(idx, max_spheres, replace=False))
        c, r = 100 * medial_axis.centers[idx], 1000 * medial_axis.radii[idx]
        data.append(go.Scatter3d(x=c[:, 0], y=c[:, 1], z=c[:, 2], mode="markers", name="medial spheres",
                                 marker=dict(size=2, color=r, colorscale="Jet", reversescale=True,
                                             colorbar=dict(title="radius (mm)", len=0.5))))
    if candidates is not None and len(candidates):
        from matgrasp._core import SymmetryClass
        idx = np.arange(len(candidates))
        if len(idx) > max_rays:
            idx = np.sort(rng.choice(idx, max_rays, replace=False))
        length = 100 * 0.04
        T, A = 100 * candidates.targets[idx], candidates.approaches[idx]
        axis = np.asarray(candidates.class_codes)[idx] == int(SymmetryClass.axis)
        for mask, colour, name in ((axis, "orange", "approach (axis)"), (~axis, "green", "approach (rim)")):
            if not mask.any():
                continue
            seg = np.full((3 * int(mask.sum()), 3), np.nan)
            seg[0::3], seg[1::3] = T[mask] - length * A[mask], T[mask]
            data.append(go.Scatter3d(x=seg[:, 0], y=seg[:, 1], z=seg[:, 2], mode="lines", name=name,
                                     line=dict(color=colour, width=3)))
    if grasps is not None and hand is not None and len(grasps):
        chosen = list(grasps.best(3)) if indices is None else [int(g) for g in indices]
        for g in chosen:
            data.extend(_hand_traces(go, hand, grasps, g))
    fig = go.Figure(data=data)
    fig.update_layout(title=title, scene=dict(aspectmode="data", xaxis_title="x (cm)", yaxis_title="y (cm)",
                                              zaxis_title="z (cm)"),
                      margin=dict(l=0, r=0, t=40, b=0), legend=dict(x=0, y=1))
    return fig


def _hand_traces(go, hand, grasps, g):
    """Wireframes of the hand's collision shapes at grasp g, and its contacts."""
    from matgrasp.viz.figures import _shape_edges
    pose = grasps.poses[g]
    segs = []
    for shape, local in zip(hand.collision_shapes, hand.shape_poses(grasps.joint_values[g])):
        T = pose @ local
        for s in _shape_edges(shape) @ T[:3, :3].T + T[:3, 3]:
            segs += [s[0], s[1], [np.nan] * 3]
    segs = 100 * np.asarray(segs)
    traces = [go.Scatter3d(x=segs[:, 0], y=segs[:, 1], z=segs[:, 2], mode="lines", name=f"grasp {g} hand",
                           line=dict(color="royalblue", width=2))]
    p, _ = grasps.contacts(g)
    if len(p):
        p = 100 * p
        traces.append(go.Scatter3d(x=p[:, 0], y=p[:, 1], z=p[:, 2], mode="markers", name=f"grasp {g} contacts",
                                   marker=dict(size=4, color="red")))
    return traces


def export_html(fig, path) -> str:
    """Write a plotly figure as one self-contained HTML file (plotly.js inside), atomically."""
    path = os.fspath(path)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with atomic_write(path, "w") as f:
        fig.write_html(f, include_plotlyjs=True, full_html=True)
    return path
