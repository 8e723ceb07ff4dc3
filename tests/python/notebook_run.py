"""Runs a notebook of notebooks/ the way a user's `jupyter execute notebooks/NAME.ipynb` does.

The same nbclient call as `jupyter execute` (nbclient.cli): the kernel starts in notebooks/,
with the environment of a plain install: no MATGRASP_SOURCE_ROOT, no MPLBACKEND (the kernel's
inline backend, as a user's), nothing of the checkout's tests/ or notebooks/ on PYTHONPATH;
only the folder holding the matgrasp under test, so that the kernel imports the same package
as this test process. Quick settings (MATGRASP_NOTEBOOK_QUICK=1), and the files the notebook
writes go to `out_dir` (MATGRASP_NOTEBOOK_OUT). Afterwards `git status --porcelain notebooks/`
must show nothing the run added: running a notebook leaves no files in the checkout.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "notebooks"


def _git_status():
    """`git status --porcelain notebooks/` lines (untracked files listed one by one), or None
    outside a git checkout."""
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        return None
    done = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all", "--", "notebooks/"],
                          cwd=ROOT, capture_output=True, text=True, timeout=60)
    return set(done.stdout.splitlines()) if done.returncode == 0 else None


def _plain_pythonpath() -> str:
    import matgrasp
    package_parent = pathlib.Path(matgrasp.__file__).resolve().parents[1]
    keep = [str(package_parent)]
    for entry in filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep)):
        p = pathlib.Path(entry).resolve()
        if p == NOTEBOOKS or (ROOT / "tests") in (p, *p.parents) or str(p) in keep:
            continue
        keep.append(str(p))
    return os.pathsep.join(keep)


def run_notebook(name: str, out_dir, monkeypatch, timeout: int = 600):
    """Executes notebooks/`name` (quick settings) and returns the executed notebook node.
    Raises nbclient's CellExecutionError on the first failing cell."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    monkeypatch.setenv("MATGRASP_NOTEBOOK_QUICK", "1")
    monkeypatch.setenv("MATGRASP_NOTEBOOK_OUT", str(out_dir))
    monkeypatch.delenv("MATGRASP_SOURCE_ROOT", raising=False)
    monkeypatch.delenv("MPLBACKEND", raising=False)
    monkeypatch.setenv("PYTHONPATH", _plain_pythonpath())
    before = _git_status()
    nb = nbformat.read(NOTEBOOKS / name, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=timeout, kernel_name="python3",
                                     resources={"metadata": {"path": str(NOTEBOOKS)}})
    client.execute()
    after = _git_status()
    if before is not None and after is not None:
        left = sorted(after - before)
        assert not left, f"running {name} left files in the checkout (git status): {left}"
    return nb
