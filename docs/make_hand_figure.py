"""Writes the pictures of the bundled hands in docs/hands.md: docs/barrett_bh8_282.png (the
BarrettHand BH8-282 open, spread and closing, and its best planned grasp of the bundled bottle)
and docs/robotiq_2f85.png (the 2F-85-sized gripper open, half and fully closed, and its best
planned grasp of the bundled box with patch contacts) and docs/allegro_right.png (the
Allegro-kinematics hand open and closing, and its best planned grasp of the bottle). A development tool (not installed code);
run from the repository root:

    PYTHONPATH=python .venv/bin/python docs/make_hand_figure.py
"""

from __future__ import annotations

import math
import pathlib

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.viz.figures import _equal_axes, _shape_edges, draw_object, new_figure, save_figure

OUT = pathlib.Path(__file__).resolve().parent / "barrett_bh8_282.png"
HAND = "barrett_bh8_282"
GRIPPER_OUT = pathlib.Path(__file__).resolve().parent / "robotiq_2f85.png"
GRIPPER = "robotiq_2f85"
ALLEGRO_OUT = pathlib.Path(__file__).resolve().parent / "allegro_right.png"
ALLEGRO = "allegro_right"
# by the first two letters of a link's name: Barrett's fingers f1-f3, the gripper's left / right
COLOURS = {"hand_base": "0.35", "f1": "tab:blue", "f2": "tab:orange", "f3": "tab:green", "le": "tab:blue",
           "ri": "tab:orange"}


def allegro_colour(link: str) -> str:
    """The Allegro model's links link_0-3 (index), 4-7 (middle), 8-11 (ring), 12-15 (thumb)."""
    if not link.startswith("link_"):
        return COLOURS["hand_base"]
    return ("tab:blue", "tab:orange", "tab:purple", "tab:green")[int(link.split("_")[1]) // 4]


def draw_hand(ax, hand, q, T=np.eye(4), lw=0.9, label_tips=True, colour_of=None):
    """The hand's collision shapes at DoFs q (moved by T), coloured per finger (by the first two
    letters of the link's name, or ``colour_of(link name)``); returns the points."""
    names = [l.name for l in hand.links]
    pts = []
    for shape, local in zip(hand.collision_shapes, hand.shape_poses(q)):
        M = T @ local
        segs = _shape_edges(shape) @ M[:3, :3].T + M[:3, 3]
        colour = colour_of(names[shape.link]) if colour_of else COLOURS.get(names[shape.link][:2], COLOURS["hand_base"])
        for s in segs:
            ax.plot(*s.T, color=colour, lw=lw)
        pts.append(segs.reshape(-1, 3))
    if label_tips:
        for k in (1, 2, 3):
            p = (T @ hand.frame_pose(f"f{k}_tip", q))[:3, 3]
            ax.scatter(*p, color=COLOURS[f"f{k}"], s=14, depthshade=False)
            ax.text(*(p + [0, 0, 0.012]), f"F{k}", color=COLOURS[f"f{k}"], fontsize=8, ha="center")
    return np.vstack(pts)


def gripper_figure():
    hand = matgrasp.load_hand(GRIPPER)
    panels = [("open: q = 0\n(pads 86 mm apart)", 0.0, (10, -90)), ("q = 0.4 rad", 0.4, (10, -90)),
              ("closed: q = 0.8 rad\n(pads 1.5 mm apart)", 0.8, (20, -60))]
    mesh = matgrasp.load_mesh(bundled_objects()["box"])
    gs = matgrasp.plan_grasps(mesh, hand=GRIPPER, samples=5000, max_seeds=16, patch_grid=3, threads=1)
    g = int(gs.best(1)[0])
    fig = new_figure(16, 4.6)
    for n, (title, q, view) in enumerate(panels):
        ax = fig.add_subplot(1, 4, n + 1, projection="3d")
        pts = draw_hand(ax, hand, np.array([q]), label_tips=False)
        _equal_axes(ax, pts)
        ax.view_init(*view)
        ax.set_title(title, fontsize=9)
    ax = fig.add_subplot(1, 4, 4, projection="3d")
    V = draw_object(ax, mesh, alpha=0.3)
    pts = draw_hand(ax, hand, gs.joint_values[g], gs.poses[g], lw=0.7, label_tips=False)
    p, _ = gs.contacts(g)
    if len(p):
        ax.scatter(*p.T, color="red", s=10, depthshade=False)
    _equal_axes(ax, np.vstack([V, pts]))
    ax.set_title(f"box, best planned grasp (patch_grid=3): force closure,\nepsilon {gs.epsilon[g]:.3f}, "
                 f"{len(p)} contacts, q = {gs.joint_values[g][0]:.2f} rad", fontsize=9)
    fig.text(0.5, 0.01, "Robotiq 2F-85-sized gripper (data/hands/robotiq_2f85.urdf): collision shapes; "
             "left finger blue, right orange, housing grey; contacts red", fontsize=10, ha="center")
    save_figure(fig, GRIPPER_OUT)
    print(f"wrote {GRIPPER_OUT}")


def allegro_figure():
    hand = matgrasp.load_hand(ALLEGRO)
    n = hand.num_dofs
    held = matgrasp.hand_description(hand).urdf_joint_values(np.zeros(n))  # the hand file's thumb
    panels = [("open: every flexion joint 0\n(thumb held turned in: joints 12, 13 = "
               f"{held['joint_12']:g}, {held['joint_13']:g} rad)", np.zeros(n), (15, -40)),
              ("flexion joints 0.6 rad", np.full(n, 0.6), (15, -40)),
              ("flexion joints 1.2 rad", np.full(n, 1.2), (15, -40))]
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand=ALLEGRO, samples=5000, max_seeds=16, threads=1)
    g = int(gs.best(1)[0])
    fig = new_figure(16, 4.6)
    for k, (title, q, view) in enumerate(panels):
        ax = fig.add_subplot(1, 4, k + 1, projection="3d")
        pts = draw_hand(ax, hand, q, label_tips=False, colour_of=allegro_colour)
        _equal_axes(ax, pts)
        ax.view_init(*view)
        ax.set_title(title, fontsize=9)
    ax = fig.add_subplot(1, 4, 4, projection="3d")
    V = draw_object(ax, mesh, alpha=0.3)
    pts = draw_hand(ax, hand, gs.joint_values[g], gs.poses[g], lw=0.7, label_tips=False, colour_of=allegro_colour)
    p, _ = gs.contacts(g)
    if len(p):
        ax.scatter(*p.T, color="red", s=16, depthshade=False)
    _equal_axes(ax, np.vstack([V, pts]))
    ax.set_title(f"bottle, best planned grasp: force closure,\nepsilon {gs.epsilon[g]:.3f}, {len(p)} contacts", fontsize=9)
    fig.text(0.5, 0.01, "Allegro-kinematics hand (data/hands/allegro_right.urdf + .toml): collision shapes; index "
             "blue, middle orange, ring purple, thumb green, palm grey; contacts red", fontsize=10, ha="center")
    save_figure(fig, ALLEGRO_OUT)
    print(f"wrote {ALLEGRO_OUT}")


