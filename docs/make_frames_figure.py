"""Writes docs/frames.png, the figure of docs/frames.md: the object frame, the hand base frame,
the grasp centre point (gcp) and the approach axis of one planned grasp, and the hand in its
own base frame. A development tool (not installed code); run from the repository root:

    PYTHONPATH=python .venv/bin/python docs/make_frames_figure.py
"""

from __future__ import annotations

import pathlib

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.viz.figures import _equal_axes, _shape_edges, draw_object, new_figure, save_figure

OUT = pathlib.Path(__file__).resolve().parent / "frames.png"
AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")
VIEW = (25, -120)  # elevation, azimuth of panel (a)


def frame_axes(ax, T, length, names, lw=2.0, fontsize=9):
    """The x, y, z axes of the frame T (red, green, blue), each labelled at its tip."""
    o = T[:3, 3]
    for k, (colour, name) in enumerate(zip(AXIS_COLOURS, names)):
        tip = o + length * T[:3, k]
        ax.plot(*np.stack([o, tip]).T, color=colour, lw=lw)
        ax.text(*(o + 1.15 * length * T[:3, k]), name, color=colour, fontsize=fontsize, ha="center",
                va="center", fontweight="bold")


def hand_wire(hand, q, T):
    """The hand's collision shapes at DoFs q as wireframe segments, moved by T."""
    segs = []
    for shape, local in zip(hand.collision_shapes, hand.shape_poses(q)):
        M = T @ local
        segs.append(_shape_edges(shape) @ M[:3, :3].T + M[:3, 3])
    return np.concatenate(segs)


