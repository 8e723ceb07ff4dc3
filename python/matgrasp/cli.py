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
    from matgrasp.viz import candidates_figure, grasp_figure, medial_axis_figure

    objects = bundled_objects()
    if not objects:
        print("matgrasp demo: no bundled objects found (data/objects)", file=sys.stderr)
        return EXIT_FAILED
    out = pathlib.Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    hand = matgrasp.load_hand(args.hand)
    print(f"planning grasps of {len(objects)} bundled objects with the {hand.name} hand: "
          f"{args.samples} samples, r_N = {args.r_n} m, k = {args.k}, mu = {args.mu} -> {out}/")
    print(SUMMARY_HEADER)
    print("-" * len(SUMMARY_HEADER))
    for name, path in objects.items():
        mesh = matgrasp.load_mesh(path)
        t = time.perf_counter()
        ma = matgrasp.medial_axis(mesh, samples=args.samples, seed=args.seed)
        mat_seconds = time.perf_counter() - t
        gs = _plan(mesh, args, progress=False, ma=ma)  # the figures below reuse this MAT
        gs.info["seconds"]["medial_axis"] = mat_seconds
        gs.info["seconds"]["total"] += mat_seconds
        gs.save(out / f"{name}_grasps.json")
        print(_summary(name, gs), flush=True)
        if not args.no_figures:
            sym = matgrasp.local_symmetry(ma, r_n=args.r_n, k=args.k)
            cands = matgrasp.candidate_grasps(ma, r_n=args.r_n, k=args.k, symmetry=sym)
            medial_axis_figure(ma, title=f"{name}: medial spheres (red small, blue big)",
                               path=out / f"{name}_medial_axis.png")
            candidates_figure(ma, sym, cands, title=f"{name}: r_N = {args.r_n} m, k = {args.k}",
                              path=out / f"{name}_candidates.png")
            grasp_figure(mesh, hand, gs, title=f"{name}: best grasps", path=out / f"{name}_grasps.png")
    print(f"grasp sets: {out}/*_grasps.json (matgrasp.GraspSet.load)")
    if not args.no_figures:
        print(f"figures: {out}/*_medial_axis.png, *_candidates.png, *_grasps.png")
    return EXIT_OK


def _plan(mesh, args, progress, ma=None):
    from matgrasp.planner import plan_grasps
    return plan_grasps(mesh, hand=args.hand, r_n=args.r_n, k=args.k, mu=args.mu, seed=args.seed,
                       samples=args.samples, max_seeds=args.max_seeds or None, progress=progress,
                       precomputed_medial_axis=ma)


def _summary(name, gs):
    eps = gs.epsilon[gs.force_closure]
    best = f"{eps.max():.4f}" if len(eps) else "-"
    median = f"{np.median(eps):.4f}" if len(eps) else "-"
    s = gs.info["seconds"]
    return (f"{name:<12}{gs.info['counts']['spheres']:>8}{len(gs):>11}{int(gs.force_closure.sum()):>9}"
            f"{best:>9}{median:>9}{s['medial_axis']:>7.2f}{s['test']:>7.2f}{s['total']:>7.2f}")


SUMMARY_HEADER = (f"{'object':<12}{'spheres':>8}{'candidates':>11}{'closure':>9}{'best eps':>9}"
                  f"{'median':>9}{'MAT s':>7}{'test s':>7}{'total':>7}")


def cmd_plan(args) -> int:
    mesh = _load(args.mesh, args)
    gs = _plan(mesh, args, progress=not args.quiet)
    print(SUMMARY_HEADER)
    print(_summary(pathlib.Path(args.mesh).stem, gs))
    if args.output:
        path = gs.save(args.output)
        print(f"saved {path}")
    return EXIT_OK


def cmd_show(args) -> int:
    import matgrasp
    from matgrasp.graspset import GraspSet
    from matgrasp.viz import candidates_figure, grasp_figure, medial_axis_figure
    out = pathlib.Path(args.output)
    stem = pathlib.Path(args.mesh).stem
    mesh = _load(args.mesh, args)
    written = []
    if args.grasps:
        gs = GraspSet.load(args.grasps)
        hand = matgrasp.load_hand(args.hand)
        grasp_figure(mesh, hand, gs, title=f"{stem}: best grasps", path=out / f"{stem}_grasps.png")
        written.append(out / f"{stem}_grasps.png")
    ma = matgrasp.medial_axis(mesh, samples=args.samples, seed=args.seed)
    medial_axis_figure(ma, title=f"{stem}: medial spheres (red small, blue big)", path=out / f"{stem}_medial_axis.png")
    sym = matgrasp.local_symmetry(ma, r_n=args.r_n, k=args.k)
    cands = matgrasp.candidate_grasps(ma, r_n=args.r_n, k=args.k, symmetry=sym)
    candidates_figure(ma, sym, cands, title=f"{stem}: r_N = {args.r_n} m, k = {args.k}",
                      path=out / f"{stem}_candidates.png")
    written += [out / f"{stem}_medial_axis.png", out / f"{stem}_candidates.png"]
    for w in written:
        print(f"wrote {w}")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="matgrasp",
        description="Grasp planning for known objects from the medial axis transform "
                    "(Przybylski, Asfour, Dillmann 2012). Units: metres, radians.",
        epilog="Examples:\n  matgrasp info mug.obj --units mm\n  matgrasp plan mug.obj --units mm -o mug.json\n"
               "  matgrasp show mug.obj --units mm --grasps mug.json --output figures/\n  matgrasp demo --output out/",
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

    def plan_options(sp):
        sp.add_argument("--hand", default="armar3_right", help="bundled hand name or URDF path (default: %(default)s)")
        sp.add_argument("--r-n", type=float, default=0.01, help="neighbourhood radius r_N, metres (default: %(default)s)")
        sp.add_argument("--k", type=float, default=0.0, help="radius filter: keep spheres with r >= k r_max")
        sp.add_argument("--mu", type=float, default=0.5, help="friction coefficient (default: %(default)s)")
        sp.add_argument("--samples", type=int, default=20000, help="surface samples for the medial axis")
        sp.add_argument("--max-seeds", type=int, default=64,
                        help="at most this many seed spheres, evenly spread (0 = all; default: %(default)s)")
        sp.add_argument("--seed", type=int, default=0)

    sp = sub.add_parser("plan", help="plan grasps of a mesh and save the GraspSet")
    sp.add_argument("mesh", help="mesh file")
    mesh_options(sp)
    plan_options(sp)
    sp.add_argument("-o", "--output", help="write the GraspSet here (.json or .npz)")
    sp.add_argument("--quiet", action="store_true", help="no progress lines")
    sp.set_defaults(run=cmd_plan)

    sp = sub.add_parser("show", help="write figures (PNG) for a mesh, and its saved grasps")
    sp.add_argument("mesh", help="mesh file")
    sp.add_argument("--grasps", help="a saved GraspSet (.json / .npz) to draw the best grasps of")
    mesh_options(sp)
    plan_options(sp)
    sp.add_argument("--output", default=".", help="folder for the PNGs (default: current)")
    sp.set_defaults(run=cmd_show)

    sp = sub.add_parser("demo", help="plan grasps of the bundled objects, write grasp sets and figures")
    plan_options(sp)
    sp.add_argument("--output", default="matgrasp-demo", help="folder for results (default: %(default)s)")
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
