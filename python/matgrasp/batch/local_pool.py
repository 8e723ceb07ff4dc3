"""The pool a batch runs on by default: one thread of this process per worker, each waiting on
its own child interpreter (isolation.py), which does the loading, planning and saving.

Why threads and not Dask's LocalCluster (the default before): the planning already happens in
the children, so worker processes only add their own housekeeping (a nanny and a worker per
slot, heartbeats, the scheduler in the driver). Measured on bench_batch.py's 100 objects, 2
workers, one session on the idle 2-core machine: LocalCluster 35.3 s wall and 68.7 s CPU, this
pool 28.6 s and 56.3 s. Dask stays the way to a cluster (cluster.py).
"""

from __future__ import annotations

import concurrent.futures
import os
import threading
from typing import Iterable, Iterator, List

from matgrasp.batch import isolation
from matgrasp.batch.task import Task, run_task

#: Seconds between looks at the stop flag while a child plans: a flag read, so it can be short.
LOCAL_POLL = 0.1


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class LocalPool:
    """``workers`` threads running run_task; tasks start in the order they are submitted.
    Closing it (the end of a ``with``) waits for the running tasks and ends the children."""

    def __init__(self, workers: int):
        self.workers = workers
        self._stop = threading.Event()
        self._threads: set = set()
        self._futures: List[concurrent.futures.Future] = []
        self._executor = concurrent.futures.ThreadPoolExecutor(workers, thread_name_prefix="matgrasp-batch")

    def _run(self, task: Task) -> dict:
        self._threads.add(threading.get_ident())
        return run_task(task, should_stop=self._stop.is_set, poll=LOCAL_POLL)

    def submit(self, task: Task, priority: int = 0) -> concurrent.futures.Future:
        """priority is Dask's; here the order of submission decides."""
        future = self._executor.submit(self._run, task)
        self._futures.append(future)
        return future

    @staticmethod
    def as_completed(futures: Iterable[concurrent.futures.Future]) -> Iterator[concurrent.futures.Future]:
        return concurrent.futures.as_completed(list(futures))

    def stop(self, futures: Iterable[concurrent.futures.Future]) -> None:
        """Running tasks kill their children within LOCAL_POLL; the others never start."""
        self._stop.set()
        for f in futures:
            f.cancel()

    def __enter__(self) -> "LocalPool":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None:  # the batch failed: nothing more is collected
            self.stop(self._futures)
        try:
            concurrent.futures.wait(self._futures)
        except KeyboardInterrupt:  # Ctrl-C while waiting: stop the tasks, then wait for that
            self.stop(self._futures)
            concurrent.futures.wait(self._futures)
            raise
        finally:
            # The children before their threads end: a child dies with its thread
            # (PR_SET_PDEATHSIG); one closed here is also reaped.
            isolation.close_children(self._threads)
            self._executor.shutdown(wait=True)
