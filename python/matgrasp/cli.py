"""The `matgrasp` command line.

Exit codes: 0 success, 1 the work failed, 2 bad usage, 3 bad input (a mesh, a file).
"""

from __future__ import annotations

import argparse
import inspect
import os
import pathlib
import sys
import time
from typing import TYPE_CHECKING, Any, Dict

import numpy as np

if TYPE_CHECKING:  # types only: the commands import matgrasp where they run
    from matgrasp._core import MeshReport, TriangleMesh

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_BAD_INPUT = 0, 1, 2, 3


class _Formatter(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Shows every default and keeps the examples' line breaks."""


def _load(path, args, allow_open=None):
    import matgrasp
    return matgrasp.load_mesh(path, units=args.units, target_size=args.target_size,
                              allow_open=args.allow_open if allow_open is None else allow_open)


def _report(mesh: TriangleMesh) -> MeshReport:
    """The report that load_mesh gives every mesh it returns (None only for a mesh built
    field by field)."""
    assert mesh.report is not None, mesh.source
    return mesh.report


def _repair_line(r) -> str:
    """What load_mesh's repair did, in one line ('' when nothing needed it)."""
    if not r.repair_method:
        return ""
    how = {"hole_filling": f"{r.filled_holes} hole(s) filled",
           "alpha_wrap": f"alpha wrapped (alpha {1000 * r.wrap_alpha:.2f} mm, offset {1000 * r.wrap_offset:.2f} mm)"}
    return (f"{r.repair_reason}: {how.get(r.repair_method, r.repair_method)}; the repaired surface strays up to "
            f"{1000 * r.repair_distance:.2f} mm from the loaded one")


def cmd_info(args) -> int:
    import matgrasp
    from matgrasp import _core
    # The report of the mesh as it is (open meshes too: that is when it is most wanted), then
    # what loading for planning makes of it.
    raw = matgrasp.load_mesh(args.mesh, units=args.units, target_size=args.target_size, allow_open=True,
                             repair="off")
    r = _report(raw)
    size = r.bbox_max - r.bbox_min
    solid, refused = raw, ""
    if not args.allow_open:
        try:
            solid = _load(args.mesh, args)
        except matgrasp.MeshError as e:
            refused = str(e)
    rows = [
        ("file", str(args.mesh)),
        ("vertices / faces", f"{r.num_vertices} / {r.num_faces}"),
        ("closed / manifold / oriented / outward", f"{r.closed} / {r.manifold} / {r.oriented} / {r.outward}"),
        ("boundary / non-manifold edges", f"{r.boundary_edges} / {r.non_manifold_edges}"),
        ("components", str(r.components)),
        ("size (m)", " x ".join(f"{s:.4g}" for s in size)),
        ("volume (m^3) / area (m^2)", f"{r.volume:.6g} / {r.area:.6g}"),
        ("repair on load", f"{r.merged_vertices} vertices merged, {r.split_vertices} split, "
                           f"{r.removed_degenerate_faces} degenerate faces dropped, {r.flipped_faces} faces flipped"),
        ("made solid", refused or _repair_line(_report(solid)) or "not needed"),
        ("content hash", matgrasp.mesh_hash(solid)),
    ]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f"{k:<{width}}  {v}")
    verdict = []
    if refused:
        verdict.append("planning refuses it: no solid can be made of it")
    elif not _report(solid).closed:
        verdict.append("not a closed solid (--allow-open keeps it as it is; planning needs a solid)")
    scale = _core._scale_problem(_report(solid), _core.PlannerOptions())
    if scale:
        verdict.append(scale)
    for v in verdict:
        print(f"warning: {v}")
    if not verdict:
        print("ok: a closed solid of hand size, ready to plan" +
              (" (after the repair above)" if _report(solid).repair_method else ""))
    return EXIT_OK


def _output_path(args) -> pathlib.Path:
    """Where `plan` saves, checked before any work: -o, else <mesh stem>.grasps.json beside it."""
    out = pathlib.Path(args.output) if args.output else pathlib.Path(args.mesh).with_suffix("").with_name(
        pathlib.Path(args.mesh).stem + ".grasps.json")
    if out.suffix.lower() not in (".json", ".npz"):
        raise ValueError(f"output {out}: use a .json or .npz file name")
    if out.is_dir():
        raise ValueError(f"output {out}: is a folder; give a file name ending in .json or .npz")
    _check_folder(out)
    return out


