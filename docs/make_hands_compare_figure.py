"""Writes docs/hands_compare.png: the bundled bottle grasped by each bundled hand, its planned
grasp of largest epsilon (the grippers planned with patch contacts), each with what
DexGraspBench's six-force test made of it on the floating-hand rig (friction 0.6, torsional
friction 0.02 m). A development tool (not installed code); run from the repository root:

    PYTHONPATH=python .venv/bin/python docs/make_hands_compare_figure.py
"""

from __future__ import annotations

import pathlib

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import FloatingHandRig, PhysicsSettings, sim_object
from matgrasp.viz.figures import draw_grasp, new_figure, save_figure

OUT = pathlib.Path(__file__).resolve().parent / "hands_compare.png"
OBJECT = "bottle"
#: hand, patch_grid (flat pads need patch contacts), label
HANDS = [("armar3_right", 0, "ARMAR-IIIb"), ("barrett_bh8_282", 0, "BarrettHand BH8-282"),
         ("allegro_right", 0, "Allegro-kinematics hand"), ("robotiq_2f85", 3, "2F-85-sized gripper"),
         ("parallel_jaw", 3, "parallel jaw")]
DEXGRASPBENCH = PhysicsSettings(friction=0.6, condim=4, torsional=0.02)


def main():
    mesh = matgrasp.load_mesh(bundled_objects()[OBJECT])
    fig = new_figure(13.5, 9.6)
    for n, (name, patch_grid, label) in enumerate(HANDS):
        hand = matgrasp.load_hand(name)
        gs = matgrasp.plan_grasps(mesh, hand=name, seed=0, patch_grid=patch_grid)
        g = int(gs.best(1)[0])
        rig = FloatingHandRig(sim_object(mesh, OBJECT, friction=0.6), hand=name, settings=DEXGRASPBENCH)
        order = [list(gs.dof_names).index(d) for d in rig.dofs]
        r = rig.force_test(gs.poses[g], gs.joint_values[g][order])
        ax = fig.add_subplot(2, 3, n + 1, projection="3d")
        draw_grasp(ax, mesh, hand, gs, g, normals=False, lw=0.6)
        verdict = "held" if r.held() else "lost"
        ax.set_title(f"{label}\n{int(gs.force_closure.sum())} of {len(gs)} grasps force closure; best: "
                     f"epsilon {gs.epsilon[g]:.3f}\nsix forces: {verdict} (at most {100 * max(r.moved):.1f} cm moved, "
                     f"{max(r.turned):.0f} deg turned)", fontsize=9)
        print(f"{name}: grasp {g}, epsilon {gs.epsilon[g]:.4f}, six forces {verdict}", flush=True)
    fig.suptitle(f"The bundled {OBJECT}, the best planned grasp of each bundled hand (red: its contacts)",
                 fontsize=11)
    print(save_figure(fig, OUT))


if __name__ == "__main__":
    main()