def main():
    mesh = matgrasp.load_mesh(bundled_objects()["mug"])
    hand = matgrasp.load_hand("armar3_right")
    gs = matgrasp.plan_grasps(mesh, hand=hand, samples=5000, max_seeds=8)
    g = int(gs.best(1)[0])
    pose, q = gs.poses[g], gs.joint_values[g]
    gcp = pose @ hand.frame_pose("gcp", q)
    contacts, normals = gs.contacts(g)

    from matplotlib.lines import Line2D

    fig = new_figure(13.5, 6.6)
    grid = fig.add_gridspec(1, 2, width_ratios=[1.2, 1])
    # (a) the grasp in the object frame --------------------------------------------------------
    ax = fig.add_subplot(grid[0], projection="3d")
    V = draw_object(ax, mesh, alpha=0.22)
    wire = hand_wire(hand, q, pose)
    for s in wire:
        ax.plot(*s.T, color="tab:blue", lw=0.4, alpha=0.4)
    frame_axes(ax, np.eye(4), 0.06, ("x_o", "y_o", "z_o"), lw=2.5)
    ax.text(0, 0, -0.015, "object frame\n(the mesh's origin)", fontsize=8, ha="center", va="top", fontweight="bold")
    frame_axes(ax, pose, 0.045, ("x_h", "y_h", "z_h"))
    ax.text(*(pose[:3, 3] + [0, 0, -0.012]), "hand base", fontsize=8, ha="left", va="top", fontweight="bold")
    a, o = gs.approaches[g], gs.orientations[g]
    start = gcp[:3, 3] - 0.07 * a
    ax.quiver(*start, *(0.07 * a), color="tab:orange", lw=2.5, arrow_length_ratio=0.2)
    ax.quiver(*gcp[:3, 3], *(0.035 * o), color="magenta", lw=1.8, arrow_length_ratio=0.25)
    ax.scatter(*gs.targets[g], color="tab:orange", marker="*", s=160, depthshade=False, zorder=5)
    ax.scatter(*gcp[:3, 3], color="black", s=25, depthshade=False, zorder=6)
    if len(contacts):
        ax.scatter(*contacts.T, color="red", s=14, depthshade=False)
        for c, n in zip(contacts, normals):
            ax.plot(*np.stack([c, c + 0.015 * n]).T, color="red", lw=1)
    _equal_axes(ax, np.vstack([V, wire.reshape(-1, 3), np.zeros((1, 3)), np.eye(3) * 0.07]))
    ax.view_init(elev=VIEW[0], azim=VIEW[1])
    ax.legend(handles=[
        Line2D([], [], color="tab:red", lw=2, label="x, y, z axes: red, green, blue (_o object, _h hand base)"),
        Line2D([], [], color="tab:blue", lw=1, alpha=0.6, label="hand at poses[g] with joint_values[g]"),
        Line2D([], [], color="black", marker="o", ls="", label="gcp: poses[g] @ hand.frame_pose('gcp')"),
        Line2D([], [], color="tab:orange", marker="*", ms=11, ls="", label="targets[g] (the gcp before any retract)"),
        Line2D([], [], color="tab:orange", lw=2.5, label="approaches[g] = the gcp's z axis"),
        Line2D([], [], color="magenta", lw=2, label="orientations[g] = the hand's +y (y_h)"),
        Line2D([], [], color="red", marker="o", ms=4, label="contact_points, inward contact_normals"),
    ], loc="upper left", fontsize=7.5, frameon=True, framealpha=0.85)
    ax.set_title(f"(a) grasp {g} of the mug: every GraspSet field is in the OBJECT frame", fontsize=10)

    # (b) the hand in its own base frame (side view) -------------------------------------------
    bx = fig.add_subplot(grid[1])
    q0 = hand.open_preshape()
    for s in hand_wire(hand, q0, np.eye(4)):
        bx.plot(s[:, 0], s[:, 2], color="tab:blue", lw=0.5, alpha=0.5)
    G = hand.frame_pose("gcp", q0)
    bx.annotate("", xy=(0.06, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=2))
    bx.annotate("", xy=(0, 0.06), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=2))
    bx.text(0.064, 0, "x_h", color="tab:red", fontweight="bold", va="center")
    bx.annotate("", xy=(-0.06, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1, ls="--"))
    bx.text(0.003, 0.062, "z_h (toward the fingertips)", color="tab:blue", fontweight="bold", fontsize=8)
    bx.text(0.004, -0.006, "hand base (wrist centre)\ny_h into the page (index -> pinky)", fontsize=8, va="top")
    bx.text(-0.06, -0.006, "-x_h: palm side (thumb)", fontsize=8, va="top", ha="center")
    gc, gz = G[:3, 3], G[:3, 2]
    bx.plot(gc[0], gc[2], "ko", ms=6)
    tail = gc - 0.05 * gz
    bx.annotate("", xy=(gc[0], gc[2]), xytext=(tail[0], tail[2]),
                arrowprops=dict(arrowstyle="-|>", color="tab:orange", lw=2.5))
    bx.text(gc[0] + 0.006, gc[2] - 0.004, "gcp", fontweight="bold")
    bx.text(-0.125, 0.125,
            f"approach = gcp z axis\n= ({gz[0]:+.3f}, {gz[1]:+.3f}, {gz[2]:+.3f})\nin the hand base frame",
            color="tab:orange", fontsize=8)
    tcp = hand.frame_pose("tcp", q0)[:3, 3]
    bx.plot(tcp[0], tcp[2], "s", color="grey", ms=5)
    bx.text(tcp[0] + 0.005, tcp[2], "tcp", color="grey", fontsize=8, va="center")
    bx.text(-0.125, 0.268, "exports: poses[g], the hand base in the object frame\n"
                           "  CSV     x y z (m), qx qy qz qw\n"
                           "  MoveIt  grasp_pose in --frame (m, x y z w);\n"
                           "          approach, retreat 'back' in hand_base\n"
                           "  GraspIt (w x y z)[x y z] in mm",
            fontsize=7.5, family="monospace", va="top",
            bbox=dict(boxstyle="round", facecolor="white", edgecolor="grey", alpha=0.9))
    bx.set_aspect("equal")
    bx.set_xlim(-0.13, 0.1)
    bx.set_ylim(-0.03, 0.275)
    bx.set_xlabel("x_h (m)")
    bx.set_ylabel("z_h (m)")
    bx.grid(alpha=0.25)
    bx.set_title("(b) the ARMAR-IIIb hand, open (q = 0), in the HAND BASE frame (side view)\n"
                 "MoveIt's pre_grasp_approach direction is this gcp z axis", fontsize=10)
    fig.suptitle("matgrasp frames: GraspSet fields and exports (docs/frames.md)", fontsize=12)
    print(f"wrote {save_figure(fig, OUT)} (grasp {g}, epsilon {gs.epsilon[g]:.4f})")


if __name__ == "__main__":
    main()
