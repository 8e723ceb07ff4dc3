"""The `matgrasp` command line.

Exit codes: 0 success, 1 the work failed, 2 bad usage, 3 bad input (a mesh, a file).
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time

import numpy as np

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_BAD_INPUT = 0, 1, 2, 3


def _load(path, args):
    import matgrasp
    return matgrasp.load_mesh(path, units=args.units, target_size=args.target_size)


def cmd_info(args) -> int:
    import matgrasp
    mesh = _load(args.mesh, args)
    r = matgrasp.validate_mesh(mesh)
    lr = mesh.load_report
    size = r.bbox_max - r.bbox_min
    rows = [
        ("file", str(args.mesh)),
        ("vertices / faces", f"{r.num_vertices} / {r.num_faces}"),
        ("closed / manifold / oriented / outward", f"{r.closed} / {r.manifold} / {r.oriented} / {r.outward}"),
        ("boundary / non-manifold edges", f"{r.boundary_edges} / {r.non_manifold_edges}"),
        ("components", str(r.components)),
        ("size (m)", " x ".join(f"{s:.4g}" for s in size)),
        ("volume (m^3) / area (m^2)", f"{r.volume:.6g} / {r.area:.6g}"),
        ("repair on load", f"{lr.merged_vertices} vertices merged, {lr.removed_degenerate_faces} "
                           f"degenerate faces dropped, {lr.flipped_faces} faces flipped"),
    ]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f"{k:<{width}}  {v}")
    return EXIT_OK


def cmd_demo(args) -> int:
    import matgrasp
    from matgrasp.resources import bundled_objects
    from matgrasp.viz import candidates_figure, medial_axis_figure

    objects = bundled_objects()
    if not objects:
        print("matgrasp demo: no bundled objects found (data/objects)", file=sys.stderr)
        return EXIT_FAILED
    out = pathlib.Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    print(f"medial axis and candidate grasps of {len(objects)} bundled objects, {args.samples} samples "
          f"each, r_N = {args.r_n} m, k = {args.k} -> {out}/")
    header = (f"{'object':<10}{'triangles':>10}{'spheres':>9}{'alpha>=120':>11}{'r_max mm':>9}"
              f"{'axis':>7}{'rim':>7}{'inside':>7}{'candidates':>11}{'MAT s':>7}{'cand s':>7}")
    print(header)
    print("-" * len(header))
    for name, path in objects.items():
        mesh = matgrasp.load_mesh(path)
        t = time.perf_counter()
        ma = matgrasp.medial_axis(mesh, samples=args.samples, seed=args.seed)
        dt = time.perf_counter() - t
        skeleton = int(np.sum(ma.object_angles >= np.deg2rad(120)))
        t = time.perf_counter()
        sym = matgrasp.local_symmetry(ma, r_n=args.r_n, k=args.k)
        cands = matgrasp.candidate_grasps(ma, r_n=args.r_n, k=args.k, symmetry=sym)
        dc = time.perf_counter() - t
        cls = sym.classes
        print(f"{name:<10}{len(mesh.faces):>10}{len(ma):>9}{skeleton:>11}{1000 * ma.radii.max():>9.1f}"
              f"{int(np.sum(cls == 'axis')):>7}{int(np.sum(cls == 'plane_rim')):>7}"
              f"{int(np.sum(cls == 'plane_inside')):>7}{len(cands):>11}{dt:>7.2f}{dc:>7.2f}", flush=True)
        if not args.no_figures:
            medial_axis_figure(ma, title=f"{name}: medial spheres (red small, blue big)",
                               path=out / f"{name}_medial_axis.png")
            candidates_figure(ma, sym, cands, title=f"{name}: r_N = {args.r_n} m, k = {args.k}",
                              path=out / f"{name}_candidates.png")
    print("(axis / rim / inside count spheres by local symmetry class; each axis sphere gives "
          "8 candidates, each rim sphere 2, flipped twins included)")
    if not args.no_figures:
        print(f"figures: {out}/*_medial_axis.png, {out}/*_candidates.png")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="matgrasp",
        description="Grasp planning for known objects from the medial axis transform "
                    "(Przybylski, Asfour, Dillmann 2012). Units: metres, radians.",
        epilog="Examples:\n  matgrasp info mug.obj --units mm\n  matgrasp demo --output out/",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--verbose", action="store_true", help="show tracebacks on errors")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    def mesh_options(sp):
        sp.add_argument("--units", default=None, help="units of the file: m (default), cm, mm, or a factor")
        sp.add_argument("--target-size", type=float, default=None,
                        help="rescale so the largest extent is this many metres")

    sp = sub.add_parser("info", help="validation report of a mesh file")
    sp.add_argument("mesh", help="mesh file (OBJ, STL, PLY, OFF, glTF/GLB, DAE, ...)")
    mesh_options(sp)
    sp.set_defaults(run=cmd_info)

    sp = sub.add_parser("demo", help="run the pipeline on the bundled objects and write figures")
    sp.add_argument("--output", default="matgrasp-demo", help="folder for figures (default: %(default)s)")
    sp.add_argument("--samples", type=int, default=20000, help="surface samples per object")
    sp.add_argument("--seed", type=int, default=0)
    sp.add_argument("--r-n", type=float, default=0.01, help="neighbourhood radius r_N, metres")
    sp.add_argument("--k", type=float, default=0.0, help="radius filter: keep r >= k r_max")
    sp.add_argument("--no-figures", action="store_true", help="print the summary only")
    sp.set_defaults(run=cmd_demo)
    return p


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        parser.print_help()
        return EXIT_USAGE
    try:
        return args.run(args)
    except KeyboardInterrupt:
        print("matgrasp: interrupted", file=sys.stderr)
        return EXIT_FAILED
    except (ValueError, OSError) as e:  # MeshError is a ValueError
        if args.verbose:
            raise
        print(f"matgrasp {args.command}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as e:  # noqa: BLE001 - one clear line, traceback on --verbose
        if args.verbose:
            raise
        print(f"matgrasp {args.command}: failed: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
