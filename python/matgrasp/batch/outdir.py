"""The output folder of a batch: one batch at a time (an advisory lock), and no leftovers of
interrupted writes (the ``.partial/`` staging folder is emptied while the lock is held)."""

from __future__ import annotations

import contextlib
import os
import shutil
from typing import Iterator

from matgrasp.batch.task import PARTIAL_DIR

LOCK_FILE = ".matgrasp-batch.lock"


def clear_partial(out_dir: str) -> None:
    shutil.rmtree(os.path.join(out_dir, PARTIAL_DIR), ignore_errors=True)


@contextlib.contextmanager
def locked_output_dir(out_dir: str) -> Iterator[str]:
    """Create out_dir, take its lock (ValueError naming out_dir when another batch holds it)
    and clear stale staging files; on exit clear them again and release the lock."""
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        raise ValueError(f"out_dir: cannot create {out_dir!r}: {e.strerror}") from None
    if not os.access(out_dir, os.W_OK):
        raise ValueError(f"out_dir: {out_dir!r} is not writable")
    fd = os.open(os.path.join(out_dir, LOCK_FILE), os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            import fcntl
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except ImportError:  # no fcntl (Windows): no lock
            pass
        except BlockingIOError:
            raise ValueError(f"out_dir: {out_dir!r} is in use by another matgrasp batch") from None
        clear_partial(out_dir)
        try:
            yield out_dir
        finally:
            clear_partial(out_dir)
    finally:
        os.close(fd)  # releases the lock
