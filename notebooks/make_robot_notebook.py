"""Writes notebooks/robot.ipynb from the cell sources below (run after editing them):

    python notebooks/make_robot_notebook.py

Outputs are not stored; tests/python/robot/test_robot_notebook.py executes it with
MATGRASP_NOTEBOOK_QUICK=1 (a smaller reachability map and fewer grasps), as `jupyter execute` would.
Files it writes go to $MATGRASP_NOTEBOOK_OUT, by default out/ beside it (gitignored).
"""

import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = pathlib.Path(__file__).resolve().parent

CELLS = [
    new_markdown_cell("""# The robot: ARMAR-IIIb at the table, its reachability and the grasps it can execute

The robot layer of matgrasp (Przybylski et al. 2012, Sec. II-E): the project's own model of
ARMAR-IIIb's upper body (`data/robots/armar3b.urdf`), the reachability space of its torso and
right arm (after Vahrenkamp et al.), and the selection of the planned grasps of one bundled
object standing on the table in front of the robot: map first, then IK with collision checks
against the table, the object and the robot itself, ranked by epsilon.

Robot frame: the platform origin on the floor, x = the robot's right, y = forward, z = up.
Set `MATGRASP_NOTEBOOK_QUICK=1` for a fast run (the test suite does)."""),
    new_code_cell("""import json, os, pathlib, time
import numpy as np
import matplotlib.pyplot as plt
import matgrasp
from matgrasp.robot import load_robot, standard_scene, ReachabilityMap, FoldedReachabilityMap, select_grasps

QUICK = os.environ.get("MATGRASP_NOTEBOOK_QUICK") == "1"
OUT = pathlib.Path(os.environ.get("MATGRASP_NOTEBOOK_OUT", "out"))  # what this notebook writes (notebooks/out/ is gitignored)
OUT.mkdir(parents=True, exist_ok=True)
SAMPLES = 100_000 if QUICK else 10_000_000   # reachability samples
robot = load_robot("armar3b")
arm = robot.chain("torso_right_arm")
scene = standard_scene()
print(robot)
print(arm.joint_names)
print("limits (deg):", np.round(np.degrees(np.c_[arm.lower_limits, arm.upper_limits]), 2).tolist())"""),
    new_markdown_cell("""## The model at its zero pose

Frames of the right arm at q = 0, in the robot frame: the upper arm hangs down, the forearm
points forward, and the hand's +z (toward the fingertips) points forward too."""),
    new_code_cell("""q0 = robot.neutral()
for f in ["right_shoulder_1_link", "right_elbow_link", "right_wrist_1_link", "hand_base", "tcp", "gcp",
          "wrist_marker", "left_camera_optical", "right_camera_optical"]:
    T = robot.fk(q0, f)
    print(f"{f:24s} position {np.round(T[:3, 3], 4)}  z axis {np.round(T[:3, 2], 3)}")
cams = robot.stereo_camera(scene.head_q)
print("stereo baseline (m):", round(cams.baseline, 4))"""),
    new_markdown_cell("""## Reachability space

Sampled joint vectors of the torso + arm chain, the GCP's pose binned into 50 mm x 0.2 rad
cells (Simox's defaults). The figure is the horizontal layer 10 cm above the table top: per
position cell, the share of its orientation cells that some sample reached."""),
    new_code_cell("""t = time.perf_counter()
rmap = ReachabilityMap.build(robot, chain="torso_right_arm", frame="gcp", joint_samples=SAMPLES)
print(rmap, f"built in {time.perf_counter() - t:.1f} s")
z = scene.table_top_height + 0.10
frac, xs, ys = rmap.slice_fraction(z)
fig, ax = plt.subplots(figsize=(6.4, 5.4))
r = rmap.position_resolution
im = ax.imshow(100 * frac.T, origin="lower", cmap="viridis",
               extent=(xs[0] - r / 2, xs[-1] + r / 2, ys[0] - r / 2, ys[-1] + r / 2))
fig.colorbar(im, ax=ax, label="reachable orientation cells (%)")
(w, d, _), (cx, cy) = scene.table_size, scene.table_centre_xy
ax.add_patch(plt.Rectangle((cx - w / 2, cy - d / 2), w, d, fill=False, ec="tab:orange", ls="--"))
ax.plot(0, 0.158, "ro")
ax.plot(*scene.object_xy, "w*", ms=12)
ax.set_xlim(min(xs[0], cx - w / 2) - 0.05, max(xs[-1], cx + w / 2) + 0.05)
ax.set_ylim(ys[0] - r / 2, max(ys[-1], cy + d / 2) + 0.05)
ax.set_xlabel("x (m, robot's right)"); ax.set_ylabel("y (m, forward)")
ax.set_title(f"GCP reachability at z = {z:.2f} m \\n(table: orange dashes, hip: red dot, object: star)")
fig.savefig(OUT / "robot_reachability_slice.png", dpi=100, bbox_inches="tight")"""),
    new_markdown_cell("""## Grasps of the bottle on the table

Plan the bottle's grasps (object frame), stand it on the table at the scene's spot, and select:
a map drops the grasps whose cell was never reached; IK (with random restarts) confirms the
rest, checks the arm against the table, the bottle and the robot itself, and solves the
pre-grasp 10 cm back along the approach.

Which map: at Simox's 50 mm x 0.2 rad, ten million samples leave most reachable cells empty
(benchmarks/README_robot.md: 70 % of the IK-solvable table poses fall in empty cells), so as a
pre-filter it would drop most good grasps. The map folded over the hip yaw at 50 mm x 0.4 rad
misses 5.5 % of them with ten million samples; its false positives only cost an IK call,
which confirms every grasp anyway. The same grasps selected by IK alone show what the map
lost (more in the quick setting, with a small map)."""),
    new_code_cell("""mesh = matgrasp.load_mesh(matgrasp.resources.bundled_objects()["bottle"])
gs = matgrasp.plan_grasps(mesh, seed=0, max_seeds=12 if QUICK else 64)
T_obj = scene.object_pose()
coarse = FoldedReachabilityMap.build(robot, chain="torso_right_arm", frame="gcp", joint_samples=SAMPLES,
                                     resolution=(0.05, 0.4))
sel_map = select_grasps(gs, T_obj, robot, reachability=coarse, object_mesh=mesh, scene=scene)
sel = select_grasps(gs, T_obj, robot, object_mesh=mesh, scene=scene)
print(gs)
print(coarse)
print("with the map:", sel_map)
print("IK only:     ", sel)
for k in range(min(5, len(sel))):
    print(f"grasp {sel.index[k]:4d}  epsilon {sel.epsilon[k]:.4f}  joint-limit margin {sel.joint_limit_margin[k]:.3f}"
          f"  q (deg) {np.round(np.degrees(sel.q[k]), 1).tolist()}")
with open(OUT / "robot_notebook.json", "w") as f:  # read back by the test suite
    json.dump({"grasps": len(gs), "selected": len(sel), "selected_with_map": len(sel_map),
               "dropped": sel.dropped(), "dropped_with_map": sel_map.dropped(),
               "best_epsilon": float(sel.epsilon[0]) if len(sel) else None}, f)"""),
    new_code_cell("""def arm_points(q_chain):
    full = arm.full_q(q_chain)
    names = ["hip_yaw_link", "right_arm_base", "right_elbow_link", "right_wrist_1_link", "hand_base", "tcp"]
    return np.array([robot.fk(full, n)[:3, 3] for n in names])

fig, (top, side) = plt.subplots(1, 2, figsize=(11, 5))
V = mesh.vertices @ T_obj[:3, :3].T + T_obj[:3, 3]
for ax, (i, j), label in ((top, (0, 1), ("x (m)", "y (m)")), (side, (1, 2), ("y (m)", "z (m)"))):
    ax.scatter(V[::20, i], V[::20, j], s=1, c="tab:orange")
    for k in range(min(3, len(sel)))[::-1]:
        P = arm_points(sel.q[k])
        ax.plot(P[:, i], P[:, j], "-o", ms=3, lw=2.5 if k == 0 else 1, alpha=1 if k == 0 else 0.5,
                label=f"grasp {sel.index[k]} (epsilon {sel.epsilon[k]:.3f})")
        pre = sel.pregrasp_poses[k][:3, 3]
        ax.plot(pre[i], pre[j], "kx")
    ax.set_xlabel(label[0]); ax.set_ylabel(label[1]); ax.set_aspect("equal")
(w, d, th), (cx, cy) = scene.table_size, scene.table_centre_xy
top.add_patch(plt.Rectangle((cx - w / 2, cy - d / 2), w, d, fill=False, ls="--"))
side.add_patch(plt.Rectangle((cy - d / 2, scene.table_top_height - th), d, th, color="0.6"))
top.set_title("top view: selected grasps (x: pre-grasp hand base)")
side.set_title("side view")
handles, labels = side.get_legend_handles_labels()  # drawn worst first, listed best first
side.legend(handles[::-1], labels[::-1], loc="upper left", bbox_to_anchor=(0.0, -0.2), fontsize=8,
            title="selected grasps, best first", title_fontsize=8)  # below the side view, not over it
fig.savefig(OUT / "robot_selected_grasps.png", dpi=100, bbox_inches="tight")"""),
]


def main():
    for k, cell in enumerate(CELLS):  # stable ids: regenerating changes only what was edited
        cell.id = f"robot-{k}"
    nb = new_notebook(cells=CELLS, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                            "language": "python"}})
    nbformat.write(nb, HERE / "robot.ipynb")
    print("wrote", HERE / "robot.ipynb")


if __name__ == "__main__":
    main()
