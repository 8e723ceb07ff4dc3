"""Mesh repair measured: what hole filling and alpha wrapping do to the surface, the medial
axis and the planned grasps.

Two tables:
1. Closed meshes (the shared real meshes and the bundled objects), planned as loaded and after
   an alpha wrap (``repair="alpha_wrap"``): how far the wrap strays from the surface, its
   volume against the original, the wrap's time, and force-closure grasps of the same planner
   call (ARMAR-IIIb hand, seed 0) before and after: a repair must lose no grasps of meshes
   that needed none.
2. The same meshes broken as scans are (holes punched around 3 random surface points, 8 % of
   the object's size in radius), repaired by hole filling and by alpha wrapping: distance,
   volume error against the intact mesh, force-closure grasps.

Development split: the bundled objects and the odd-numbered shared meshes (sorted by name)
chose wrap_alpha / wrap_offset; the even-numbered shared meshes are the test split, reported
apart.

    PYTHONPATH=python .venv/bin/python benchmarks/bench_mesh_repair.py [--quick]
"""

from __future__ import annotations

import argparse
import pathlib
import subprocess
import time

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects

SHARED = pathlib.Path(__file__).resolve().parents[2] / "shared" / "meshes"
YCB = ("banana", "mug", "mustard_bottle", "power_drill")  # in metres at true size


def objects(quick: bool):
    """(name, path, target_size, split) of every mesh measured."""
    out = [(n, str(p), None, "dev (bundled)") for n, p in bundled_objects().items()]
    if SHARED.is_dir():
        shared = sorted(p for p in SHARED.iterdir() if p.suffix in (".obj", ".off"))
        for i, p in enumerate(shared):
            out.append((p.stem + " (shared)", str(p), None if p.stem in YCB else 0.12,
                        "dev (shared, odd)" if i % 2 else "test (shared, even)"))
    return out[:2] if quick else out


def punch(mesh, seed: int, radius: float):
    """The mesh's faces less those within ``radius`` of 3 random surface points."""
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    s = matgrasp.sample_surface(mesh, 3, seed=seed)
    c = V[F].mean(axis=1)
    keep = np.all(np.linalg.norm(c[:, None] - s.points[None], axis=2) > radius, axis=1)
    return V, F[keep]


def fc(mesh, samples: int, max_seeds: int) -> int:
    gs = matgrasp.plan_grasps(mesh, hand="armar3_right", seed=0, samples=samples, max_seeds=max_seeds)
    return int(gs.force_closure.sum()), len(gs)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="two meshes, small plans (seconds): a smoke test")
    ap.add_argument("--holes-only", action="store_true", help="only the second table (broken meshes)")
    args = ap.parse_args(argv)
    samples, seeds = (4000, 8) if args.quick else (20000, 64)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=pathlib.Path(__file__).parent).stdout.strip() or "?"
    print(f"commit {commit}; load average {open('/proc/loadavg').read().split()[0]}; "
          f"planner: ARMAR-IIIb hand, seed 0, {samples} samples, max_seeds {seeds}")
    print()
    if args.holes_only:
        return holes(args, samples, seeds)
    print("| mesh | split | wrap s | strays mm | wrap volume / volume | force closure as loaded | after wrap |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    for name, path, size, split in objects(args.quick):
        m = matgrasp.load_mesh(path, target_size=size, repair="off")
        t = time.perf_counter()
        w = matgrasp.load_mesh(path, target_size=size, repair="alpha_wrap")
        wrap_s = time.perf_counter() - t
        a, b = fc(m, samples, seeds), fc(w, samples, seeds)
        rows.append((name, split, a[0], b[0]))
        print(f"| {name} | {split} | {wrap_s:.2f} | {1000 * w.report.repair_distance:.2f} | "
              f"{w.report.volume / m.report.volume:.3f} | {a[0]}/{a[1]} | {b[0]}/{b[1]} |", flush=True)
    for split in sorted({r[1] for r in rows}):
        a = sum(r[2] for r in rows if r[1] == split)
        b = sum(r[3] for r in rows if r[1] == split)
        print(f"| all, {split} | | | | | {a} | {b} |")
    print()
    holes(args, samples, seeds)


def holes(args, samples, seeds):
    """The second table: the meshes broken (3 punched holes), each repair."""
    print("| mesh | split | holes: boundary edges | fill only: strays mm, volume error %, force closure | "
          "wrap only | auto (the default): what it did, strays, volume error, force closure |")
    print("|---|---|---|---|---|---|")
    for name, path, size, split in objects(args.quick):
        m = matgrasp.load_mesh(path, target_size=size, repair="off")
        V, F = punch(m, seed=1, radius=0.08 * m.report.extent)
        cells = []
        for how in ("fill_holes", "alpha_wrap", "auto"):
            try:
                r = matgrasp.load_mesh((V, F), repair=how)
            except matgrasp.MeshError as e:
                cells.append(f"refused: {str(e)[:60]}")
                continue
            err = 100 * (r.report.volume / m.report.volume - 1)
            n, tried = fc(r, samples, seeds)
            did = f"{r.report.repair_method}, " if how == "auto" else ""
            cells.append(f"{did}{1000 * r.report.repair_distance:.1f}, {err:+.1f}, {n}/{tried}")
        raw = matgrasp.validate_mesh((V, F))
        print(f"| {name} | {split} | {raw.boundary_edges} | {cells[0]} | {cells[1]} | {cells[2]} |", flush=True)


if __name__ == "__main__":
    main()
