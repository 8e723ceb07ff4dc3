"""``matgrasp execute MESH [--trials N] [--seed S] [--placement dropped|paper] [--grasps FILE]
[--output DIR]``: put a mesh on the simulated ARMAR-IIIb's table N times (seeded; by default as
it falls: each time one of its stable resting poses drawn with its probability, at a random
spot and yaw; ``--placement paper``: standing as the bundled objects' placements say, any other
mesh as modelled if that stands, else in its most probable resting pose), plan grasps for that
table (or take a saved grasp set), execute with visual servoing and the calibration error,
print one line per attempt, the failures by stage and reason, and end with ``success K/N``.
MESH ``bundled`` runs every bundled object and prints a table per object before that line.

cli.py wires it with ``add_execute_command(subparsers)``; ``run_execute(args)`` is what runs.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

#: The hand the simulated ARMAR-IIIb carries (data/hands/armar3_right.urdf); others run floating.
ARMAR_HAND = "armar3_right"


def add_execute_command(subparsers, parents=()) -> argparse.ArgumentParser:
    p = subparsers.add_parser("execute", help="execute planned grasps on the simulated ARMAR-IIIb",
                              description=__doc__.split("\n\n")[0], parents=list(parents))
    p.add_argument("mesh", help="mesh file (any format load_mesh reads), a bundled object's name, or "
                                "'bundled' for all of them")
    p.add_argument("--units", default="m", help="units of the mesh file (default m)")
    p.add_argument("--target-size", type=float, default=None,
                   help="rescale the mesh so its largest extent is this many metres")
    p.add_argument("--trials", type=int, default=5, help="seeded placements on the table (default 5)")
    p.add_argument("--seed", type=int, default=0, help="seed of planning, placements and calibration error")
    p.add_argument("--condition", default="servo_error",
                   choices=["open_loop", "open_loop_error", "servo_error", "servo_error_uncalibrated"],
                   help="open_loop: exact arm; open_loop_error: calibration error; servo_error: error + "
                        "the arm's self-calibration on the wrist marker + visual servoing (default); "
                        "servo_error_uncalibrated: error + visual servoing alone")
    p.add_argument("--perception", action="store_true",
                   help="estimate the object's pose from the head cameras (matgrasp.perception) instead of "
                        "knowing it: condition servo_error_perception")
    p.add_argument("--top", type=int, default=None,
                   help="consider only the N force-closure grasps of largest epsilon (faster planning and "
                        "selection; fewer placements find a reachable one)")
    p.add_argument("--placement", default="dropped", choices=["dropped", "paper"],
                   help="dropped: each attempt puts the object down in one of its stable resting poses, drawn with "
                        "their probabilities (default); paper: the paper's set-up (bundled objects upright on "
                        "pedestals or plates, any other mesh as modelled if it stands)")
    p.add_argument("--grasps", default=None,
                   help="execute this saved grasp set (matgrasp plan -o ...) instead of planning: it must belong to "
                        "the mesh, and the object is put down on the table it was planned for")
    p.add_argument("--no-physics-check", action="store_true",
                   help="execute the selected grasps in the selection's order, without first trying them in physics "
                        "(the hand alone on the table: matgrasp.execution.physics_check)")
    p.add_argument("--no-reachability-map", action="store_true",
                   help="select grasps by IK alone, without first dropping those the arm's reachability map never "
                        "reached (the map is built once per robot model, about 2 min, and cached: "
                        "matgrasp.robot.execution_map)")
    p.add_argument("--fixed-platform", action="store_true",
                   help="keep the robot's platform where it stands instead of turning it beside the table to where "
                        "a grasp that passes the physics check is reachable, when none is from where it stands "
                        "(matgrasp.execution.platform)")
    p.add_argument("--hand", default=ARMAR_HAND,
                   help=f"the hand: {ARMAR_HAND} (default) is executed on the simulated ARMAR-IIIb's arm; any other "
                        "bundled hand or URDF path is executed floating, the hand alone moved in along the approach "
                        "(no arm, so no IK, calibration error or servo: matgrasp.execution.floating)")
    p.add_argument("--hand-config", default=None, metavar="PATH.toml",
                   help="hand file for a --hand URDF written to other conventions (docs/hands.md)")
    p.add_argument("--package-dirs", nargs="+", default=None, metavar="DIR",
                   help="folders holding the packages a --hand URDF's package:// meshes name (default: beside "
                        "the URDF, its parent and grandparent, then $ROS_PACKAGE_PATH)")
    p.add_argument("--patch-grid", type=int, default=None, metavar="N",
                   help="plan with N x N contact points per flat pad (default the hand's own: 3 for a gripper, 0 otherwise)")
    p.add_argument("--output", default=None, help="folder for the attempt records (JSON) and frames (PNG)")
    p.set_defaults(func=run_execute)
    return p


def run_execute(args, out=print) -> int:
    """Run the trials of ``args`` (see add_execute_command); returns the exit code (0 when the
    command ran, whatever the success rate)."""
    import collections

    import matgrasp
    from matgrasp.execution.trials import run_trials, trial_line
    from matgrasp.resources import bundled_objects
    if args.trials < 1:
        raise ValueError(f"--trials: expected >= 1, got {args.trials}")
    top = getattr(args, "top", None)
    if top is not None and top < 1:
        raise ValueError(f"--top: expected >= 1, got {top}")
    bundled = bundled_objects()
    if args.mesh == "bundled":
        paths = list(bundled.values())
    else:
        path = bundled[args.mesh] if args.mesh in bundled else Path(args.mesh)
        if not Path(path).is_file():
            raise ValueError(f"mesh: {args.mesh!r} is neither a file nor a bundled object ({', '.join(bundled)})")
        paths = [path]
    hand = getattr(args, "hand", ARMAR_HAND) or ARMAR_HAND
    if hand != ARMAR_HAND or getattr(args, "hand_config", None):
        return _run_floating(args, paths, out)
    if (getattr(args, "patch_grid", None) or 0) > 0:
        raise ValueError(f"--patch-grid: the {ARMAR_HAND} hand's fingertips are round; it applies to a floating --hand")
    saved = _saved_grasps(args, paths)
    output = Path(args.output) if args.output else None
    condition = "servo_error_perception" if getattr(args, "perception", False) else args.condition
    target_size = getattr(args, "target_size", None)
    database = (_perception_database(paths, args.units, out, target_size) if condition.endswith("perception")
                else None)
    from matgrasp.execution.sequence import ExecutionOptions
    from matgrasp.robot.execution_map import EXECUTION_MAP_SAMPLES
    options = ExecutionOptions(
        physics_check=None if getattr(args, "no_physics_check", False) else ExecutionOptions().physics_check,
        move_platform=not getattr(args, "fixed_platform", False),
        reachability_map_samples=0 if getattr(args, "no_reachability_map", False) else EXECUTION_MAP_SAMPLES)
    rows, all_trials = [], []
    map_ready = not options.reachability_map_samples
    for path in paths:
        name = Path(path).stem
        mesh = matgrasp.load_mesh(str(path), units=args.units, target_size=target_size)
        trials: list = []
        for placement, count, seed, gs in _plans(mesh, name, args, top, saved, out):
            if not gs.force_closure.any():
                from matgrasp.execution.trials import unstarted
                from matgrasp.planning.diagnosis import why_no_grasp
                for line in why_no_grasp(gs, mesh):
                    out(f"  {line}")
                trials += unstarted(condition, count, first=len(trials))
                continue
            if not map_ready:
                # once there is a grasp to select (a bad mesh is refused without waiting for the
                # map) and before any attempt is timed: if not cached, built here (one line on stderr)
                from matgrasp.execution.sequence import selection_map
                from matgrasp.robot import load_robot
                map_ready = selection_map(load_robot(), options) is not None
            got = run_trials(mesh, gs, name=name, trials=count, seed=seed, conditions=(condition,),
                             pictures=output, progress=lambda t: out(trial_line(t)), database=database,
                             placement=placement, first=len(trials), execution=options)
            trials += got
        if output is not None:
            _write_records(output / f"execution_{name}.json", trials)
        ok = sum(t.success for t in trials)
        rows.append((name, ok, len(trials), sum(bool(t.shake_held) for t in trials)))
        all_trials += trials
    if len(rows) > 1:
        out("| object | success | shake ok |")
        out("|---|---|---|")
        for name, ok, n, shake in rows:
            out(f"| {name} | {ok}/{n} | {shake}/{n} |")
    failures = collections.Counter((t.record.stage, t.reason) for t in all_trials if not t.success)
    if failures:
        out("failures by stage and reason: " + ", ".join(f"{stage}/{reason} {n}" for (stage, reason), n in
                                                        failures.most_common()))
    out(f"success {sum(t.success for t in all_trials)}/{len(all_trials)}")
    return 0


def _run_floating(args, paths, out) -> int:
    """``matgrasp execute --hand H``: every placement executed by the hand floating
    (execution.floating), planned for its table with that hand; prints as the arm's run."""
    import collections
    import dataclasses

    import matgrasp
    from matgrasp.execution.floating import attempt_line, run_floating_trials
    from matgrasp.planning.hand import load_hand
    for flag, value in (("--perception", getattr(args, "perception", False)), ("--grasps", getattr(args, "grasps", None)),
                        ("--fixed-platform", getattr(args, "fixed_platform", False))):
        if value:
            raise ValueError(f"{flag}: needs the arm-mounted {ARMAR_HAND} hand; a floating --hand has no robot")
    if args.condition != "servo_error":
        raise ValueError(f"--condition {args.condition}: the conditions are the arm's; a floating --hand is exact")
    if args.hand.endswith(".urdf") or "/" in args.hand:
        dirs = getattr(args, "package_dirs", None)
        hand = load_hand(args.hand, config=getattr(args, "hand_config", None) or None, package_dirs=dirs)
        # the rig reads a URDF in matgrasp's conventions itself, one with a hand file or told
        # where its packages are as loaded
        hand_ref = hand if getattr(args, "hand_config", None) or dirs else args.hand
    elif getattr(args, "hand_config", None):
        raise ValueError(f"--hand-config describes a URDF file: give --hand PATH.urdf, not {args.hand!r}")
    else:
        hand = hand_ref = args.hand
    hand_name = getattr(hand, "name", hand)
    top = getattr(args, "top", None)
    extra = {} if getattr(args, "patch_grid", None) is None else {"patch_grid": args.patch_grid}
    output = Path(args.output) if args.output else None
    rows, attempts = [], []
    for path in paths:
        name = Path(path).stem
        mesh = matgrasp.load_mesh(str(path), units=args.units, target_size=getattr(args, "target_size", None))
        got: list = []
        for placement, count, seed, gs in _plans(mesh, name, args, top, None, out, hand=hand, **extra):
            got += run_floating_trials(mesh, gs, hand_ref, placement, trials=count, seed=seed, first=len(got), name=name,
                                       pictures=output,
                                       physics_check=not getattr(args, "no_physics_check", False),
                                       progress=lambda a: out(attempt_line(a)))
        if output is not None:
            _write_json(output / f"execution_{name}_{hand_name}.json", [dataclasses.asdict(a) for a in got])
        rows.append((name, sum(a.success for a in got), len(got)))
        attempts += got
    if len(rows) > 1:
        out(f"| object | success ({hand_name}, floating) |")
        out("|---|---|")
        for name, ok, n in rows:
            out(f"| {name} | {ok}/{n} |")
    failures = collections.Counter(a.reason for a in attempts if not a.success)
    if failures:
        out("failures by reason: " + ", ".join(f"{r} {n}" for r, n in failures.most_common()))
    out(f"success {sum(a.success for a in attempts)}/{len(attempts)} (hand {hand_name}, floating)")
    return 0


