"""Floating-hand benchmark: do the planner's force-closure grasps hold in physics?

For every bundled object: plan (seed 0), then on the floating-hand rig (matgrasp.sim) close
each chosen grasp with a squeeze, lift 0.10 m against gravity, hold, and shake (m g along 6
directions). Grasps tested per object: --per-object force-closure grasps drawn uniformly at
random (seeded) from all of the plan's force-closure grasps, and --non-fc grasps drawn the same
way from the others; the hold rate is over these samples as drawn. Each grasp is tried at
every friction of --friction (hand and object geoms alike; default the planner's mu, the
headline, and 1.0). Within the drawn force-closure sample, the half of larger epsilon and the
half of smaller epsilon are counted apart, so whether epsilon ranks grasps shows without
choosing grasps by it. Prints one table row per object and friction.

--force-test adds DexGraspBench's six-force test (FloatingHandRig.force_test, after BODex's
DexGraspBench ``fc_mocap`` evaluator: per direction the rig is reset, the grasp closed with the
squeeze in zero gravity, then 10 N per kg of the object pushes it along +-x, +-y, +-z for 2 s;
held if under every force it moved < 5 cm and turned < 15 degrees). DexGraspBench sets every
object's mass to 0.1 kg, friction 0.6 and torsional friction 0.02 m (MuJoCo condim 4: give
--torsional 0.02); here each object keeps its mass (sim_object's).

    PYTHONPATH=python .venv/bin/python benchmarks/bench_floating_hand.py [--objects mug box]
        [--friction 0.5 1.0] [--squeeze 0.15] [--per-object 40] [--non-fc 20] [--close planned|full]
        [--meshes ../shared/meshes/banana.obj ...] [--decomposition auto|vhacd|coacd] [--force-test]
        [--physics-contacts] [--contact-distance 0.003] [--plan-torsional 0.02]

--physics-contacts (with --force-test) also rates, for every drawn grasp that is not force
closure, the simulator's own contacts after the squeeze (FloatingHandRig.closed_contacts) by the
planner's measure, and counts how many of those held: whether the planner's label or its
contact set is what misses. --contact-distance and --plan-torsional plan with a wider contact
band and with soft-finger contacts (plan_grasps' contact_distance, torsional_friction).

--close full drives every finger DoF toward its upper limit with the force limit instead of
to the planned values, so each joint stops only where it meets the object (distal joints go on
after the proximal ones stop, GraspIt's auto-grasp): what a closing model with squeeze would
find. --meshes takes other meshes; one whose largest extent exceeds 0.3 m is taken as unitless
and scaled to 0.12 m.

Timings come from a shared 2-core machine: read them as rough.
"""

from __future__ import annotations

import argparse
import collections
import pathlib
import time

import numpy as np

import matgrasp
from matgrasp.resources import bundled_objects
from matgrasp.sim import FloatingHandRig, PhysicsSettings, sim_object


#: The friction coefficient the planner's force-closure test assumes (its one home).
PLANNER_MU = matgrasp._core.GraspTrialOptions().quality.mu


def chosen_grasps(gs, per_object: int, non_fc: int, rng):
    """(force-closure sample, other sample): each drawn uniformly without replacement, in
    row order."""
    fc = np.flatnonzero(gs.force_closure)
    others = np.flatnonzero(~gs.force_closure)
    drawn = np.sort(rng.permutation(fc)[:per_object])
    return drawn, np.sort(rng.permutation(others)[:non_fc])


def epsilon_halves(gs, drawn):
    """The drawn grasps split at their median epsilon: (larger half, smaller half); an odd
    middle one goes to the larger half."""
    by_eps = drawn[np.argsort(-gs.epsilon[drawn], kind="stable")]
    upper = (len(by_eps) + 1) // 2
    return by_eps[:upper], by_eps[upper:]


