"""Test helper: live processes (Linux /proc), for tests that check nothing is left running."""

import pathlib


def _cmdline(proc):
    try:
        return (proc / "cmdline").read_bytes()
    except OSError:
        return b""


def _live(match):
    """Pids of the live (not zombie) processes whose /proc/PID/stat fields (after the command
    name) satisfy match(fields, proc_dir)."""
    out = []
    for p in pathlib.Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                fields = (p / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if fields[0] != "Z" and match(fields, p):
                out.append(int(p.name))
    return out


def children(pid):
    """Pids of the live children of pid, Python's resource tracker excepted (it lives as long
    as we do)."""
    return _live(lambda f, p: int(f[1]) == pid and b"resource_tracker" not in _cmdline(p))


def group_members(pgid):
    """Pids of the live processes of the process group pgid."""
    return _live(lambda f, p: int(f[2]) == pgid)
