"""A batch on an existing Dask distributed cluster (https://distributed.dask.org): by
scheduler address, or a Client the caller made. Dask does the scheduling; each task plans in
a child interpreter on its worker (task.py). Local runs use local_pool.py instead."""

from __future__ import annotations

import contextlib
import time
import uuid
from typing import Iterable, Iterator, Optional

from matgrasp.batch.task import Task, run_task

_STOP_GRACE = 2.5  # seconds a remote task needs to see the stop event (it polls every STOP_POLL = 1 s)


def check_scheduler_address(scheduler: str) -> str:
    """An address Dask can dial: tcp://HOST:PORT (or another Dask protocol), or HOST:PORT."""
    if not isinstance(scheduler, str) or not scheduler.strip():
        raise ValueError(f"scheduler must be an address like tcp://HOST:PORT, got {scheduler!r}")
    rest = scheduler.split("://", 1)[-1]
    host, _, port = rest.rpartition(":")
    if not host or not port.isdigit():
        raise ValueError(f"scheduler must be an address like tcp://HOST:PORT, got {scheduler!r}")
    return scheduler


def _distributed():
    try:
        import distributed
    except ImportError:
        raise ImportError("matgrasp batch on a Dask cluster needs Dask: pip install 'matgrasp[batch]' "
                          "(or pip install 'dask[distributed]')") from None
    return distributed


class DaskPool:
    """A batch's tasks on a Dask client, with the interface of local_pool.LocalPool."""

    def __init__(self, client):
        self.client = client
        self.workers = len(client.scheduler_info().get("workers", {}))
        self._stop_event = f"matgrasp-batch-stop-{uuid.uuid4().hex}"

    def submit(self, task: Task, priority: int = 0):
        return self.client.submit(run_task, task, self._stop_event, key=f"matgrasp-plan-{uuid.uuid4().hex}",
                                  pure=False, priority=priority)

    @staticmethod
    def as_completed(futures: Iterable) -> Iterator:
        return _distributed().as_completed(list(futures))

    def stop(self, futures: Iterable) -> None:
        """Tell running tasks (they kill their children), cancel the rest, and give the
        running ones a moment to see the event before the staging folder goes (the cluster's
        workers outlive the batch)."""
        try:
            _distributed().Event(self._stop_event, client=self.client).set()
            self.client.cancel(list(futures))
            time.sleep(_STOP_GRACE)
        except Exception:  # noqa: BLE001 - best effort; the cluster may already be gone
            pass


@contextlib.contextmanager
def dask_pool(scheduler: Optional[str] = None, client=None, connect_timeout: float = 30.0) -> Iterator[DaskPool]:
    """A DaskPool on ``client`` (used as is, not closed here) or on a new Client connected to
    ``scheduler`` (``tcp://HOST:PORT``; closed on exit)."""
    if client is not None:
        yield DaskPool(client)
        return
    distributed = _distributed()
    try:
        c = distributed.Client(scheduler, timeout=connect_timeout)
    except (OSError, TimeoutError) as e:
        raise ValueError(f"scheduler: cannot connect to {scheduler!r} within {connect_timeout:g} s ({e})") from None
    try:
        yield DaskPool(c)
    finally:
        c.close(timeout=10)
