"""Epsilon of 8 contacts x 8 cone edges (64 wrenches in R^6): matgrasp vs scipy ConvexHull.

Times, per call and in one run on the same grasps: matgrasp.epsilon_from_wrenches with the
expanding polytope and with qhull, and scipy.spatial.ConvexHull plus the facet scan (what a
Python caller would otherwise write). Each grasp is timed `--repeats` times per method, the
methods interleaved call by call; the figure is the median over all grasps and repeats. Also checks that the three epsilons agree to 1e-9.

    PYTHONPATH=python python3 benchmarks/bench_quality.py [--grasps 100] [--repeats 5] [--quick]

scipy is timed twice: with its default qhull options ("Qt Qx" in 6-D) and with "Q0" (run as "Q0 Qt": scipy always adds "Qt"),
the options matgrasp's own qhull call tries first: the second is the like-for-like figure.
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np
from scipy.spatial import ConvexHull

import matgrasp
from matgrasp.planning.quality import contact_wrenches


def scipy_epsilon(w: np.ndarray, options=None) -> float:
    """scipy's qhull: its default options (None: "Qt Qx" in 6-D; scipy always adds "Qt"), or the options string
    given, falling back as the project's own call does (cpp/src/grasp/quality.cpp: "Q0", then
    "Qt", "Qt Qs", "QJ")."""
    from scipy.spatial import QhullError
    for opts in ([options] if options is None else [options, "Qt", "Qt Qs", "QJ"]):
        try:
            offsets = ConvexHull(w, qhull_options=opts).equations[:, -1]
            return float(-offsets.max()) if (offsets < 0).all() else 0.0
        except QhullError:
            continue
    raise SystemExit("scipy's qhull failed with every option set")


def random_grasp(rng, contacts):
    # Contacts on the unit sphere, normals tilted off the inward radial direction.
    p = rng.normal(size=(contacts, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    n = -p + 0.3 * rng.normal(size=(contacts, 3))
    return p, n / np.linalg.norm(n, axis=1, keepdims=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grasps", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--contacts", type=int, default=8)
    ap.add_argument("--edges", type=int, default=8)
    ap.add_argument("--mu", type=float, default=0.5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--quick", action="store_true", help="5 grasps, one repeat (seconds): a smoke test")
    a = ap.parse_args()
    if a.quick:
        a.grasps, a.repeats = 5, 1

    rng = np.random.default_rng(a.seed)
    inputs = []
    for _ in range(a.grasps):
        p, n = random_grasp(rng, a.contacts)
        inputs.append(contact_wrenches(p, n, mu=a.mu, cone_edges=a.edges, center=np.zeros(3), torque_scale=1.0))

    worst = 0.0
    closures = 0
    for w in inputs:
        ref = scipy_epsilon(w)
        closures += ref > 0
        for method in ("expanding", "hull"):
            worst = max(worst, abs(matgrasp.epsilon_from_wrenches(w, method=method).epsilon - ref))
    if worst > 1e-9:
        raise SystemExit(f"epsilon disagrees with scipy by {worst:.3g}")

    rows = [
        ("matgrasp expanding", lambda w: matgrasp.epsilon_from_wrenches(w, method="expanding").epsilon),
        ("matgrasp qhull", lambda w: matgrasp.epsilon_from_wrenches(w, method="hull").epsilon),
        ("scipy ConvexHull", scipy_epsilon),
        # like for like: the same qhull options as matgrasp's own qhull call
        ("scipy ConvexHull Q0", lambda w: scipy_epsilon(w, "Q0")),
    ]
    # Interleaved call by call, so machine load (these are shared machines) hits all alike.
    samples = {name: [] for name, _ in rows}
    for w in inputs:
        for _ in range(a.repeats):
            for name, fn in rows:
                t0 = time.perf_counter()
                fn(w)
                samples[name].append(time.perf_counter() - t0)
    median = {name: float(np.median(v)) for name, v in samples.items()}

    print(f"{platform.processor() or platform.machine()}, numpy {np.__version__}, "
          f"scipy {__import__('scipy').__version__}")
    print(f"{a.grasps} grasps x {a.contacts} contacts x {a.edges} edges ({a.contacts * a.edges} wrenches), "
          f"mu {a.mu}; {closures} force closure; max |epsilon - scipy| = {worst:.2g}")
    base = median["scipy ConvexHull"]
    like = median["scipy ConvexHull Q0"]
    print(f"{'method':22s} {'median per call':>16s} {'scipy / method':>15s} {'scipy Q0 / method':>18s}")
    for name, _ in rows:
        t = median[name]
        print(f"{name:22s} {t * 1e3:13.3f} ms {base / t:14.1f}x {like / t:17.1f}x")


if __name__ == "__main__":
    main()