def cluster(points, normals, radius: float):
    """Contacts merged as the planner merges its own (greedy, within ``radius`` of a cluster's
    running mean; normals summed): the simulator's contacts made comparable with the plan's."""
    means, sums, counts = [], [], []
    for p, n in zip(points, normals):
        for i in range(len(means)):
            if np.linalg.norm(means[i] - p) < radius:
                counts[i] += 1
                means[i] += (p - means[i]) / counts[i]
                sums[i] = sums[i] + n
                break
        else:
            means.append(p.astype(float).copy()), sums.append(n.astype(float).copy()), counts.append(1)
    normals_out = [v / np.linalg.norm(v) if np.linalg.norm(v) > 1e-9 else v for v in sums]
    return np.reshape(means, (-1, 3)), np.reshape(normals_out, (-1, 3))


def physics_force_closure(rig, prepared, pose, q, squeeze, mu, open_by=None) -> bool:
    """Whether the simulator's contacts, once the grasp is closed with its squeeze, are force
    closure by the planner's own measure (point contacts, ``mu``, torques about the volume
    centroid scaled by 1 / its largest vertex distance, contacts merged within the planner's
    cluster_radius)."""
    points, normals = rig.closed_contacts(pose, q, squeeze=squeeze, open_by=open_by)
    points, normals = cluster(points, normals, matgrasp._core.GraspTrialOptions().cluster_radius)
    if len(points) < 2 or np.any(np.linalg.norm(normals, axis=1) < 1e-9):
        return False
    return bool(matgrasp.grasp_quality(points, normals, mu=mu, center=prepared.centroid,
                                       torque_scale=1.0 / prepared.max_radius, method="expanding").force_closure)


