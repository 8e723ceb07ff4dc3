"""Run calls in a separate child interpreter, so that a hang, a crash or a runaway allocation
in the C++ engine costs that call only, never the worker that waits for it.

The C++ stages cannot be interrupted from Python (they release the GIL and run to the end),
so a per-object timeout has to end a process. One child per waiting thread serves call after
call (a fork per object cost 40-50 ms on this VM: copy-on-write faults and lazy start-up paid
again each time) and is replaced after a timeout or a crash. The child ignores SIGINT (its
waiting parent decides), and dies with the thread that started it (Linux PR_SET_PDEATHSIG),
so a worker that is closed or killed leaves no orphan behind.

Protocol: length-prefixed pickles; requests on the child's stdin, answers on a copy of its
original stdout (its stdout proper is pointed at stderr, so that prints cannot corrupt it).
"""

from __future__ import annotations

import atexit
import dataclasses
import os
import pickle
import select
import signal
import struct
import subprocess
import sys
import threading
import time
from typing import IO, Any, Callable, Collection, Optional

_HEADER = struct.Struct("<Q")
_START_LIMIT = 120.0  # seconds for a child to import matgrasp, even on a loaded machine


class BatchStopped(KeyboardInterrupt):
    """run_isolated's ``should_stop`` said stop: the batch was interrupted (a KeyboardInterrupt,
    so that code which stops on Ctrl-C stops on it too)."""


@dataclasses.dataclass
class Outcome:
    """What became of an isolated call. kind: "ok" (value holds the return value), "error"
    (the call raised: error_type, message, traceback), "timeout", or "crashed" (the child died
    without an answer: message says how)."""
    kind: str
    value: Any = None
    error_type: str = ""
    message: str = ""
    traceback: str = ""


def _describe(status: int) -> str:
    if status < 0:
        try:
            name = signal.Signals(-status).name
        except ValueError:
            name = f"signal {-status}"
        return f"the process died of {name}"
    return f"the process exited with status {status} without a result"


class _Child:
    """One child interpreter running matgrasp.batch.isolation_child."""

    def __init__(self, memory_limit: Optional[int]):
        self.memory_limit = memory_limit
        self.calls = 0
        self.thread = threading.get_ident()  # it dies with this thread (PR_SET_PDEATHSIG)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "matgrasp.batch.isolation_child", str(os.getpid()), str(memory_limit or 0)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
        # Both exist: Popen was asked for a pipe on each.
        assert self.proc.stdin is not None and self.proc.stdout is not None
        self._requests: IO[bytes] = self.proc.stdin
        self._answers: IO[bytes] = self.proc.stdout
        with _children_lock:
            _children.add(self)
        try:
            self._send(("path", list(sys.path)))
            answer = self._receive(time.monotonic() + _START_LIMIT, None, 0.0)
        except BaseException:
            self.kill()
            raise
        if answer != ("ready",):
            status = self.kill()
            raise RuntimeError(f"the planning child interpreter did not start ({_describe(status)}); "
                               f"see its messages above")

    def _send(self, message) -> None:
        data = pickle.dumps(message)
        self._requests.write(_HEADER.pack(len(data)) + data)
        self._requests.flush()

    def kill(self) -> int:
        if self.proc.poll() is None:
            self.proc.kill()
        return self._reaped()

    def close(self) -> int:
        """Ask the child to end (EOF on its requests); kill it if it has not after 2 s."""
        try:
            self._requests.close()
            self.proc.wait(2.0)
        except (OSError, subprocess.TimeoutExpired):
            self.proc.kill()
        return self._reaped()

    def _reaped(self) -> int:
        status = self.proc.wait()
        for f in (self._requests, self._answers):
            try:
                f.close()
            except OSError:
                pass
        with _children_lock:
            _children.discard(self)
        return status

    def call(self, fn, args, deadline, should_stop, poll):
        """The child's answer (a tuple), or "timeout", or ("died", status)."""
        self.calls += 1
        try:
            self._send(("call", fn, args))
        except (BrokenPipeError, OSError):
            return ("died", self.kill())
        return self._receive(deadline, should_stop, poll)

    def _receive(self, deadline, should_stop, poll):
        fd = self._answers.fileno()
        buf = bytearray()
        need = _HEADER.size
        while True:
            wait = poll if should_stop is not None else None
            if deadline is not None:
                left = deadline - time.monotonic()
                if left <= 0:
                    return "timeout"
                wait = left if wait is None else min(wait, left)
            ready, _, _ = select.select([fd], [], [], wait)
            if ready:
                chunk = os.read(fd, need - len(buf))  # never past this message
                if not chunk:
                    return ("died", self.kill())
                buf += chunk
                if len(buf) >= _HEADER.size and need == _HEADER.size:
                    need = _HEADER.size + _HEADER.unpack_from(buf)[0]
                if len(buf) >= need > _HEADER.size:
                    return pickle.loads(bytes(buf[_HEADER.size:need]))
            elif should_stop is not None and should_stop():
                raise BatchStopped("stopped by the batch")


