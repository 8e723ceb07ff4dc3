"""Atomic file writing: every file matgrasp writes appears whole or not at all."""

from __future__ import annotations

import contextlib
import os
import tempfile


@contextlib.contextmanager
def atomic_write(path, mode: str = "wb"):
    """Yields a file object open on a temporary file beside ``path``; when the block ends
    without an error the file is flushed, synced, given the usual permissions (0666 less the
    umask: mkstemp makes 0600) and renamed over ``path``; on an error (or Ctrl-C) it is removed
    and ``path`` is left as it was. Raises OSError naming ``path`` when its folder is missing
    or not writable."""
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise OSError(f"{path}: the folder {directory} does not exist")
    suffix = os.path.splitext(path)[1]  # np.savez appends .npz to names without it
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=suffix, dir=directory)
    try:
        with os.fdopen(fd, mode) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
