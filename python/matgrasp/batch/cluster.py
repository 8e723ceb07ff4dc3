"""The Dask client a batch runs on: a LocalCluster of worker processes by default, or an
existing Dask distributed cluster by scheduler address. One code path for both; Dask does the
scheduling (https://distributed.dask.org)."""

from __future__ import annotations

import contextlib
import logging
import os
import warnings
from typing import Iterator, Optional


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
        raise ImportError("matgrasp batch runs on Dask: pip install 'matgrasp[batch]' "
                          "(or pip install 'dask[distributed]' tqdm)") from None
    return distributed


#: Dask's housekeeping of a LocalCluster, slowed down: the event-loop watchdog ticks every 20 ms
#: and the system monitor samples every 0.5 s by default, which cost the driver about 3 % of
#: a core (0.6 s CPU per 20 s idle, measured; 0.13 s with these); a batch uses no dashboard
#: and its workers hold no data (the planning happens in their child interpreters).
_QUIET = {"distributed.admin.tick.interval": "1s", "distributed.admin.system-monitor.interval": "2s",
          "distributed.admin.system-monitor.gil.enabled": False,
          "distributed.worker.memory.monitor-interval": "1s"}


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


@contextlib.contextmanager
def dask_client(scheduler: Optional[str] = None, workers: Optional[int] = None, client=None,
                connect_timeout: float = 30.0) -> Iterator:
    """Yield a distributed.Client. ``client``: use it as is (not closed here); ``scheduler``:
    connect to that address (``tcp://HOST:PORT``); neither: start a LocalCluster of
    ``workers`` single-threaded worker processes on the loopback interface, closed on exit."""
    if client is not None:
        yield client
        return
    distributed = _distributed()
    if scheduler:
        try:
            c = distributed.Client(scheduler, timeout=connect_timeout)
        except (OSError, TimeoutError) as e:
            raise ValueError(f"scheduler: cannot connect to {scheduler!r} within {connect_timeout:g} s ({e})") from None
        try:
            yield c
        finally:
            c.close(timeout=10)
        return
    # Planning is single-threaded per object (parallel over objects), so one thread per
    # worker process; loopback only and no dashboard: nothing is served to the network.
    import dask
    with dask.config.set(_QUIET), warnings.catch_warnings():
        # Port 8787 taken (another cluster): Dask picks a free one and says so; not our concern.
        warnings.filterwarnings("ignore", message="Port .* is already in use")
        cluster = distributed.LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1,
                                           processes=True, host="127.0.0.1", dashboard_address=None,
                                           silence_logs=logging.ERROR, preload=["matgrasp.batch.worker_setup"])
    try:
        c = distributed.Client(cluster)
        try:
            yield c
        finally:
            c.close(timeout=10)
    finally:
        cluster.close(timeout=20)
