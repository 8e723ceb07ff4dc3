"""plan_many: plan grasps of many objects (x a sweep grid) on a local pool or a Dask cluster,
resumably.

Each object x setting is one task (task.py). The driver only submits, collects records,
draws progress and keeps the manifest current (rewritten at most every 2 s and at the end),
so a run killed at any moment leaves complete outputs, a manifest of what was recorded, and
a folder that a rerun continues from.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from typing import Dict, List, Optional, Sequence

from matgrasp.batch import manifest as mf
from matgrasp.batch.cluster import _distributed, check_scheduler_address, dask_pool
from matgrasp.batch.local_pool import LocalPool, default_workers
from matgrasp.batch.inputs import expand_inputs
from matgrasp.batch.outdir import locked_output_dir
from matgrasp.batch.parameters import base_parameters, expand_grid, parameters_hash
from matgrasp.batch.summary import summary_table
from matgrasp.batch.task import Task, base_record, run_task
from matgrasp.overrides import with_overrides
from matgrasp.planning.planner import _P  # the defaults, from the C++ options structs

_MANIFEST_INTERVAL = 2.0  # seconds between manifest rewrites during a run, at least


@dataclasses.dataclass
class BatchResult:
    """What a batch did. records: one per task of this run that finished (sorted like the
    manifest); manifest: the paths of manifest.json and manifest.csv."""
    records: List[dict]
    out_dir: str
    manifest: List[str]
    seconds: float
    workers: int
    total_tasks: int
    interrupted: bool = False

    def counts(self) -> Dict[str, int]:
        c = {s: 0 for s in mf.STATUSES}
        for r in self.records:
            c[r["status"]] += 1
        return c

    @property
    def failures(self) -> List[dict]:
        return [r for r in self.records if r["status"] not in ("ok", "skipped")]

    def summary(self) -> str:
        return summary_table(self.records, self.seconds, self.workers, self.total_tasks, self.interrupted)


class BatchInterrupted(KeyboardInterrupt):
    """KeyboardInterrupt raised by plan_many after it stopped cleanly; ``result`` holds what
    was finished (already in the manifest)."""

    def __init__(self, result: BatchResult):
        super().__init__("batch interrupted")
        self.result = result


def _check_positive(name, value, kind=float):
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
        raise ValueError(f"{name} must be a positive number or None, got {value!r}")
    if kind is int and int(value) != value:
        raise ValueError(f"{name} must be a whole number, got {value!r}")
    return kind(value)


def make_tasks(inputs, out_dir: str, *, grid=None, units=None, target_size=None, recursive=False,
               force=False, timeout=None, threads_per_object=1, memory_limit=None, **params) -> List[Task]:
    """The tasks of a batch, objects in input order, each object's settings in grid order."""
    objects = expand_inputs(inputs, recursive=recursive, units=units)
    settings = [(s, parameters_hash(s)) for s in expand_grid(base_parameters(**params), grid)]
    out_dir = os.path.abspath(os.fspath(out_dir))
    return [Task(name=o.name, source=o.path, units=o.units, target_size=target_size, parameters=s,
                 params_hash=h, out_dir=out_dir, force=force, timeout=timeout, threads=threads_per_object,
                 memory_limit=memory_limit)
            for o in objects for s, h in settings]


def _failure(task: Task, exc: BaseException) -> dict:
    """Record of a task whose future failed: its Dask worker died (KilledWorker) or the task
    could not run there (its child interpreter did not start)."""
    record = base_record(task)
    crashed = type(exc).__name__ == "KilledWorker"
    record.update(status="crashed" if crashed else "failed",
                  error=("the worker process died while planning it" if crashed else f"{type(exc).__name__}: {exc}"))
    return record


def _progress_bar(total: int, progress: Optional[bool]):
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    # disable=None: tqdm stays quiet when stderr is not a terminal.
    return tqdm(total=total, unit="obj", disable=None if progress is None else not progress, file=sys.stderr,
                dynamic_ncols=True, mininterval=0.5, smoothing=0.1)


@dataclasses.dataclass(frozen=True)
class BatchOptions:
    """What a batch does with each object: the planning parameters (as in plan_grasps; ``k``
    keeps spheres with r >= k r_max, the paper's r_min = k r_max) and the limits of one
    object's task. force: replan objects whose output exists with the same content hash and
    parameters (skipped otherwise). timeout: seconds per object before it is stopped and
    recorded as "timeout"; memory_limit: bytes of address space per object.
    threads_per_object: threads of one plan (results do not depend on it)."""

    hand: str = "armar3_right"
    r_n: float = _P.candidates.symmetry.r_n
    k: float = _P.candidates.symmetry.filter.k
    mu: float = _P.trial.quality.mu
    seed: int = 0
    samples: int = _P.medial_axis.samples
    max_seeds: Optional[int] = _P.candidates.max_seeds
    force: bool = False
    timeout: Optional[float] = None
    threads_per_object: int = 1
    memory_limit: Optional[int] = None

    def parameters(self) -> dict:
        """The planning parameters, as base_parameters takes them."""
        return dict(hand=self.hand, r_n=self.r_n, k=self.k, mu=self.mu, seed=self.seed, samples=self.samples,
                    max_seeds=self.max_seeds)


