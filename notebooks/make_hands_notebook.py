"""Writes notebooks/hands.ipynb from the cell sources below (run after editing them):

    python notebooks/make_hands_notebook.py

Outputs are not stored; tests/python/test_notebooks.py executes it with
MATGRASP_NOTEBOOK_QUICK=1 (two objects, fewer samples and grasps), as `jupyter execute` would.
Files it writes go to $MATGRASP_NOTEBOOK_OUT, by default out/ beside it (gitignored).
"""

import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = pathlib.Path(__file__).resolve().parent

CELLS = [
    new_markdown_cell("""# Comparing hands: the same objects planned and tested with every bundled hand

The planner is not specific to ARMAR-IIIb's hand: any hand from a URDF (with a hand file where
its conventions differ, docs/hands.md) plans with the same method. This notebook plans the
bundled objects with each bundled hand, then tries a few planned force-closure grasps of each
in physics: the hand alone on the floating-hand rig, under DexGraspBench's six-force test
(friction 0.6, torsional friction 0.02 m). The two grippers have flat pads and plan with patch
contacts (`patch_grid=3`).

Set `MATGRASP_NOTEBOOK_QUICK=1` for a fast run (the test suite does); the full run takes
several minutes per hand. The figures of docs/hands.md come from `benchmarks/bench_floating_hand.py`."""),
    new_code_cell("""import json, os, pathlib, time
import numpy as np
import matplotlib.pyplot as plt
import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import FloatingHandRig, PhysicsSettings, sim_object

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
OUT = pathlib.Path(os.environ.get("MATGRASP_NOTEBOOK_OUT", "out"))  # what this notebook writes (notebooks/out/ is gitignored)
OUT.mkdir(parents=True, exist_ok=True)
HANDS = {"armar3_right": 0, "barrett_bh8_282": 0, "allegro_right": 0, "robotiq_2f85": 3, "parallel_jaw": 3}  # hand: patch_grid
OBJECTS = ["bottle", "box"] if QUICK else list(bundled_objects())
PLAN = dict(samples=5000, max_seeds=16) if QUICK else {}
PER_OBJECT = 2 if QUICK else 10                       # force-closure grasps tried in physics per object
meshes = {name: matgrasp.load_mesh(bundled_objects()[name]) for name in OBJECTS}
print(matgrasp.bundled_hands())"""),
    new_markdown_cell("""## Planning: force-closure grasps per hand and object

`plan_grasps(mesh, hand=...)` with each hand; the count of force-closure grasps among those
tried, and the planning time."""),
    new_code_cell("""plans, rows = {}, []
for hand, patch_grid in HANDS.items():
    for name, mesh in meshes.items():
        t0 = time.perf_counter()
        gs = matgrasp.plan_grasps(mesh, hand=hand, seed=0, patch_grid=patch_grid, **PLAN)
        plans[hand, name] = gs
        rows.append(dict(hand=hand, object=name, tried=len(gs), force_closure=int(gs.force_closure.sum()),
                         seconds=round(time.perf_counter() - t0, 2)))
print(f"{'hand':16s}" + "".join(f"{o:>10s}" for o in OBJECTS))
for hand in HANDS:
    print(f"{hand:16s}" + "".join(f"{r['force_closure']:>5d}/{r['tried']:<4d}" for r in rows if r["hand"] == hand))"""),
    new_code_cell("""fig, ax = plt.subplots(figsize=(9, 3.5))
width = 0.8 / len(HANDS)
for k, hand in enumerate(HANDS):
    share = [next(r["force_closure"] / max(1, r["tried"]) for r in rows if r["hand"] == hand and r["object"] == o)
             for o in OBJECTS]
    ax.bar(np.arange(len(OBJECTS)) + k * width, share, width, label=hand)
ax.set_xticks(np.arange(len(OBJECTS)) + 0.4 - width / 2, OBJECTS)
ax.set_ylabel("share of tried grasps\\nthat are force closure")
ax.legend(fontsize=8, ncol=len(HANDS), loc="upper center", bbox_to_anchor=(0.5, -0.12))
fig.savefig(OUT / "hands_force_closure.png", dpi=100, bbox_inches="tight")"""),
    new_markdown_cell("""## Physics: do the planned force-closure grasps hold?

Each drawn grasp is closed on the floating-hand rig with the squeeze in zero gravity, then a
force of about m g pushes the object along +-x, +-y, +-z in turn, 2 s each
(`FloatingHandRig.force_test`); it holds when the object moved less than 5 cm and turned less
than 15 degrees under every force."""),
    new_code_cell("""DEXGRASPBENCH = PhysicsSettings(friction=0.6, condim=4, torsional=0.02)
held = {}
for hand in HANDS:
    for name, mesh in meshes.items():
        gs = plans[hand, name]
        fc = np.flatnonzero(gs.force_closure)
        drawn = np.sort(np.random.default_rng(0).permutation(fc)[:PER_OBJECT])
        rig = FloatingHandRig(sim_object(mesh, name, friction=0.6), hand=hand, settings=DEXGRASPBENCH)
        order = [list(gs.dof_names).index(d) for d in rig.dofs]
        held[hand, name] = [bool(rig.force_test(gs.poses[g], gs.joint_values[g][order]).held()) for g in drawn]
for hand in HANDS:
    ok = sum(sum(held[hand, o]) for o in OBJECTS)
    n = sum(len(held[hand, o]) for o in OBJECTS)
    print(f"{hand:16s} {ok}/{n} planned force-closure grasps held the six forces")
(OUT / "hands_notebook.json").write_text(json.dumps(dict(
    plans=rows, held={f"{h}/{o}": v for (h, o), v in held.items()}), indent=1))"""),
]


def main():
    for k, cell in enumerate(CELLS):  # stable ids: regenerating changes only what was edited
        cell.id = f"hands-{k}"
    nb = new_notebook(cells=CELLS, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                            "language": "python"}})
    nbformat.write(nb, HERE / "hands.ipynb")
    print("wrote", HERE / "hands.ipynb")


if __name__ == "__main__":
    main()
