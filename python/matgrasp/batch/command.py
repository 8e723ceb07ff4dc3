"""`matgrasp batch INPUTS... -o OUT_DIR`: the command line of plan_many.

``add_batch_command(subparsers)`` registers it on the main parser; ``cmd_batch(args)`` runs it
and returns the exit code: 0 every object planned (or reused), 1 some failed (see the
manifest) or interrupted, 3 bad input (the message names the option).
"""

from __future__ import annotations

import argparse
import sys

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 3


def _units(text):
    try:
        return float(text)
    except ValueError:
        return text


def add_batch_command(subparsers, parents=(), formatter_class=argparse.RawDescriptionHelpFormatter
                      ) -> argparse.ArgumentParser:
    """Register ``batch`` on ``subparsers`` (parents: shared option parsers such as --verbose;
    formatter_class: the main parser's help formatter)."""
    sp = subparsers.add_parser(
        "batch", help="plan grasps of many objects (x a parameter grid) on a local pool or a Dask cluster",
        description="Plan grasps of every object in INPUTS and write OUT_DIR/<object>.<params-hash>.npz "
                    "plus manifest.csv and manifest.json. A rerun skips objects whose output exists with "
                    "the same content and parameters.",
        epilog="Examples:\n  matgrasp batch objects/ -o grasps/\n"
               "  matgrasp batch kit.txt --units mm -o kit-grasps/ --grid r_n=0.005,0.01,0.02 --grid mu=0.3,0.5\n"
               "  matgrasp batch ycb/ --recursive -o ycb-grasps/ --scheduler tcp://10.0.0.5:8786",
        parents=list(parents), formatter_class=formatter_class)
    sp.add_argument("inputs", nargs="+", metavar="INPUTS",
                    help="mesh files, folders of them, or text files listing them (one per line, optional units=mm)")
    sp.add_argument("-o", "--output", dest="out_dir", required=True, metavar="OUT_DIR", help="folder for the results")
    run = sp.add_argument_group("where it runs")
    run.add_argument("--workers", type=int, default=None,
                     help="objects planned at once on this machine, each in its own child process (default: the number of cores)")
    run.add_argument("--scheduler", default=None, metavar="ADDR",
                     help="run on an existing Dask cluster, e.g. tcp://HOST:8786 (its workers need matgrasp "
                          "and the same paths)")
    run.add_argument("--timeout", type=float, default=None, metavar="S", help="seconds per object before it is stopped")
    run.add_argument("--memory-limit", type=float, default=None, metavar="GB",
                     help="address space per object, GiB (an object needing more is recorded as failed)")
    run.add_argument("--threads-per-object", type=int, default=1, help="threads of one plan (default: %(default)s)")
    run.add_argument("--force", action="store_true", help="replan objects that already have an output")
    run.add_argument("--quiet", action="store_true", help="no progress bar and no per-object table")
    obj = sp.add_argument_group("objects")
    obj.add_argument("--recursive", action="store_true", help="look for meshes in subfolders of folders too")
    obj.add_argument("--units", type=_units, default=None,
                     help="units of the files: m (default), cm, mm or a factor (list lines may override)")
    obj.add_argument("--target-size", type=float, default=None,
                     help="rescale every object so its largest extent is this many metres")
    plan = sp.add_argument_group("planning (as in `matgrasp plan`)")
    plan.add_argument("--hand", default="armar3_right", help="bundled hand name or URDF path (default: %(default)s)")
    from matgrasp.planning.planner import _P  # the defaults, from the C++ options structs
    plan.add_argument("--r-n", type=float, default=_P.candidates.symmetry.r_n,
                      help="neighbourhood radius r_N, metres (default: %(default)s)")
    plan.add_argument("--k", type=float, default=_P.candidates.symmetry.filter.k,
                      help="radius filter: keep spheres with r >= k r_max")
    plan.add_argument("--mu", type=float, default=_P.trial.quality.mu, help="friction coefficient (default: %(default)s)")
    plan.add_argument("--samples", type=int, default=_P.medial_axis.samples, help="surface samples for the medial axis")
    plan.add_argument("--max-seeds", type=int, default=_P.candidates.max_seeds,
                      help="at most this many seed spheres (0 = all)")
    plan.add_argument("--seed", type=int, default=0)
    plan.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,...",
                      help="sweep r_n, k or mu over these values (repeat for a product grid)")
    sp.set_defaults(run=cmd_batch)
    return sp


def cmd_batch(args) -> int:
    """Run the batch described by parsed arguments; print the summary table."""
    from matgrasp.batch.parameters import parse_grid
    from matgrasp.batch.runner import BatchInterrupted, plan_many

    try:
        grid = parse_grid(args.grid)
        memory = None
        if args.memory_limit is not None:
            if not args.memory_limit > 0:
                raise ValueError(f"--memory-limit must be positive GiB, got {args.memory_limit}")
            memory = int(args.memory_limit * 2**30)
        result = plan_many(args.inputs, args.out_dir, grid=grid, hand=args.hand, r_n=args.r_n, k=args.k, mu=args.mu,
                           seed=args.seed, samples=args.samples, max_seeds=args.max_seeds or None, units=args.units,
                           target_size=args.target_size, recursive=args.recursive, workers=args.workers,
                           scheduler=args.scheduler, force=args.force, timeout=args.timeout,
                           threads_per_object=args.threads_per_object, memory_limit=memory,
                           progress=False if args.quiet else None)
    except BatchInterrupted as e:
        r = e.result
        print(r.summary() if not args.quiet else "", file=sys.stderr)
        print(f"matgrasp batch: interrupted after {len(r.records)} of {r.total_tasks} tasks; the manifest is "
              f"written and no partial file is left; run the same command again to continue", file=sys.stderr)
        return EXIT_FAILED
    except ValueError as e:
        print(f"matgrasp batch: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.quiet:
        c = result.counts()
        print(f"{len(result.records)} tasks: " + ", ".join(f"{k} {v}" for k, v in c.items()))
    else:
        print(result.summary())
    print(f"manifest: {result.manifest[0]}")
    return EXIT_FAILED if result.failures else EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    """A parser with only the batch command, for ``python -m matgrasp.batch``."""
    p = argparse.ArgumentParser(prog="matgrasp")
    sub = p.add_subparsers(dest="command", required=True)
    add_batch_command(sub)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    return args.run(args)
