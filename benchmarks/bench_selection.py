"""Grasp selection in execution (``select_for_execution``, the physics check off) with the arm's
reachability map as its first filter, and, side by side on the same tables, by IK alone (the
baseline), and by IK alone with solve_ik's Python loop (the baseline before the loop went to C++). It reports the time and whether the same grasps are chosen. With ``--recall`` it also
reports the map's recall and precision against selection's IK, over every force-closure grasp of
every table.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_selection.py --recall                 # dev
    PYTHONPATH=python .venv/bin/python benchmarks/bench_selection.py --split test --recall    # test
    PYTHONPATH=python .venv/bin/python benchmarks/bench_selection.py --quick

Tables: each object in one resting pose drawn with its probability (seed 0), planned for it
(``plan_for_placement``), at the standard scene's spot, turned by each of ``--yaws``. The map's
settings (``robot/execution_map.py``) were chosen on the development split: the eight bundled
objects. The test split is the held-out objects of ``unseen_objects.py`` (random objects
500-999 and the even shared meshes), ``--per-source`` of each. The header names the commit and
the load: compare the ratio within one run, not times across runs.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import unseen_objects  # noqa: E402

import matgrasp  # noqa: E402
from matgrasp.execution.placement import dropped_placements, plan_for_placement  # noqa: E402
from matgrasp.execution.sequence import ExecutionOptions, select_for_execution  # noqa: E402
from matgrasp.robot import load_robot, standard_scene  # noqa: E402
from matgrasp.robot.execution_map import EXECUTION_MAP_SAMPLES, execution_map  # noqa: E402
from matgrasp.robot.ik import solve_ik  # noqa: E402
from matgrasp.robot.selection import SelectionOptions, grasp_poses_in, map_reachable  # noqa: E402


def ik_truth(gs, object_pose, robot) -> np.ndarray:
    """(F,) whether selection's IK reaches each force-closure grasp's hand pose (no collisions:
    the map is kinematic), with selection's own options and per-grasp seeds."""
    o = SelectionOptions()
    kc = robot.chain(o.chain)
    hand, _, _ = grasp_poses_in(gs, object_pose, o.distances[0])
    return np.array([solve_ik(kc, hand[g], frame="hand_base", options=o.ik, seed=o.seed + int(g)).success
                     for g in np.flatnonzero(gs.force_closure)])


@contextlib.contextmanager
def python_ik():
    """Every ``solve_ik`` of matgrasp's modules runs its Python loop (native=False): grasp
    selection as it was before the loop went to C++, the baseline of the "IK in Python" column."""
    import matgrasp.robot.ik as ik
    original = ik.solve_ik
    patched = functools.partial(original, native=False)
    users = [m for name, m in list(sys.modules.items())
             if name.startswith("matgrasp") and getattr(m, "solve_ik", None) is original]
    for m in users:
        m.solve_ik = patched
    try:
        yield
    finally:
        for m in users:
            m.solve_ik = original


def map_verdict(gs, object_pose, robot, rmap) -> np.ndarray:
    """(F,) the map's verdict on each force-closure grasp, as selection asks it."""
    o = SelectionOptions()
    hand, _, _ = grasp_poses_in(gs, object_pose, o.distances[0])
    return map_reachable(rmap, robot.chain(o.chain), hand[np.flatnonzero(gs.force_closure)], o.map_neighbours)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--split", choices=("dev", "test"), default="dev",
                    help="dev: the bundled objects (the map's settings were chosen on them); test: held-out objects")
    ap.add_argument("--per-source", type=int, default=4, help="test split: objects drawn per source (seed 0)")
    ap.add_argument("--yaws", type=float, nargs="+", default=[0.0, 1.3], help="turns of each table (rad)")
    ap.add_argument("--samples", type=int, default=EXECUTION_MAP_SAMPLES, help="the map's joint samples")
    ap.add_argument("--recall", action="store_true", help="also the map against IK on every force-closure grasp")
    ap.add_argument("--quick", action="store_true", help="one object, one yaw, a small map (seconds): a smoke test")
    args = ap.parse_args(argv)
    if args.split == "dev":
        objs = unseen_objects.objects("dev", ["bundled"])
    else:
        objs = unseen_objects.objects("test", ["random", "shared"], per_source=args.per_source)
    plan_options = {}
    if args.quick:
        objs, args.yaws, args.samples, args.recall = objs[:1], args.yaws[:1], 200_000, True
        plan_options = {"max_seeds": 16, "top": 100}
        cache = tempfile.mkdtemp(prefix="bench_selection_")   # a small map, removed at the end
        os.environ["MATGRASP_CACHE"] = cache
        try:
            return run(args, objs, plan_options)
        finally:
            shutil.rmtree(cache, ignore_errors=True)
    return run(args, objs, plan_options)