def _saved_grasps(args, paths):
    """The grasp set of --grasps (None without it), checked to belong to the one mesh given."""
    import matgrasp
    from matgrasp.planning.graspset import GraspSet
    if not getattr(args, "grasps", None):
        return None
    if len(paths) != 1:
        raise ValueError("--grasps: give one mesh, the one the grasp set was planned for")
    gs = GraspSet.load(args.grasps)
    mesh = matgrasp.load_mesh(str(paths[0]), units=args.units, target_size=getattr(args, "target_size", None))
    gs.check_matches(mesh=mesh)
    if (gs.info.get("parameters") or {}).get("support") is None:
        raise ValueError(f"--grasps {args.grasps}: planned without a table (no support); execution puts the object "
                         "on one: plan with plan_for_placement or plan_grasps(support=...)")
    return gs


def _plans(mesh, name, args, top, saved, out, hand=ARMAR_HAND, **options):
    """(placement, attempts, seed, grasp set) for each table the object is put on: one per
    resting pose drawn (--placement dropped), the paper's placement, or the saved set's table."""
    from matgrasp.execution.placement import (Placement, by_resting_pose, dropped_placements, placement_for,
                                              plan_for_placement, table_medial_axis)
    from matgrasp.planning.mesh import prepare
    from matgrasp.planning.resting import pose_with_up
    if saved is not None:
        support = saved.info["parameters"]["support"]
        pose = pose_with_up(mesh, support[:3])
        out(f"{name}: {len(saved)} saved grasps ({int(saved.force_closure.sum())} force closure) for the table "
            f"{[round(x, 4) for x in support]}; {args.trials} placements")
        yield Placement(pose, note="the table of the saved grasps"), args.trials, args.seed, saved
        return
    if args.placement == "paper":
        drawn = [placement_for(mesh, name)] * args.trials
    else:
        drawn = dropped_placements(mesh, args.trials, seed=args.seed)
    if options.get("medial_axis") is None:  # one medial axis for every table
        mesh = prepare(mesh)
        options = dict(options, medial_axis=table_medial_axis(mesh, seed=args.seed, samples=options.get("samples")))
    for g, (placement, count) in enumerate(by_resting_pose(drawn)):
        gs = plan_for_placement(mesh, placement, hand=hand, seed=args.seed, top=top, **options)
        out(f"{name}: placed {placement.note}; {len(gs)} grasps planned for that table, "
            f"{int(gs.force_closure.sum())} force closure; {count} placement(s), "
            + (f"condition {args.condition}" if hand == ARMAR_HAND else f"hand {getattr(hand, 'name', hand)} floating"))
        yield placement, count, args.seed * 1000 + g, gs