def rate(held: int, n: int) -> str:
    return f"{held}/{n} ({100 * held / n:.0f} %)" if n else "0/0"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--objects", nargs="*", default=None)
    ap.add_argument("--friction", type=float, nargs="+", default=[PLANNER_MU, 1.0],
                    help=f"frictions to try each grasp at (default: the planner's mu {PLANNER_MU:g}, then 1.0)")
    ap.add_argument("--squeeze", type=float, default=0.15)
    ap.add_argument("--per-object", type=int, default=40)
    ap.add_argument("--non-fc", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--close", choices=("planned", "full"), default="planned")
    ap.add_argument("--meshes", nargs="*", default=None)
    ap.add_argument("--decomposition", default="auto")
    ap.add_argument("--hand", default="armar3_right",
                    help="a bundled hand in matgrasp's conventions (armar3_right, barrett_bh8_282, robotiq_2f85, "
                         "parallel_jaw) or such a URDF path")
    ap.add_argument("--patch-grid", type=int, default=-1,
                    help="plan with N x N patch contacts (default -1: the hand's own, 3 for a gripper, else 0)")
    ap.add_argument("--plan-mu", type=float, default=PLANNER_MU,
                    help="the friction coefficient the planner's force-closure test assumes (default: its own, %(default)s)")
    ap.add_argument("--contact-distance", type=float, default=None, metavar="M",
                    help="plan with this contact band: a hand shape within M m of the object after closing touches "
                         "it (default: the planner's, 1 mm)")
    ap.add_argument("--plan-torsional", type=float, default=None, metavar="M",
                    help="plan with soft-finger contacts of torsional friction M m (plan_grasps(torsional_friction=M); "
                         "default: the planner's point contacts)")
    ap.add_argument("--physics-contacts", action="store_true",
                    help="with --force-test: also close each drawn grasp that is not force closure and rate the "
                         "simulator's contacts after the squeeze with the planner's measure; prints how many of those "
                         "grasps are force closure in physics and how many of those held")
    ap.add_argument("--force-test", action="store_true",
                    help="also run DexGraspBench's six-force test on each drawn grasp (FloatingHandRig.force_test: "
                         "10 N/kg along +-x, +-y, +-z, 2 s each, held if it moved < 5 cm and turned < 15 degrees)")
    ap.add_argument("--torsional", type=float, default=None, metavar="M",
                    help="contacts with torsional friction M m (condim 4; DexGraspBench's contact model: 0.02) "
                         "instead of sliding friction alone (condim 3, the project's default)")
    ap.add_argument("--open-by", type=float, default=None, metavar="RAD",
                    help="start each closing from a pre-grasp, every finger DoF RAD short of its planned value "
                         "(DexGraspBench's pregrasp_qpos), instead of fully open (the default)")
    ap.add_argument("--quick", action="store_true", help="tiny inputs (seconds): a smoke test that the benchmark still runs, no figure")
    args = ap.parse_args(argv)
    if args.quick:
        args.objects, args.per_object, args.non_fc, args.force_test = ["bottle"], 2, 1, True
        args.torsional = 0.02 if args.torsional is None else args.torsional
    objects = dict(bundled_objects())
    if args.meshes:
        objects = {pathlib.Path(m).stem: pathlib.Path(m) for m in args.meshes}
    names = args.objects or list(objects)
    frictions = list(dict.fromkeys(args.friction))  # each once, in the order given
    contact = {} if args.torsional is None else dict(condim=4, torsional=args.torsional)
    settings = {f: PhysicsSettings(friction=f, **contact) for f in frictions}
    s0 = settings[frictions[0]]
    used = matgrasp._core._resolved_patch_grid(matgrasp.load_hand(args.hand),
                                               matgrasp.planning.trial.trial_options(patch_grid=args.patch_grid))
    print(f"hand {args.hand}, patch_grid {used}" +
          (f", planned with torsional friction {args.plan_torsional:g} m" if args.plan_torsional is not None else "") +
          (f", contact band {args.contact_distance:g} m" if args.contact_distance is not None else "") + f"; close {args.close}, frictions {frictions} (planned at mu {args.plan_mu:g}), " +
          (f"pre-grasp {args.open_by:g} rad short, " if args.open_by is not None else "from open, ") +
          f"contacts condim {s0.condim}" + (f" torsional {s0.torsional:g} m" if s0.condim == 4 else "") + f", squeeze {args.squeeze} rad, "
          f"hand kp {s0.hand_kp} N m/rad, max torque {s0.hand_max_torque} N m; per object {args.per_object} "
          f"force-closure and {args.non_fc} other grasps drawn at random (seed {args.seed})")
    print("| object | friction | mass kg | parts | FC held | larger-eps half held | smaller-eps half held | "
          "FC shake ok | FC six-force ok | non-FC six-force ok | non-FC held | wall s/trial | sim s/trial | failures (FC) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    totals = {f: collections.Counter() for f in frictions}
    for name in names:
        rng = np.random.default_rng(args.seed)
        mesh = matgrasp.load_mesh(objects[name])
        extent = float(np.max(mesh.vertices.max(0) - mesh.vertices.min(0)))
        if extent > 0.3:
            mesh = matgrasp.load_mesh((np.asarray(mesh.vertices) * (0.12 / extent), np.asarray(mesh.faces)))
        planning = {} if args.contact_distance is None else dict(contact_distance=args.contact_distance)
        if args.plan_torsional is not None:
            planning["torsional_friction"] = args.plan_torsional
        prepared = matgrasp.prepare(mesh)  # planned on, and the reference of --physics-contacts' rating
        gs = matgrasp.plan_grasps(prepared, hand=args.hand, mu=args.plan_mu, seed=args.seed,
                                  patch_grid=args.patch_grid, **planning)
        fc, others = chosen_grasps(gs, args.per_object, args.non_fc, rng)
        larger, smaller = epsilon_halves(gs, fc)
        for friction in frictions:
            obj = sim_object(mesh, name, friction=friction, decomposition=args.decomposition)
            rig = FloatingHandRig(obj, hand=args.hand, settings=settings[friction])
            order = [list(gs.dof_names).index(d) for d in rig.dofs]   # the planner's DoFs in the rig's order
            results, forced, physics_fc = {}, {}, {}
            sim_seconds = 0.0
            t0 = time.perf_counter()
            for g in np.concatenate([fc, others]).astype(int):
                q = gs.joint_values[g][order]
                if args.close == "full":
                    q = np.where([d != "palm_flexion" for d in rig.dofs], rig.model.actuator_ctrlrange[:, 1], q)
                results[g] = rig.trial(gs.poses[g], q, squeeze=args.squeeze, open_by=args.open_by)
                sim_seconds += float(rig.data.time)  # each trial starts from time 0 (mj_resetData)
                if args.force_test:
                    forced[g] = rig.force_test(gs.poses[g], q, squeeze=args.squeeze, open_by=args.open_by).held()
                    sim_seconds += 6 * float(rig.data.time)  # six runs of the same length
                if args.physics_contacts and args.force_test and not gs.force_closure[g]:
                    physics_fc[g] = physics_force_closure(rig, prepared, gs.poses[g], q, args.squeeze, args.plan_mu,
                                                          args.open_by)
            wall = (time.perf_counter() - t0) / max(1, len(results))
            sim_t = sim_seconds / max(1, len(results))  # measured: simulated seconds per trial
            held = lambda ids: sum(results[int(g)].held for g in ids)
            shake = sum(bool(results[int(g)].shake_held) for g in fc)
            six = lambda ids: f"{sum(forced[int(g)] for g in ids)}/{len(ids)}" if args.force_test else "-"
            fails = collections.Counter(results[int(g)].reason for g in fc if not results[int(g)].held)
            print(f"| {name} | {float(friction)!r} | {obj.mass:.3f} | {len(obj.decomposition)} | {held(fc)}/{len(fc)} | "
                  f"{held(larger)}/{len(larger)} | {held(smaller)}/{len(smaller)} | {shake}/{len(fc)} | "
                  f"{six(fc)} | {six(others)} | {held(others)}/{len(others)} | {wall:.2f} | {sim_t:.1f} | {dict(fails)} |", flush=True)
            totals[friction].update(fc_held=held(fc), fc=len(fc), larger=held(larger), nlarger=len(larger),
                                    smaller=held(smaller), nsmaller=len(smaller), shake=shake, other=held(others),
                                    six_fc=sum(forced.get(int(g), False) for g in fc),
                                    six_other=sum(forced.get(int(g), False) for g in others),
                                    nother=len(others),
                                    phys_fc=sum(physics_fc.values()),
                                    phys_fc_held=sum(forced[g] for g, v in physics_fc.items() if v),
                                    phys_other_held=sum(forced[g] for g, v in physics_fc.items() if not v),
                                    phys_other=sum(not v for v in physics_fc.values()))
    for friction in frictions:
        t = totals[friction]
        print(f"| all | {float(friction)!r} | | | {rate(t['fc_held'], t['fc'])} | {t['larger']}/{t['nlarger']} | "
              f"{t['smaller']}/{t['nsmaller']} | {t['shake']}/{t['fc']} | "
              f"{rate(t['six_fc'], t['fc']) if args.force_test else '-'} | "
              f"{rate(t['six_other'], t['nother']) if args.force_test else '-'} | {rate(t['other'], t['nother'])} | | | |")
    for friction in frictions if args.physics_contacts and args.force_test else ():
        t = totals[friction]
        print(f"friction {float(friction)!r}: of {t['nother']} drawn grasps that are not force closure, {t['phys_fc']} are "
              f"force closure by the simulator's contacts after the squeeze, {t['phys_fc_held']} of them held the six "
              f"forces; of the other {t['phys_other']}, {t['phys_other_held']} held")
    t = totals[frictions[0]]
    label = " (the friction planned with)" if frictions[0] == args.plan_mu else ""
    print(f"headline at friction {float(frictions[0])!r}{label}: {rate(t['fc_held'], t['fc'])} of the drawn "
          f"force-closure grasps held")


if __name__ == "__main__":
    main()
