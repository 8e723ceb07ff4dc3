"""Where the package's bundled data lives: hand and robot URDFs and the project's own objects;
and where what it computes once per machine is cached.

An installed wheel carries them in ``matgrasp/data/``; a source checkout (``PYTHONPATH=python``
during development) finds them in the repository's ``data/`` folder.
"""

from __future__ import annotations

import os
import pathlib

_PACKAGE = pathlib.Path(__file__).resolve().parent


def data_dir() -> pathlib.Path:
    """The data folder (hands/, robots/, objects/)."""
    installed = _PACKAGE / "data"
    return installed if installed.is_dir() else _PACKAGE.parents[1] / "data"


def bundled_objects() -> dict:
    """Name -> path of the project's own test objects (OBJ, metres), sorted by name."""
    return {p.stem: p for p in sorted((data_dir() / "objects").glob("*.obj"))}


def user_cache_dir(kind: str) -> pathlib.Path:
    """The user cache folder for ``kind`` (decompositions, perception, reachability):
    $MATGRASP_CACHE/kind, else $XDG_CACHE_HOME/matgrasp/kind, else ~/.cache/matgrasp/kind.
    Not created here: writers create it on first write."""
    base = os.environ.get("MATGRASP_CACHE")
    if base:
        return pathlib.Path(base) / kind
    xdg = os.environ.get("XDG_CACHE_HOME")
    return pathlib.Path(xdg if xdg else pathlib.Path.home() / ".cache") / "matgrasp" / kind