def _write_records(path: Path, trials) -> None:
    records = [dict(placement=t.placement, condition=t.condition, success=t.success, reason=t.reason,
                    rise=t.rise, slip=t.slip, contacts=list(t.contacts), shake_held=t.shake_held,
                    hand_error=t.hand_error, calibrated_hand_error=t.calibrated_hand_error,
                    grasp_error=t.grasp_error, object_pose=t.object_pose.tolist(),
                    pose_error=t.pose_error, rotation_error=t.rotation_error, platform_turn=t.platform_turn,
                    stands={str(k): list(v) for k, v in t.stands.items()},
                    record=t.record.as_dict())
               for t in trials]
    _write_json(path, records)


def _write_json(path: Path, records) -> None:
    """Write whole or not at all: a partial file never stays behind."""
    from matgrasp.fileio import atomic_write
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(path, "w") as f:
        f.write(json.dumps(records, indent=1, default=float))


def _perception_database(paths, units, out, target_size=None):
    """The object database perception identifies the objects with: every bundled object plus
    the meshes given, trained once and cached by their content hashes, the training options and
    the package version (training takes tens of seconds; a cached database loads in a fraction
    of one)."""
    import hashlib

    import matgrasp
    from matgrasp.perception import ObjectDatabase
    from matgrasp.resources import bundled_objects, user_cache_dir
    meshes = {name: matgrasp.load_mesh(str(p)) for name, p in bundled_objects().items()}
    for p in paths:
        meshes.setdefault(Path(p).stem, matgrasp.load_mesh(str(p), units=units, target_size=target_size))
    # Keyed on what the database depends on: the meshes, the training options and the code that
    # trained it (a database of older code or other options is never loaded).
    import dataclasses
    import matgrasp.perception as perception
    from matgrasp.perception.database import TrainOptions
    code = hashlib.sha256(b"".join(f.read_bytes() for f in sorted(Path(perception.__file__).parent.glob("*.py"))))
    key = hashlib.sha256(";".join([f"{n}={matgrasp.mesh_hash(m)}" for n, m in sorted(meshes.items())] +
                                  [repr(dataclasses.asdict(TrainOptions())), matgrasp.__version__,
                                   code.hexdigest()]).encode())
    cached = user_cache_dir("perception") / f"objects-{key.hexdigest()[:16]}.npz"
    if cached.is_file():
        return ObjectDatabase.load(cached)
    out(f"perception: training the view database of {len(meshes)} objects (once; cached in {cached})")
    db = ObjectDatabase.train(meshes)
    cached.parent.mkdir(parents=True, exist_ok=True)
    db.save(cached)
    return db


__all__ = ["add_execute_command", "run_execute"]
