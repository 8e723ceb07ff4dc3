"""What the two reachability maps (``reachability``, ``reachability_folded``) share: sparse
cell records merged by key while they are built, and their .npz files."""

from __future__ import annotations

import os
from typing import Any, Dict, Sequence, Tuple

import numpy as np

from matgrasp.fileio import atomic_write


def reduce_by_key(keys: np.ndarray, columns: Sequence[Tuple[np.ndarray, np.ufunc]]):
    """Sorted unique ``keys`` and, per (values, ufunc) column, the values of each key reduced
    with that ufunc (np.add: counts; np.bitwise_or: masks)."""
    order = np.argsort(keys, kind="stable")
    keys = keys[order]
    starts = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]]) if len(keys) else np.zeros(0, np.int64)
    return (keys[starts], *(ufunc.reduceat(values[order], starts) if len(keys) else values[:0]
                            for values, ufunc in columns))


def save_map(path, fmt: str, fields: Dict[str, Any]) -> str:
    """Write ``fields`` (and the format tag) to an .npz atomically: a temporary file beside
    it, then a rename."""
    path = os.fspath(path)
    if not path.endswith(".npz"):
        raise ValueError(f"path: use a .npz path, got {path!r}")
    with atomic_write(path) as f:
        np.savez_compressed(f, format=fmt, **fields)
    return path


def load_map(path, fmt: str) -> Dict[str, np.ndarray]:
    """The arrays of an .npz written by save_map with format ``fmt`` (ValueError otherwise)."""
    with np.load(os.fspath(path), allow_pickle=False) as z:
        if "format" not in z or str(z["format"]) != fmt:
            raise ValueError(f"path: {os.fspath(path)!r} is not a {fmt} file")
        return {k: z[k].copy() for k in z.files if k != "format"}
