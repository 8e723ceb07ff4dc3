"""Dask preload for the batch's LocalCluster workers (https://docs.dask.org/en/stable/how-to/customize-initialization.html).

Ctrl-C in a terminal sends SIGINT to every process of the job. The driver stops the batch and
closes the cluster, which ends its workers in order; a worker that also reacted to the signal
would die on its own and print a traceback, so workers ignore it."""

import signal
import threading


def dask_setup(worker) -> None:
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
