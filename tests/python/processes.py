"""Test helper: the live child processes of a process (Linux /proc), for tests that check
nothing is left running."""

import pathlib


def _cmdline(proc):
    try:
        return (proc / "cmdline").read_bytes()
    except OSError:
        return b""


def children(pid):
    """Pids of the live (not zombie) children of pid, Python's resource tracker excepted."""
    out = []
    for p in pathlib.Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                fields = (p / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z" and b"resource_tracker" not in _cmdline(p):
                out.append(int(p.name))  # Python's own resource tracker lives as long as we do
    return out
