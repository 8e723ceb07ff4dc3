"""Two builds of the C++ core side by side: planning for one table (``plan_for_placement``)
and its robustness rating, in CPU seconds, alternating between the working tree's build and a
baseline ``_core`` module, and whether both plan the same grasps to the bit.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_builds.py --baseline-so /tmp/base_core.so
    PYTHONPATH=python .venv/bin/python benchmarks/bench_builds.py --quick   # the build against itself

Make the baseline module from an earlier commit, e.g. ``git stash; cmake --build
build/cp311-cp311-linux_x86_64; cp build/cp311-cp311-linux_x86_64/_core*.so
/tmp/base_core.so; git stash pop`` and build again. Each run is its own process (CPU time of
the process, so a busy machine stretches both alike); the bundled objects (dev: tuned on) in
one resting pose each, drawn with its probability (seed 0), ARMAR-IIIb hand. The ratio of one
run is the figure: absolute times drift on shared machines.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _worker(names, max_seeds) -> dict:
    """{object: (plan CPU s, robustness CPU s, digest of the grasp set)} in this process."""
    import matgrasp
    from matgrasp.execution.placement import dropped_placements, plan_for_placement
    from matgrasp.planning.robustness import with_robustness
    from matgrasp.resources import bundled_objects
    out = {}
    for name in names:
        mesh = matgrasp.load_mesh(bundled_objects()[name])
        placement = dropped_placements(mesh, 1, seed=0)[0]
        options = {} if max_seeds is None else {"max_seeds": max_seeds}
        t = time.process_time()
        gs = plan_for_placement(mesh, placement, robustness=False, **options)
        t1 = time.process_time()
        gs = with_robustness(gs, mesh)
        t2 = time.process_time()
        h = hashlib.sha256()
        for a in (gs.status, gs.epsilon, gs.poses, gs.joint_values, gs.robustness):
            h.update(np.ascontiguousarray(a).tobytes())
        out[name] = (t1 - t, t2 - t1, h.hexdigest()[:16], int(gs.force_closure.sum()))
    return out


def _baseline_tree(so: pathlib.Path, into: pathlib.Path) -> pathlib.Path:
    """A copy of the package this interpreter imports, with ``so`` as its core (and the same
    data); returns the folder to put on PYTHONPATH."""
    import matgrasp
    from matgrasp.resources import data_dir
    src = pathlib.Path(matgrasp.__file__).resolve().parent
    pkg = into / "python" / "matgrasp"
    shutil.copytree(src, pkg, ignore=shutil.ignore_patterns("_core*.so", "__pycache__"))
    shutil.copy2(so, pkg / ("_core" + sysconfig.get_config_var("EXT_SUFFIX")))
    if not (pkg / "data").is_dir():
        (into / "data").symlink_to(data_dir())
    return into / "python"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline-so", type=pathlib.Path, help="the baseline build's _core module")
    ap.add_argument("--names", nargs="*", default=None, help="bundled objects (default: all eight)")
    ap.add_argument("--rounds", type=int, default=2, help="alternating runs of each build")
    ap.add_argument("--quick", action="store_true", help="two objects, 16 seeds, one round: a smoke test")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        spec = json.loads(args.worker)
        print(json.dumps(_worker(spec["names"], spec["max_seeds"])))
        return 0
    import matgrasp
    from matgrasp.resources import bundled_objects
    if args.baseline_so is None and args.quick:
        args.baseline_so = pathlib.Path(matgrasp._core.__file__)   # the build against itself
    if args.baseline_so is None or not args.baseline_so.is_file():
        ap.error(f"--baseline-so: expected the baseline build's _core module, got {args.baseline_so}")
    names = args.names or list(bundled_objects())
    max_seeds = None
    if args.quick:
        names, max_seeds, args.rounds = names[:2], 16, 1
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=ROOT).stdout.strip() or "?"
    print(f"commit {commit} (+ working tree) against {args.baseline_so}; load average {os.getloadavg()[0]:.2f}; "
          f"bundled objects (dev, tuned on), one drop each; CPU seconds per process", flush=True)
    with tempfile.TemporaryDirectory(prefix="matgrasp-baseline-") as tmp:
        this = pathlib.Path(matgrasp.__file__).resolve().parents[1]
        builds = {"baseline": str(_baseline_tree(args.baseline_so, pathlib.Path(tmp))), "this": str(this)}
        runs = {k: [] for k in builds}
        spec = json.dumps({"names": names, "max_seeds": max_seeds})
        for r in range(args.rounds):
            for label, path in builds.items():
                env = dict(os.environ, PYTHONPATH=path)
                p = subprocess.run([sys.executable, __file__, "--worker", spec], env=env, capture_output=True,
                                   text=True)
                if p.returncode:
                    print(p.stderr[-2000:], file=sys.stderr)
                    return 1
                runs[label].append(json.loads(p.stdout.strip().splitlines()[-1]))
                total = sum(v[0] + v[1] for v in runs[label][-1].values())
                print(f"round {r + 1} {label}: {total:.1f} s", flush=True)
    print("| object | force closure | same grasps | plan s: baseline / this | robustness s: baseline / this |")
    print("|---|---|---|---|---|")
    sums = np.zeros((2, 2))
    for name in names:
        b = np.array([[run[name][0], run[name][1]] for run in runs["baseline"]]).min(axis=0)
        t = np.array([[run[name][0], run[name][1]] for run in runs["this"]]).min(axis=0)
        sums += (b, t)
        same = runs["baseline"][0][name][2] == runs["this"][0][name][2]
        print(f"| {name} | {runs['this'][0][name][3]} | {'yes' if same else 'NO'} | {b[0]:.2f} / {t[0]:.2f} | "
              f"{b[1]:.2f} / {t[1]:.2f} |")
    print(f"\nbest of {args.rounds} per object; planning {sums[0, 0]:.1f} / {sums[1, 0]:.1f} s ({sums[0, 0] / sums[1, 0]:.2f}x), "
          f"robustness {sums[0, 1]:.1f} / {sums[1, 1]:.1f} s ({sums[0, 1] / sums[1, 1]:.2f}x), "
          f"together {sums[0].sum() / sums[1].sum():.2f}x less CPU")
    return 0


if __name__ == "__main__":
    sys.exit(main())
