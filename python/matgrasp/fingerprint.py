"""Content hashes that tie results to what they were computed from."""

from __future__ import annotations

import hashlib

import numpy as np


def mesh_hash(mesh) -> str:
    """Hex SHA-256 (first 16 characters) of a mesh's vertices (float64, metres, so the scale
    is part of it) and faces (int32): the same object at the same scale, the same hash."""
    v = np.ascontiguousarray(np.asarray(mesh.vertices), dtype="<f8")
    f = np.ascontiguousarray(np.asarray(mesh.faces), dtype="<i4")
    h = hashlib.sha256()
    h.update(np.array(v.shape, dtype="<i8").tobytes())
    h.update(v.tobytes())
    h.update(np.array(f.shape, dtype="<i8").tobytes())
    h.update(f.tobytes())
    return h.hexdigest()[:16]
