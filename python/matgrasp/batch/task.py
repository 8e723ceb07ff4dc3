"""One object x one parameter setting: the unit of work a batch hands to a worker.

``run_task`` runs on a worker (a thread of the local pool or a Dask worker). The object is loaded, hashed,
compared with an existing output and planned in a child interpreter (see isolation.py), so a
bad mesh, a hang or a crash becomes a record with its error and the worker goes on. The
output appears in one rename: the child saves into its own folder under ``.partial/`` and
moves the finished file into place, so an interruption at any point leaves either the whole
file or none.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import socket
import time
from typing import Callable, Optional

import numpy as np

import matgrasp
from matgrasp.batch.inputs import Units
from matgrasp.batch.isolation import BatchStopped, run_isolated
from matgrasp.batch.manifest import PARTIAL_DIR

#: Seconds between looks at the batch's stop event while a child plans (one scheduler round
#: trip each; most objects finish before the first look).
STOP_POLL = 1.0


@dataclasses.dataclass(frozen=True)
class Task:
    """Everything a worker needs; paths are absolute (a cluster's workers share the files)."""
    name: str
    source: str
    units: Units
    target_size: Optional[float]
    parameters: dict
    params_hash: str
    out_dir: str
    force: bool = False
    timeout: Optional[float] = None
    threads: int = 1
    memory_limit: Optional[int] = None

    @property
    def output(self) -> str:
        """File name of the result inside out_dir."""
        return f"{self.name}.{self.params_hash}.npz"

    @property
    def partial_dir(self) -> str:
        return os.path.join(self.out_dir, PARTIAL_DIR, self.output)


def base_record(task: Task) -> dict:
    p = task.parameters
    return {"object": task.name, "source": task.source, "units": "" if task.units is None else str(task.units),
            "content_hash": "", "params_hash": task.params_hash, "r_n": p["r_n"], "k": p["k"], "mu": p["mu"],
            "parameters": dict(p), "status": "", "spheres": None, "tried": None, "grasps": None,
            "force_closure": None, "best_epsilon": None, "median_epsilon": None, "seconds": None, "cpu_seconds": None,
            "output": "", "error": ""}


def _numbers(gs) -> dict:
    eps = np.asarray(gs.epsilon)[np.asarray(gs.force_closure, dtype=bool)]
    counts = gs.info.get("counts", {})
    return {"spheres": counts.get("spheres"), "tried": counts.get("tried"), "grasps": len(gs),
            "force_closure": int(len(eps)),
            "best_epsilon": float(eps.max()) if len(eps) else None,
            "median_epsilon": float(np.median(eps)) if len(eps) else None}


def _previous(path: str, content_hash: str, params_hash: str) -> Optional[dict]:
    """The batch record stored in an existing output, if it was made from this content with
    these parameters; None otherwise (missing, unreadable, or made from something else)."""
    if not os.path.isfile(path):
        return None
    try:
        gs = matgrasp.GraspSet.load(path)
    except Exception:  # noqa: BLE001 - an unreadable output is replanned, not trusted
        return None
    batch = gs.info.get("batch", {})
    if batch.get("content_hash") != content_hash or batch.get("params_hash") != params_hash:
        return None
    return {**_numbers(gs), "seconds": batch.get("seconds"), "cpu_seconds": batch.get("cpu_seconds")}


def plan_object(task: Task) -> dict:
    """Load, hash, reuse or plan, save: the body that runs in the isolated child."""
    record = base_record(task)
    mesh = matgrasp.load_mesh(task.source, units=task.units, target_size=task.target_size)
    content_hash = matgrasp.mesh_hash(mesh)
    record["content_hash"] = content_hash
    final = os.path.join(task.out_dir, task.output)
    if not task.force:
        previous = _previous(final, content_hash, task.params_hash)
        if previous is not None:
            record.update(previous, status="skipped", output=task.output)
            return record
    p = task.parameters
    t0, c0 = time.perf_counter(), time.process_time()
    gs = matgrasp.plan_grasps(mesh, hand=p["hand"], r_n=p["r_n"], k=p["k"], mu=p["mu"], seed=p["seed"],
                              samples=p["samples"], max_seeds=p["max_seeds"], threads=task.threads)
    seconds, cpu_seconds = time.perf_counter() - t0, time.process_time() - c0
    gs.info["batch"] = {"object": task.name, "source": task.source, "content_hash": content_hash,
                        "params_hash": task.params_hash, "parameters": dict(p), "seconds": seconds,
                        "cpu_seconds": cpu_seconds}
    os.makedirs(task.partial_dir, exist_ok=True)
    staged = gs.save(os.path.join(task.partial_dir, task.output))
    os.replace(staged, final)
    os.rmdir(task.partial_dir)
    record.update(_numbers(gs), status="ok", seconds=seconds, cpu_seconds=cpu_seconds, output=task.output)
    return record


def _stop_signal(stop_event: Optional[str]) -> Optional[Callable[[], bool]]:
    """On a Dask worker, a poll of the batch's stop Event (set when the batch is interrupted),
    so that work on a remote cluster ends with the batch; None elsewhere."""
    if not stop_event:
        return None
    try:
        from distributed import Event, get_client, get_worker
        get_worker()
    except (ImportError, ValueError):
        return None
    event = Event(stop_event, client=get_client())
    return event.is_set


def run_task(task: Task, stop_event: Optional[str] = None, *, should_stop: Optional[Callable[[], bool]] = None,
             poll: float = STOP_POLL) -> dict:
    """Plan one task in an isolated child; always returns a record (status ok, skipped,
    failed, timeout or crashed). The batch stops it through ``should_stop`` (polled every
    ``poll`` seconds; the local pool's flag) or, on a Dask worker, the Dask Event named
    ``stop_event``: the child is killed and the record says failed, "stopped: the batch was
    interrupted" (the batch no longer reads it); a KeyboardInterrupt of this process still
    propagates."""
    if should_stop is None:
        should_stop = _stop_signal(stop_event)
    t0 = time.perf_counter()
    try:
        outcome = run_isolated(plan_object, (task,), timeout=task.timeout, memory_limit=task.memory_limit,
                               should_stop=should_stop, poll=poll)
    except BatchStopped:
        # Returned, not raised: a KeyboardInterrupt out of a Dask executor thread is printed as
        # an unhandled error with its traceback when the worker shuts down (Ctrl-C test, load 3).
        shutil.rmtree(task.partial_dir, ignore_errors=True)
        record = base_record(task)
        record.update(status="failed", error="stopped: the batch was interrupted",
                      seconds=time.perf_counter() - t0, worker=socket.gethostname())
        return record
    except BaseException:
        shutil.rmtree(task.partial_dir, ignore_errors=True)
        raise
    if outcome.kind == "ok":
        record = outcome.value
    else:
        shutil.rmtree(task.partial_dir, ignore_errors=True)  # what a killed child left
        record = base_record(task)
        record["seconds"] = time.perf_counter() - t0
        if outcome.kind == "error":
            record.update(status="failed", error=f"{outcome.error_type}: {outcome.message}")
        elif outcome.kind == "timeout":
            record.update(status="timeout", error=outcome.message)
        else:
            record.update(status="crashed", error=outcome.message)
    record["worker"] = socket.gethostname()
    return record