def plan_many(inputs: Sequence, out_dir, *, grid: Optional[dict] = None, units=None, target_size: Optional[float] = None,
              recursive: bool = False, workers: Optional[int] = None, scheduler: Optional[str] = None, client=None,
              progress: Optional[bool] = None, options: Optional[BatchOptions] = None, **overrides) -> BatchResult:
    """Plan grasps of every object in ``inputs`` with every setting of ``grid``.

    inputs: mesh files, folders, list files (see inputs.expand_inputs); out_dir: where
    ``<object>.<params-hash>.npz`` (GraspSet.save) and manifest.json / manifest.csv go.
    options: BatchOptions, the planning parameters and each object's limits (keyword arguments
    override its fields: ``plan_many(files, out, r_n=0.02, timeout=60)``). grid: {"r_n": [...],
    "k": [...], "mu": [...]} sweeps those parameters (the others from ``options``). units,
    target_size: as in load_mesh, for objects whose list line names no units. workers:
    objects planned at once on this machine (the local pool: a thread and a child interpreter
    each; default: the cores); scheduler: address of an existing Dask scheduler instead (its
    workers must import matgrasp and see the same paths); client: an existing
    distributed.Client. progress: a bar on stderr (None: only on a terminal).

    Returns a BatchResult. Failed objects are records (status failed / timeout / crashed with
    the error), never exceptions. On KeyboardInterrupt the workers are stopped, the manifest
    is written, no partial file remains, and BatchInterrupted (a KeyboardInterrupt) is
    raised; a rerun continues where it stopped.
    """
    if out_dir is None or not isinstance(out_dir, (str, os.PathLike)) or not os.fspath(out_dir):
        raise ValueError(f"out_dir must be a folder path, got {out_dir!r}")
    if sum(x is not None for x in (workers, scheduler, client)) > 1:
        raise ValueError("workers, scheduler and client are alternatives: give at most one")
    o = with_overrides(BatchOptions, options, overrides)
    workers = _check_positive("workers", workers, int)
    timeout = _check_positive("timeout", o.timeout)
    memory_limit = _check_positive("memory_limit", o.memory_limit, int)
    threads_per_object = _check_positive("threads_per_object", o.threads_per_object, int) or 1
    if scheduler is not None:
        check_scheduler_address(scheduler)
    out_dir = os.path.abspath(os.fspath(out_dir))
    tasks = make_tasks(inputs, out_dir, grid=grid, units=units, target_size=target_size, recursive=recursive,
                       force=o.force, timeout=timeout, threads_per_object=threads_per_object,
                       memory_limit=memory_limit, **o.parameters())
    if scheduler is not None:
        _distributed()  # a missing extra is said before the output folder is touched
    import matgrasp
    extra = {"matgrasp_version": matgrasp.__version__}

    with locked_output_dir(out_dir):
        previous = mf.read_manifest(out_dir)
        done: List[dict] = []
        t0 = time.perf_counter()
        interrupted = False
        n_workers = 0
        bar = None
        try:
            with _pool(scheduler, workers, client) as pool:
                n_workers = pool.workers or workers or default_workers()
                # Largest files first: long objects at the end would leave workers idle.
                sizes = [os.path.getsize(t.source) if os.path.isfile(t.source) else 0 for t in tasks]
                order = sorted(range(len(tasks)), key=lambda i: -sizes[i])
                futures = {pool.submit(tasks[i], priority=len(order) - rank): tasks[i]
                           for rank, i in enumerate(order)}
                bar = _progress_bar(len(tasks), progress)
                last_write, interval = time.monotonic(), _MANIFEST_INTERVAL
                bad = 0
                try:
                    for f in pool.as_completed(futures):
                        task = futures[f]
                        try:
                            record = f.result()
                        except Exception as e:  # noqa: BLE001 - the worker died or the task could not run
                            record = _failure(task, e)
                        done.append(record)
                        bad += record["status"] not in ("ok", "skipped")
                        if bar is not None:
                            bar.update(1)
                            if bad:
                                bar.set_postfix_str(f"{bad} failed", refresh=False)
                        if time.monotonic() - last_write > interval:
                            started = time.monotonic()
                            mf.write_manifest(out_dir, {**previous, **{mf.key(r): r for r in done}}.values(), extra)
                            last_write = time.monotonic()
                            # Rewriting grows with the records: keep it under 5 % of the driver's time.
                            interval = max(_MANIFEST_INTERVAL, 20 * (last_write - started))
                except KeyboardInterrupt:
                    interrupted = True
                    pool.stop(futures)
        except KeyboardInterrupt:
            interrupted = True  # during start-up or shut-down of the pool
        finally:
            if bar is not None:
                bar.close()
            paths = mf.write_manifest(out_dir, {**previous, **{mf.key(r): r for r in done}}.values(), extra)
        result = BatchResult(records=mf.sort_records(done), out_dir=out_dir, manifest=paths,
                             seconds=time.perf_counter() - t0, workers=n_workers, total_tasks=len(tasks),
                             interrupted=interrupted)
    if interrupted:
        raise BatchInterrupted(result)
    return result


def _pool(scheduler: Optional[str], workers: Optional[int], client):
    """The local pool, or a Dask pool where a scheduler or client is given."""
    if scheduler is None and client is None:
        return LocalPool(workers or default_workers())
    return dask_pool(scheduler=scheduler, client=client)
