"""Planning parameters of a batch: validation, the sweep grid over r_N, k, mu, and their hash.

The hash names the output file (``<object>.<params-hash>.npz``), so it covers exactly what
changes a plan's result: the hand, r_N, k, mu, the seed, the sample count and the seed cap.
The thread count does not change results (bit for bit, tested), so it is left out.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import numbers
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence

from matgrasp.planning.planner import _P  # the defaults, from the C++ options structs

#: Parameters a sweep grid may vary, in the order the grid is expanded.
GRID_PARAMETERS = ("r_n", "k", "mu")
_ALIASES = {"r_n": "r_n", "rn": "r_n", "r_N": "r_n", "k": "k", "mu": "mu"}


def _positive_finite(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be positive and finite, got {value!r}")
    return v


def _check_value(name: str, value, label: str = "") -> float:
    """One value of r_n, k or mu, as float (so 0 and 0.0 hash alike); label prefixes errors."""
    if label:
        try:
            return _check_value(name, value)
        except ValueError as e:
            raise ValueError(f"{label}: {e}") from None
    if name == "k":
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"k must be a number, got {value!r}") from None
        if not 0.0 <= v <= 1.0:  # spheres with r >= k r_max: k beyond 1 keeps nothing
            raise ValueError(f"k must lie in [0, 1], got {value!r}")
        return v
    return _positive_finite(name, value)


def _positive_int(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value <= 0:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def hand_spec(hand) -> Dict[str, str]:
    """How the hand enters the parameters: a bundled name as is; a URDF path as its absolute
    path plus a hash of its bytes, so an edited URDF gives new outputs."""
    if not isinstance(hand, (str, os.PathLike)):
        raise ValueError(f"hand must be a bundled hand name or a URDF path, got {type(hand).__name__}")
    hand = os.fspath(hand)
    if os.path.isfile(hand):
        with open(hand, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()[:16]
        return {"hand": os.path.abspath(hand), "hand_sha256": digest}
    from matgrasp import bundled_hands
    names = sorted(bundled_hands())
    if hand not in names:
        raise ValueError(f"hand must be one of {names} or an existing URDF file, got {hand!r}")
    return {"hand": hand}


def base_parameters(*, hand="armar3_right", r_n=_P.candidates.symmetry.r_n,
                    k=_P.candidates.symmetry.filter.k, mu=_P.trial.quality.mu, seed=0,
                    samples=_P.medial_axis.samples, max_seeds: Optional[int] = _P.candidates.max_seeds) -> dict:
    """The validated planning parameters shared by every object of a batch."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    p: Dict[str, Any] = dict(hand_spec(hand))
    p.update(r_n=_check_value("r_n", r_n), k=_check_value("k", k), mu=_check_value("mu", mu),
             seed=int(seed), samples=_positive_int("samples", samples),
             max_seeds=None if max_seeds in (None, 0) else _positive_int("max_seeds", max_seeds))
    return p


def parse_grid(specs: Iterable[str]) -> Dict[str, List[float]]:
    """Parse ``["r_n=0.005,0.01", "mu=0.3,0.5"]`` (the ``--grid`` option) into a grid."""
    grid: Dict[str, List[str]] = {}
    for spec in specs:
        if not isinstance(spec, str) or "=" not in spec:
            raise ValueError(f"grid: expected NAME=V1,V2,... with NAME one of {list(GRID_PARAMETERS)}, got {spec!r}")
        name, _, values = spec.partition("=")
        key = _ALIASES.get(name.strip())
        if key is None:
            raise ValueError(f"grid: unknown parameter {name.strip()!r} (use one of {list(GRID_PARAMETERS)})")
        if key in grid:
            raise ValueError(f"grid: {key} given twice")
        items = [v.strip() for v in values.split(",") if v.strip()]
        if not items:
            raise ValueError(f"grid: no values for {key} in {spec!r}")
        grid[key] = items
    return check_grid(grid)


def check_grid(grid: Optional[Mapping[str, Sequence[Any]]]) -> Dict[str, List[float]]:
    """Validate a grid {name: values}; values of each name must be distinct."""
    if grid is None:
        return {}
    if not isinstance(grid, dict):
        raise ValueError(f"grid must be a dict {{name: [values]}}, got {type(grid).__name__}")
    out: Dict[str, List[float]] = {}
    for name, values in grid.items():
        key = _ALIASES.get(name)
        if key is None:
            raise ValueError(f"grid: unknown parameter {name!r} (use one of {list(GRID_PARAMETERS)})")
        if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
            raise ValueError(f"grid: values of {key} must be a list, got {values!r}")
        checked = [_check_value(key, v, label="grid") for v in values]
        if not checked:
            raise ValueError(f"grid: no values for {key}")
        if len(set(checked)) != len(checked):
            raise ValueError(f"grid: repeated values for {key}: {list(values)}")
        out[key] = checked
    return out


def expand_grid(base: dict, grid: Optional[Mapping[str, Sequence[Any]]] = None) -> List[dict]:
    """Every setting of the sweep: the base parameters with each combination of grid values,
    r_n slowest, mu fastest (a fixed, documented order)."""
    checked = check_grid(grid)
    names = [n for n in GRID_PARAMETERS if n in checked]
    settings = []
    for combo in itertools.product(*(checked[n] for n in names)):
        p = dict(base)
        p.update(zip(names, combo))
        settings.append(p)
    return settings


def parameters_hash(parameters: dict) -> str:
    """12 hex characters of SHA-256 over the canonical JSON of the parameters."""
    text = json.dumps(parameters, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:12]
