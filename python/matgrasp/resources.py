"""Where the package's bundled data lives: hand URDFs and the project's own test objects."""

from __future__ import annotations

import pathlib

_PACKAGE = pathlib.Path(__file__).resolve().parent


def data_dir() -> pathlib.Path:
    """The installed package's data folder (hands/, objects/)."""
    return _PACKAGE / "data"


def bundled_objects() -> dict:
    """Name -> path of the project's own test objects (OBJ, metres), sorted by name."""
    folder = data_dir() / "objects"
    if not folder.is_dir():  # a source checkout without an install
        folder = _PACKAGE.parents[1] / "data" / "objects"
    return {p.stem: p for p in sorted(folder.glob("*.obj"))}