_local = threading.local()
_children_lock = threading.Lock()
_children: set = set()


def close_children(threads: Optional[Collection[int]] = None) -> None:
    """End the children of these threads (idents; None: every child) in order (EOF on its
    requests, then SIGKILL after 2 s) and reap each, so that its resource use is accounted to
    this process and nothing is left behind. A thread whose child was closed starts a new one
    on its next call."""
    with _children_lock:
        children = [c for c in _children if threads is None or c.thread in threads]
    for child in children:
        child.close()


atexit.register(close_children)


#: A child is replaced after this many calls, so that allocator fragmentation cannot build up
#: over a long database (a fresh child costs about 0.3 s to start).
MAX_CALLS_PER_CHILD = 200


def _child_for(memory_limit):
    child = getattr(_local, "child", None)
    if child is not None and (child.memory_limit != memory_limit or child.proc.poll() is not None
                              or child.calls >= MAX_CALLS_PER_CHILD):
        child.close()
        child = None
    if child is None:
        child = _local.child = _Child(memory_limit)
    return child


def shutdown() -> None:
    """End this thread's child interpreter, if any."""
    child = getattr(_local, "child", None)
    if child is not None:
        child.kill()
        _local.child = None



def run_isolated(fn: Callable, args: tuple = (), *, timeout: Optional[float] = None,
                 memory_limit: Optional[int] = None,
                 should_stop: Optional[Callable[[], bool]] = None, poll: float = 0.5) -> Outcome:
    """Call ``fn(*args)`` in this thread's child interpreter and wait for the result.

    fn and args are pickled (fn by reference: it must be importable with this process's
    sys.path). timeout: seconds before the child is killed (Outcome "timeout"); memory_limit:
    bytes of address space of the child (an allocation beyond it fails as MemoryError in the
    call); should_stop: polled every ``poll`` seconds while waiting; when it returns True the
    child is killed and BatchStopped (a KeyboardInterrupt) is raised. An interrupt or error in the waiting
    parent kills the child too (it is mid-call); the next call starts a fresh one.
    """
    if timeout is not None and not timeout > 0:
        raise ValueError(f"timeout must be positive seconds or None, got {timeout!r}")
    if memory_limit is not None and not memory_limit > 0:
        raise ValueError(f"memory_limit must be positive bytes or None, got {memory_limit!r}")
    child = _child_for(memory_limit)
    deadline = None if timeout is None else time.monotonic() + timeout
    try:
        answer = child.call(fn, args, deadline, should_stop, poll)
    except BaseException:
        shutdown()
        raise
    if answer == "timeout":
        shutdown()
        return Outcome("timeout", message=f"no result after {timeout:g} s; stopped")
    if answer[0] == "died":
        _local.child = None
        return Outcome("crashed", message=_describe(answer[1]))
    if answer[0] == "ok":
        return Outcome("ok", answer[1])
    _, error_type, message, tb = answer
    return Outcome("error", None, error_type, message, tb)
