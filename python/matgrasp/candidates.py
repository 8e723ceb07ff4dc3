"""Sphere filtering, local symmetry (PCA over r_N neighbourhoods) and candidate grasps."""

from __future__ import annotations

from typing import Optional

import numpy as np

from matgrasp import _core

#: Names of the symmetry class codes.
CLASS_NAMES = np.array(["filtered", "too_few", "axis", "plane_rim", "plane_inside"])


def _positive(name, value):
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a positive number, got {value!r}")
    return v


def _symmetry_options(r_n, k, min_object_angle, max_diameter, axis_threshold, plane_threshold,
                      min_neighbours, threads) -> _core.LocalSymmetryOptions:
    o = _core.LocalSymmetryOptions()
    f = _core.SphereFilterOptions()
    if not 0 <= float(k) <= 1:
        raise ValueError(f"k (r >= k r_max) must lie in [0, 1], got {k!r}")
    f.min_radius_ratio = float(k)
    f.min_object_angle = float(min_object_angle)
    f.max_diameter = 0.0 if max_diameter is None else _positive("max_diameter", max_diameter)
    o.filter = f
    o.r_n = _positive("r_n", r_n)
    if not 0 <= axis_threshold <= plane_threshold:
        raise ValueError("need 0 <= axis_threshold <= plane_threshold, got "
                         f"{axis_threshold!r}, {plane_threshold!r}")
    o.axis_threshold = float(axis_threshold)
    o.plane_threshold = float(plane_threshold)
    if int(min_neighbours) < 2:
        raise ValueError(f"min_neighbours must be >= 2, got {min_neighbours!r}")
    o.min_neighbours = int(min_neighbours)
    o.threads = int(threads)
    return o


def local_symmetry(
    medial_axis: _core.MedialAxis,
    r_n: float = 0.01,
    k: float = 0.0,
    min_object_angle: float = np.deg2rad(120.0),
    max_diameter: Optional[float] = None,
    *,
    axis_threshold: float = 0.01,
    plane_threshold: float = 0.4,
    min_neighbours: int = 3,
    threads: int = 0,
) -> _core.LocalSymmetry:
    """Local symmetry of every medial sphere (paper Sec. II-D).

    Spheres pass the filters when alpha_o >= min_object_angle (radians), r >= k r_max and
    2 r <= max_diameter (metres, None = off). For each passing sphere, the passing spheres
    with centres within r_n metres form its neighbourhood; a PCA of their centres gives
    e1, e2, e3 (N, 3), rho = lambda2 / lambda1 (N,) and a class: axis (rho <= axis_threshold),
    plane_rim (<= plane_threshold), plane_inside, too_few, or filtered. ``.classes`` names
    them (N,) as strings; ``.class_codes`` holds the int8 codes.
    """
    if not isinstance(medial_axis, _core.MedialAxis):
        raise TypeError(f"medial_axis must be a MedialAxis, got {type(medial_axis).__name__}")
    o = _symmetry_options(r_n, k, min_object_angle, max_diameter, axis_threshold, plane_threshold,
                          min_neighbours, threads)
    return _core._local_symmetry(medial_axis, o)


def candidate_grasps(
    medial_axis: _core.MedialAxis,
    r_n: float = 0.01,
    k: float = 0.0,
    min_object_angle: float = np.deg2rad(120.0),
    max_diameter: Optional[float] = None,
    *,
    axis_threshold: float = 0.01,
    plane_threshold: float = 0.4,
    min_neighbours: int = 3,
    axis_directions: int = 4,
    flipped: bool = True,
    spread: Optional[float] = None,
    max_seeds: Optional[int] = None,
    seed: int = 0,
    symmetry: Optional[_core.LocalSymmetry] = None,
    threads: int = 0,
) -> _core.Candidates:
    """Candidate grasps from the medial axis (paper Sec. II-D, original defaults).

    Axis spheres give ``axis_directions`` approach directions on the circle around e1, with
    the hand orientation along e1; plane-rim spheres give one approach along +-e2 pointing
    from outside the rim toward the neighbourhood's centre of gravity, orientation along e1;
    spheres inside a plane give none. ``flipped`` adds each candidate with the orientation
    negated. ``spread`` (metres) keeps at most one seed sphere per cube of that size and
    ``max_seeds`` caps their number (spatially even, seeded): for real objects with tens of
    thousands of spheres.

    Returns Candidates: ``.targets`` (M, 3) metres, ``.approaches`` (M, 3) unit vectors from
    the hand toward the object, ``.orientations`` (M, 3) unit vectors (the hand's +y axis,
    index toward pinky), ``.classes`` (M,) "axis" or "plane_rim", ``.sphere_index`` (M,),
    ``.rho`` (M,). Pass ``symmetry`` (from local_symmetry) to reuse an analysis.
    """
    if not isinstance(medial_axis, _core.MedialAxis):
        raise TypeError(f"medial_axis must be a MedialAxis, got {type(medial_axis).__name__}")
    o = _core.CandidateOptions()
    o.symmetry = _symmetry_options(r_n, k, min_object_angle, max_diameter, axis_threshold,
                                   plane_threshold, min_neighbours, threads)
    if not 1 <= int(axis_directions) <= 360:
        raise ValueError(f"axis_directions must be in 1..360, got {axis_directions!r}")
    o.axis_directions = int(axis_directions)
    o.flipped = bool(flipped)
    o.spread = 0.0 if spread is None else _positive("spread", spread)
    if max_seeds is not None and int(max_seeds) < 1:
        raise ValueError(f"max_seeds must be >= 1, got {max_seeds!r}")
    o.max_seeds = 0 if max_seeds is None else int(max_seeds)
    o.seed = int(seed)
    if symmetry is None:
        symmetry = _core._local_symmetry(medial_axis, o.symmetry)
    elif len(symmetry) != len(medial_axis):
        raise ValueError("symmetry was computed for another medial axis")
    return _core._candidate_grasps(medial_axis, symmetry, o)


def _class_names(self) -> np.ndarray:
    return CLASS_NAMES[np.asarray(self.class_codes, dtype=np.int64)]


_core.LocalSymmetry.classes = property(_class_names, doc="(N,) class names")
_core.Candidates.classes = property(_class_names, doc="(M,) class names: axis or plane_rim")