def main():
    allegro_figure()
    gripper_figure()
    hand = matgrasp.load_hand(HAND)
    deg = math.pi / 180
    panels = [
        ("open: q = 0, spread 0\n(F1, F2 opposite F3)", np.zeros(4), (20, -60)),
        ("spread 90 deg (q0 = -90 deg),\nfingers 70 deg (distal +23 deg)", np.array([-90, 70, 70, 70]) * deg,
         (35, -15)),
        ("spread 0, fingers 100 deg\n(distal 40 + 33 deg)", np.array([0, 100, 100, 100]) * deg, (5, -90)),
    ]
    mesh = matgrasp.load_mesh(bundled_objects()["bottle"])
    gs = matgrasp.plan_grasps(mesh, hand=HAND, samples=5000, max_seeds=8, threads=1)
    g = int(gs.best(1)[0])

    fig = new_figure(16, 4.6)
    for n, (title, q, view) in enumerate(panels):
        ax = fig.add_subplot(1, 4, n + 1, projection="3d")
        pts = draw_hand(ax, hand, q)
        _equal_axes(ax, pts)
        ax.view_init(*view)
        ax.set_title(title, fontsize=9)
    ax = fig.add_subplot(1, 4, 4, projection="3d")
    V = draw_object(ax, mesh, alpha=0.3)
    pts = draw_hand(ax, hand, gs.joint_values[g], gs.poses[g], lw=0.7, label_tips=False)
    p, _ = gs.contacts(g)
    if len(p):
        ax.scatter(*p.T, color="red", s=16, depthshade=False)
    _equal_axes(ax, np.vstack([V, pts]))
    q = np.degrees(gs.joint_values[g][1:])
    ax.set_title(f"bottle, best planned grasp: force closure,\nepsilon {gs.epsilon[g]:.3f}, fingers "
                 + ", ".join(f"{v:.0f}" for v in q) + " deg", fontsize=9)
    fig.text(0.5, 0.01, "BarrettHand BH8-282 (data/hands/barrett_bh8_282.urdf): collision shapes; "
             "F1 blue, F2 orange, F3 green, palm grey; contacts red", fontsize=10, ha="center")
    save_figure(fig, OUT)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
