"""Writes docs/contacts_after_squeeze.png: why a grasp the planner rates not force closure can
hold. One of ARMAR-IIIb's planned grasps of the bundled box that is not force closure (drawn by
bench_floating_hand.py's seed): left, the planned hand at first touch with the planner's
contacts; right, the contacts MuJoCo reports once the same grasp is closed with its squeeze on
the floating-hand rig (DexGraspBench's contact model), merged as the planner merges its own,
each panel titled with its force-closure verdict by the planner's measure. A development tool
(not installed code); run from the repository root:

    PYTHONPATH=python .venv/bin/python docs/make_contacts_figure.py
"""

from __future__ import annotations

import pathlib
import sys

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import FloatingHandRig, PhysicsSettings, sim_object
from matgrasp.viz.figures import _equal_axes, draw_grasp, draw_object, new_figure, save_figure

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "benchmarks"))
from bench_floating_hand import chosen_grasps, cluster  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "contacts_after_squeeze.png"
HAND, OBJECT = "armar3_right", "box"
DEXGRASPBENCH = PhysicsSettings(friction=0.6, condim=4, torsional=0.02)


def verdict(points, normals, prepared) -> str:
    if len(points) < 2:
        return "not force closure"
    r = matgrasp.grasp_quality(points, normals, center=prepared.centroid, torque_scale=1.0 / prepared.max_radius)
    return f"force closure (epsilon {r.epsilon:.3f})" if r.force_closure else "not force closure"


def main():
    mesh = matgrasp.load_mesh(bundled_objects()[OBJECT])
    prepared = matgrasp.prepare(mesh)
    hand = matgrasp.load_hand(HAND)
    gs = matgrasp.plan_grasps(mesh, hand=HAND, seed=0)
    _, others = chosen_grasps(gs, 10, 5, np.random.default_rng(0))
    rig = FloatingHandRig(sim_object(mesh, OBJECT, friction=0.6), hand=HAND, settings=DEXGRASPBENCH)
    order = [list(gs.dof_names).index(d) for d in rig.dofs]
    # the first drawn grasp that is not force closure and whose simulated contacts are
    for g in map(int, others):
        raw, raw_n = rig.closed_contacts(gs.poses[g], gs.joint_values[g][order])
        sim, sim_n = cluster(raw, raw_n, matgrasp._core.GraspTrialOptions().cluster_radius)
        if verdict(sim, sim_n, prepared).startswith("force"):
            break
    held = rig.force_test(gs.poses[g], gs.joint_values[g][order]).held()
    planned, planned_n = gs.contacts(g)
    fig = new_figure(10.5, 5.2)
    left = fig.add_subplot(1, 2, 1, projection="3d")
    draw_grasp(left, mesh, hand, gs, g, normals=True, lw=0.6)
    left.set_title(f"planned, at first touch: {len(planned)} contacts\n{verdict(planned, planned_n, prepared)}",
                   fontsize=9)
    right = fig.add_subplot(1, 2, 2, projection="3d")
    V = draw_object(right, mesh, alpha=0.35)
    right.scatter(*sim.T, color="tab:green", s=16, depthshade=False)
    scale = 0.15 * np.ptp(V, axis=0).max()
    for a, d in zip(sim, sim_n):
        right.plot(*np.stack([a, a + scale * d]).T, color="tab:green", lw=1)
    right.scatter(*planned.T, color="red", s=10, depthshade=False)
    _equal_axes(right, np.vstack([V, sim]))
    right.set_title(f"simulated, after the squeeze: {len(sim)} contacts (red: planned)\n"
                    f"{verdict(sim, sim_n, prepared)}; six forces: {'held' if held else 'lost'}", fontsize=9)
    fig.suptitle(f"ARMAR-IIIb, bundled {OBJECT}, planned grasp {g}: the object settles into more contacts", fontsize=10)
    print(save_figure(fig, OUT))


if __name__ == "__main__":
    main()