def _check_folder(out: pathlib.Path) -> None:
    """Refuses, before any work, an output whose folder cannot be made or written: a missing
    folder is fine (made when the file is saved, as `show --output` does) if its nearest
    existing ancestor is a writable folder."""
    folder = out.parent if str(out.parent) else pathlib.Path(".")
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ValueError(f"output {out}: {existing} is not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ValueError(f"output {out}: the folder {existing} is not writable")


def _hand(args):
    """The hand of --hand (and --hand-config), loaded once per command."""
    if getattr(args, "_hand_model", None) is None:
        from matgrasp.planning.hand import load_hand
        config = getattr(args, "hand_config", None)
        if config and not (args.hand.endswith(".urdf") or "/" in args.hand):
            raise ValueError(f"--hand-config describes a URDF file: give --hand PATH.urdf, not {args.hand!r}")
        args._hand_model = load_hand(args.hand, config=config or None,
                                     package_dirs=getattr(args, "package_dirs", None))
    return args._hand_model


def _plan(mesh, args, progress, ma=None):
    from matgrasp.planning.planner import _P, run_planner
    return run_planner(mesh, hand=_hand(args), r_n=args.r_n, k=args.k, mu=args.mu, seed=args.seed,
                       samples=args.samples, max_seeds=args.max_seeds or None, patch_grid=args.patch_grid,
                       min_extent=getattr(args, "min_extent", _P.min_extent),
                       max_extent=getattr(args, "max_extent", _P.max_extent), progress=progress, medial_axis=ma)


SUMMARY_HEADER = (f"{'object':<12}{'spheres':>8}{'candidates':>12}{'tried':>7}{'closure':>9}{'best eps':>9}"
                  f"{'median':>9}{'MAT s':>7}{'trial s':>8}{'total':>7}")


def _summary(name, gs):
    eps = gs.epsilon[gs.force_closure]
    best = f"{eps.max():.4f}" if len(eps) else "-"
    median = f"{np.median(eps):.4f}" if len(eps) else "-"
    s, c = gs.info["seconds"], gs.info["counts"]
    return (f"{name:<12}{c['spheres']:>8}{c['candidates_all']:>12,}{len(gs):>7}{int(gs.force_closure.sum()):>9}"
            f"{best:>9}{median:>9}{s['medial_axis']:>7.2f}{s['trials']:>8.2f}{s['total']:>7.2f}")


def _legend():
    print("candidates: all the symmetry gives; tried: those tested with the hand after thinning to "
          "--max-seeds seed spheres (8 candidates per seed at most)")


def cmd_plan(args) -> int:
    out = _output_path(args)  # before the work, not after
    mesh = _load(args.mesh, args)
    if mesh.report.repair_method:
        print(f"made solid: {_repair_line(mesh.report)}")
    _, gs = _plan(mesh, args, progress=not args.quiet)
    print(SUMMARY_HEADER)
    print(_summary(pathlib.Path(args.mesh).stem, gs))
    _legend()
    out.parent.mkdir(parents=True, exist_ok=True)  # checked writable before the work
    print(f"saved {gs.save(out)}")
    from matgrasp.planning.diagnosis import why_no_grasp
    why = why_no_grasp(gs, mesh, hand=_hand(args))  # the hand as loaded: a recorded URDF may need its hand file
    for line in why:
        print(f"failed: {line}" if line is why[0] else f"  {line}")
    return EXIT_FAILED if why else EXIT_OK


def cmd_show(args) -> int:
    import matgrasp
    from matgrasp.planning.graspset import GraspSet
    from matgrasp.viz import candidates_figure, export_html, grasp_figure, interactive_view, medial_axis_figure
    out = pathlib.Path(args.output)
    stem = pathlib.Path(args.mesh).stem
    mesh = _load(args.mesh, args)
    written = []
    gs = hand = None
    if args.grasps:
        gs = GraspSet.load(args.grasps)
        hand = _hand(args)
        gs.check_matches(mesh, hand)  # a grasp set drawn on another object would mislead
        indices = args.grasp if args.grasp else None
        grasp_figure(mesh, hand, gs, indices=indices, title=f"{stem}: grasps", path=out / f"{stem}_grasps.png")
        written.append(out / f"{stem}_grasps.png")
    elif args.grasp:
        raise ValueError("--grasp needs --grasps FILE (a saved grasp set)")
    ma = matgrasp.medial_axis(mesh, samples=args.samples, seed=args.seed)
    medial_axis_figure(ma, title=f"{stem}: medial spheres", path=out / f"{stem}_medial_axis.png")
    sym = matgrasp.local_symmetry(ma, r_n=args.r_n, k=args.k)
    cands = matgrasp.candidate_grasps(ma, symmetry=sym)
    candidates_figure(ma, sym, cands, title=f"{stem}: r_N = {args.r_n} m, k = {args.k}",
                      path=out / f"{stem}_candidates.png", mesh=mesh)
    written += [out / f"{stem}_medial_axis.png", out / f"{stem}_candidates.png"]
    if args.html:
        fig = interactive_view(mesh, ma, cands, gs, hand, indices=args.grasp or None, title=stem)
        written.append(pathlib.Path(export_html(fig, out / f"{stem}.html")))
    for w in written:
        print(f"wrote {w}")
    return EXIT_OK


def cmd_export(args) -> int:
    from matgrasp.planning.export import export_grasps, export_order
    from matgrasp.planning.graspset import GraspSet
    gs = GraspSet.load(args.grasps)
    out = pathlib.Path(args.output)
    single = args.format == "graspit" and out.suffix.lower() == ".xml"
    if args.grasp is not None and not single:
        raise ValueError("--grasp chooses the grasp of one GraspIt world: use it with --format graspit -o FILE.xml")
    if args.frame != "object" and args.format != "moveit":
        raise ValueError("--frame names the object's frame in MoveIt messages (--format moveit); CSV rows and "
                         "GraspIt worlds are in the object frame itself")
    options = {}
    if args.hand_config:
        # as `plan` loads it: --hand (default: the URDF the set records) with this hand file
        args.hand = args.hand or (gs.info.get("hand") or {}).get("source")
        if not args.hand:
            raise ValueError("--hand-config: the grasp set records no hand URDF; give it with --hand PATH.urdf")
        options["hand"] = _hand(args)
    elif args.hand:
        options["hand"] = args.hand  # a set planned with a hand file says so if this loads without it
    # else: the hand as the set records it (URDF and hand file), loaded where the format needs it
    if args.format == "moveit":
        options.update(frame=args.frame, ros=args.ros)
    if args.format == "graspit":
        options.update(robot_file=args.graspit_robot, object_file=args.graspit_object)
        if single:
            options["grasp"] = args.grasp
    # Every file is made before any is written (or any folder made): a failure leaves nothing.
    written = export_grasps(gs, out, args.format, all=args.all, make_folders=True, **options)
    which = "all" if args.all else "force closure, best epsilon first"
    if single:
        g = export_order(gs, args.all)[0] if args.grasp is None else args.grasp
        print(f"wrote grasp {g} ({gs.status[g]}, epsilon {gs.epsilon[g]:.4f}) as a GraspIt world to {out}")
    elif args.format == "graspit":
        print(f"wrote {len(written)} of {len(gs)} grasps ({which}) as GraspIt worlds to {out}/")
    else:
        print(f"wrote {len(export_order(gs, args.all))} of {len(gs)} grasps ({which}) as {args.format} to {out}")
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
    hand = _hand(args)
    print(f"planning grasps of {len(objects)} bundled objects with the {hand.name} hand: "
          f"{args.samples} samples, r_N = {args.r_n} m, k = {args.k}, mu = {args.mu} -> {out}/")
    print(SUMMARY_HEADER)
    print("-" * len(SUMMARY_HEADER))
    for name, path in objects.items():
        mesh = matgrasp.load_mesh(path)
        plan, gs = _plan(mesh, args, progress=False)
        gs.save(out / f"{name}_grasps.json")
        print(_summary(name, gs), flush=True)
        if not args.no_figures:
            ma, sym = plan.medial_axis, plan.symmetry
            cands = matgrasp.candidate_grasps(ma, symmetry=sym)  # all of them, not the tried ones
            medial_axis_figure(ma, title=f"{name}: medial spheres", path=out / f"{name}_medial_axis.png")
            candidates_figure(ma, sym, cands, title=f"{name}: r_N = {args.r_n} m, k = {args.k}",
                              path=out / f"{name}_candidates.png", mesh=mesh)
            grasp_figure(mesh, hand, gs, title=f"{name}: best grasps", path=out / f"{name}_grasps.png")
    _legend()
    print(f"grasp sets: {out}/*_grasps.json (matgrasp.GraspSet.load)")
    if not args.no_figures:
        print(f"figures: {out}/*_medial_axis.png, *_candidates.png, *_grasps.png")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    import matgrasp
    from matgrasp.planning.hand import bundled_hands
    from matgrasp.planning.planner import _P

    hands = ", ".join(bundled_hands())
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--verbose", action="store_true", default=argparse.SUPPRESS,
                        help="show tracebacks on errors")
    p = argparse.ArgumentParser(
        prog="matgrasp", parents=[common],
        description="Grasp planning for known objects from the medial axis transform "
                    "(Przybylski, Asfour, Dillmann 2012). Units: metres, radians.\n"
                    f"Bundled hands: {hands}.",
        epilog="Examples:\n  matgrasp info mug.obj --units mm\n  matgrasp plan mug.obj --units mm -o mug.json\n"
               "  matgrasp show mug.obj --units mm --grasps mug.json --grasp 0 4 --output figures/\n"
               "  matgrasp export mug.json --format moveit -o mug_grasps.yaml\n"
               "  matgrasp demo --output out/",
        formatter_class=_Formatter)
    p.add_argument("--version", action="version", version=f"matgrasp {matgrasp.__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    def mesh_options(sp):
        sp.add_argument("--units", default=None, help="units of the file: m, cm, mm, or a factor (default: m)")
        sp.add_argument("--target-size", type=float, default=None,
                        help="rescale so the largest extent is this many metres")
        sp.add_argument("--allow-open", action="store_true", help="accept a mesh with boundary edges (at your risk)")

    sp = sub.add_parser("info", parents=[common], formatter_class=_Formatter,
                        help="validation report of a mesh file (also for open meshes)")
    sp.add_argument("mesh", help="mesh file (OBJ, STL, PLY, OFF, glTF/GLB, DAE, ...)")
    mesh_options(sp)
    sp.set_defaults(run=cmd_info)

    def plan_options(sp):
        sp.add_argument("--hand", default="armar3_right", help=f"bundled hand ({hands}) or a URDF path")
        sp.add_argument("--hand-config", default=None, metavar="PATH.toml",
                        help="hand file for a --hand URDF written to other conventions: grasp frame, "
                             "closing direction and open value per joint, couplings (docs/hands.md)")
        sp.add_argument("--package-dirs", nargs="+", default=None, metavar="DIR",
                        help="folders holding the packages a --hand URDF's package:// meshes name (default: "
                             "beside the URDF, its parent and grandparent, then $ROS_PACKAGE_PATH)")
        sp.add_argument("--min-extent", type=float, default=_P.min_extent, metavar="M",
                        help="refuse objects smaller than this (m): a unit mistake, or an object too small for the hand")
        sp.add_argument("--max-extent", type=float, default=_P.max_extent, metavar="M",
                        help="refuse objects larger than this (m; 0: no limit)")
        sp.add_argument("--r-n", type=float, default=_P.candidates.symmetry.r_n, help="neighbourhood radius r_N, metres")
        sp.add_argument("--k", type=float, default=_P.candidates.symmetry.filter.k,
                        help="radius filter: keep spheres with r >= k r_max, k in [0, 1]")
        sp.add_argument("--mu", type=float, default=_P.trial.quality.mu, help="friction coefficient")
        sp.add_argument("--samples", type=int, default=_P.medial_axis.samples, help="surface samples for the medial axis")
        sp.add_argument("--max-seeds", type=int, default=_P.candidates.max_seeds,
                        help="try the candidates of at most this many seed spheres, spread evenly over the "
                             "object (each seed gives up to 8 candidates: 4 approaches x 2 hand orientations); "
                             "0 tries all candidates (tens of thousands on real objects, minutes)")
        sp.add_argument("--seed", type=int, default=0, help="random seed (surface samples, thinning)")
        sp.add_argument("--patch-grid", type=int, default=_P.trial.patch_grid, metavar="N",
                        help="flat fingertips and jaw pads touch at N x N points over the touching area "
                             "(0: one point contact per shape; -1: the hand's own, 3 for a gripper whose one "
                             "DoF closes two jaws, 0 for other hands)")

    sp = sub.add_parser("plan", parents=[common], formatter_class=_Formatter,
                        help="plan grasps of a mesh and save the GraspSet")
    sp.add_argument("mesh", help="mesh file")
    mesh_options(sp)
    plan_options(sp)
    sp.add_argument("-o", "--output", help="write the GraspSet here (.json or .npz; default: MESH.grasps.json "
                                           "beside the mesh)")
    sp.add_argument("--quiet", action="store_true", help="no progress line")
    sp.set_defaults(run=cmd_plan)

    sp = sub.add_parser("show", parents=[common], formatter_class=_Formatter,
                        help="write figures (PNG, optionally interactive HTML) of a mesh and its saved grasps")
    sp.add_argument("mesh", help="mesh file")
    sp.add_argument("--grasps", help="a saved GraspSet (.json / .npz) of this mesh to draw")
    sp.add_argument("--grasp", type=int, nargs="+", metavar="N",
                    help="which grasps of --grasps to draw (default: the three best)")
    sp.add_argument("--html", action="store_true", help="also write an interactive 3D view, MESH.html")
    mesh_options(sp)
    plan_options(sp)
    sp.add_argument("--output", default=".", help="folder for the figures")
    sp.set_defaults(run=cmd_show)

    sp = sub.add_parser("export", parents=[common], formatter_class=_Formatter,
                        help="write a saved GraspSet as CSV, MoveIt Grasp messages (YAML) or GraspIt worlds (XML)",
                        description="Export the grasps of a saved GraspSet: the hand base frame in the object "
                                    "frame (docs/frames.md). By default the force-closure grasps, best epsilon "
                                    "first; --all writes every grasp.",
                        epilog="Examples:\n  matgrasp export mug.json --format csv -o mug.csv\n"
                               "  matgrasp export mug.json --format moveit -o mug_grasps.yaml --frame mug\n"
                               "  matgrasp export mug.json --format graspit -o graspit_worlds/\n"
                               "  matgrasp export mug.json --format graspit --grasp 4 -o mug_4.xml")
    sp.add_argument("grasps", metavar="GRASPS", help="a saved GraspSet (.json / .npz, from `matgrasp plan`)")
    sp.add_argument("--format", required=True, choices=["csv", "moveit", "graspit"],
                    help="csv: one row per grasp; moveit: a YAML list of moveit_msgs/Grasp; graspit: GraspIt "
                         "world files, one grasp each (mm)")
    sp.add_argument("-o", "--output", required=True, metavar="FILE",
                    help="the file (.csv; .yaml / .yml; .xml for one GraspIt world) or, for graspit, a folder "
                         "for one world per grasp (made if missing)")
    sp.add_argument("--all", action="store_true", help="every grasp, not only the force-closure ones")
    sp.add_argument("--frame", default="object", metavar="NAME",
                    help="moveit: the object's frame in the planning scene (grasp_pose's header.frame_id)")
    sp.add_argument("--ros", type=int, choices=[1, 2], default=2, help="moveit: durations as ROS 1 or ROS 2 write them")
    sp.add_argument("--grasp", type=int, default=None, metavar="N",
                    help="graspit with a .xml output: the index of the grasp to write (none: the best)")
    sp.add_argument("--hand", default=None,
                    help="the hand (bundled name or URDF) when the set's recorded one does not load (csv needs it "
                         "only for a set planned with a hand file)")
    sp.add_argument("--hand-config", default=None, metavar="PATH.toml",
                    help="the hand file of a URDF written to other conventions (docs/hands.md), as for `plan`; "
                         "default: the one the set records; without --hand, for the set's recorded URDF")
    sp.add_argument("--graspit-robot", default=None, metavar="PATH",
                    help="graspit: the robot file relative to $GRASPIT (none: models/robots/HAND/HAND.xml)")
    sp.add_argument("--graspit-object", default=None, metavar="PATH",
                    help="graspit: the object file relative to $GRASPIT (none: models/objects/MESH.xml)")
    sp.set_defaults(run=cmd_export)

    sp = sub.add_parser("demo", parents=[common], formatter_class=_Formatter,
                        help="plan grasps of the bundled objects, write grasp sets and figures")
    plan_options(sp)
    sp.add_argument("--output", default="matgrasp-demo", help="folder for results")
    sp.add_argument("--no-figures", action="store_true", help="print the summary only")
    sp.set_defaults(run=cmd_demo)

    for add in _optional_commands():
        # Subcommands that take the shared options (--verbose) and the formatter get them.
        params = inspect.signature(add).parameters
        shared: Dict[str, Any] = {"parents": [common]} if "parents" in params else {}
        if "formatter_class" in params:
            shared["formatter_class"] = _Formatter
        add(sub, **shared)
    return p


def _optional_commands():
    """Commands of the subpackages that bring their own (execution, batch), when present."""
    found = []
    for module, name in (("matgrasp.execution.command", "add_execute_command"),
                         ("matgrasp.batch.command", "add_batch_command")):
        try:
            mod = __import__(module, fromlist=[name])
        except ImportError:
            continue
        found.append(getattr(mod, name))
    return found


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    verbose = getattr(args, "verbose", False)
    run = getattr(args, "run", None) or getattr(args, "func", None)  # subpackages' commands set func
    if run is None:
        parser.print_help()
        return EXIT_USAGE
    try:
        return run(args)
    except KeyboardInterrupt:
        print("matgrasp: interrupted", file=sys.stderr)
        return EXIT_FAILED
    except (ValueError, OSError) as e:  # MeshError is a ValueError
        if verbose:
            raise
        print(f"matgrasp {args.command}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as e:  # noqa: BLE001 - one clear line, traceback on --verbose
        if verbose:
            raise
        print(f"matgrasp {args.command}: failed: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