def run(args, objs, plan_options) -> int:
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=pathlib.Path(__file__).parent).stdout.strip() or "?"
    robot, scene = load_robot(), standard_scene()
    t = time.perf_counter()
    rmap = execution_map(robot, joint_samples=args.samples)
    print(f"commit {commit}, load average {os.getloadavg()[0]:.1f}, split {args.split}, {len(objs)} objects x "
          f"yaws {args.yaws}; map {rmap} (ready in {time.perf_counter() - t:.1f} s); physics check off")
    print("| object | yaw | force closure | map dropped | IK in Python (before): s, selected | IK only: s, selected, "
          "the same as in Python | with the map: s, selected | same grasps as IK only |"
          + (" IK-reachable | map recall | map precision |" if args.recall else ""))
    print("|---|---|---|---|---|---|---|---|" + ("---|---|---|" if args.recall else ""))
    with_map = ExecutionOptions(physics_check=None, reachability_map_samples=args.samples)
    ik_only = ExecutionOptions(physics_check=None, reachability_map_samples=0)
    total = {"py": 0.0, "ik": 0.0, "map": 0.0}
    same = same_py = tables = reach = accepted = hit = 0
    for obj in objs:
        mesh = matgrasp.load_mesh(obj.path, units=obj.units, target_size=obj.target_size)
        placement = dropped_placements(mesh, 1, seed=0)[0]
        gs = plan_for_placement(mesh, placement, **plan_options)
        for yaw in args.yaws:
            T = placement.object_pose(scene.object_xy, yaw, scene.table_top_height)
            runs = {}
            for label, options, loop in (("py", ik_only, python_ik), ("ik", ik_only, contextlib.nullcontext),
                                         ("map", with_map, contextlib.nullcontext)):
                with loop():
                    t = time.perf_counter()
                    sel = select_for_execution(gs, T, robot, options, scene=scene, object_mesh=mesh)
                    runs[label] = (sel, time.perf_counter() - t)
                total[label] += runs[label][1]
            p, a, b = runs["py"][0], runs["ik"][0], runs["map"][0]
            ok = np.array_equal(a.index, b.index)
            ok_py = np.array_equal(p.index, a.index)
            same, same_py, tables = same + ok, same_py + ok_py, tables + 1
            row = (f"| {obj.name} | {yaw:g} | {int(gs.force_closure.sum())} | {b.dropped().get('unreachable_map', 0)} | "
                   f"{runs['py'][1]:.1f}, {len(p)} | {runs['ik'][1]:.1f}, {len(a)}, {'yes' if ok_py else 'NO'} | "
                   f"{runs['map'][1]:.1f}, {len(b)} | {'yes' if ok else 'no'} |")
            if args.recall:
                truth, verdict = ik_truth(gs, T, robot), map_verdict(gs, T, robot, rmap)
                reach, accepted, hit = reach + int(truth.sum()), accepted + int(verdict.sum()), hit + int((truth & verdict).sum())
                row += (f" {int(truth.sum())} | {(truth & verdict).sum()}/{int(truth.sum())} | "
                        f"{(truth & verdict).sum()}/{int(verdict.sum())} |")
            print(row, flush=True)
    ratio = total["ik"] / max(total["map"], 1e-9)
    print(f"selection: IK in Python {total['py']:.1f} s, IK only {total['ik']:.1f} s "
          f"({total['py'] / max(total['ik'], 1e-9):.2f}x; the same grasps on {same_py} of {tables} tables), "
          f"with the map {total['map']:.1f} s: {ratio:.2f}x IK only, {total['py'] / max(total['map'], 1e-9):.2f}x "
          f"IK in Python; the map's the same grasps as IK only on {same} of {tables} tables")
    if args.recall:
        print(f"the map against IK: recall {hit}/{reach} ({hit / max(reach, 1):.3f}), "
              f"precision {hit}/{accepted} ({hit / max(accepted, 1):.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
