"""Sphere filtering, local symmetry (PCA over r_N neighbourhoods) and candidate grasps."""

from __future__ import annotations

from typing import Optional

import numpy as np

from matgrasp import _core, arguments

_S = _core.LocalSymmetryOptions()  # defaults, from the C++ options structs
_C = _core.CandidateOptions()

#: Symmetry class names, in code order, from the bound C++ enum.
CLASS_NAMES = tuple(name for name, _ in sorted(_core.SymmetryClass.__members__.items(), key=lambda kv: int(kv[1])))


def symmetry_options(r_n: float = _S.r_n, k: float = _S.filter.k,
                     min_object_angle: float = _S.filter.min_object_angle, max_diameter: Optional[float] = None,
                     *, axis_threshold: float = _S.axis_threshold, plane_threshold: float = _S.plane_threshold,
                     point_spread: float = _S.point_spread,
                     min_neighbours: int = _S.min_neighbours, threads: int = _S.threads,
                     stage: str = "local_symmetry") -> _core.LocalSymmetryOptions:
    """A LocalSymmetryOptions from keyword arguments (checked when used)."""
    return arguments.fill(_core.LocalSymmetryOptions(), stage, r_n=r_n, **{
        "filter.k": k, "filter.min_object_angle": min_object_angle,
        "filter.max_diameter": max_diameter}, axis_threshold=axis_threshold,
        plane_threshold=plane_threshold, point_spread=point_spread, min_neighbours=min_neighbours, threads=threads)


def local_symmetry(medial_axis: _core.MedialAxis, r_n: float = _S.r_n, k: float = _S.filter.k,
                   min_object_angle: float = _S.filter.min_object_angle, max_diameter: Optional[float] = None,
                   **options) -> _core.LocalSymmetry:
    """Local symmetry of every medial sphere (paper Sec. II-D).

    Spheres pass the filters when alpha_o >= min_object_angle (radians), r >= k r_max and
    2 r <= max_diameter (metres, None = off). For each passing sphere, the passing spheres
    with centres within r_n metres form its neighbourhood; a PCA of their centres gives
    e1, e2, e3 (N, 3), rho = lambda2 / lambda1 (N,) and a class (``SymmetryClass``): axis
    (rho <= axis_threshold), plane_rim (<= plane_threshold), plane_inside, too_few, filtered;
    beyond the paper, point: a neighbourhood spreading less than point_spread r_n (default 0.05,
    0 = off), where the medial axis is a point and the object a ball (a ball, an apple), which
    the paper's classes give no candidate. ``.classes`` names them; ``.class_codes`` holds the
    codes; ``.r_n`` and ``.k`` record the parameters (``candidate_grasps`` refuses a symmetry
    computed with others). Options: axis_threshold, plane_threshold, point_spread,
    min_neighbours, threads.
    """
    if not isinstance(medial_axis, _core.MedialAxis):
        raise TypeError(f"medial_axis must be a MedialAxis, got {type(medial_axis).__name__}")
    o = arguments.checked(symmetry_options(r_n, k, min_object_angle, max_diameter, **options))
    return _core._local_symmetry(medial_axis, o)


def candidate_options(r_n: Optional[float] = None, k: Optional[float] = None,
                      min_object_angle: Optional[float] = None, max_diameter: Optional[float] = None, *,
                      axis_threshold: Optional[float] = None, plane_threshold: Optional[float] = None,
                      point_spread: Optional[float] = None,
                      min_neighbours: Optional[int] = None, axis_directions: int = _C.axis_directions,
                      flipped: bool = _C.flipped, plane_normal_approaches: bool = _C.plane_normal_approaches,
                      spread: Optional[float] = None, max_seeds: Optional[int] = None, seed: int = _C.seed,
                      top_down=None, top_down_rolls: int = _C.top_down_rolls,
                      top_down_tilt: float = _C.top_down_tilt,
                      threads: int = _S.threads, symmetry: Optional[_core.LocalSymmetry] = None,
                      stage: str = "candidate_grasps") -> _core.CandidateOptions:
    """A checked CandidateOptions. Symmetry parameters left None come from ``symmetry`` (when
    given) or the defaults; max_seeds / spread None mean off."""
    o = _core.CandidateOptions()
    if symmetry is not None:
        o.symmetry = symmetry.options
    arguments.fill(o, stage, **{
        "symmetry.r_n": r_n, "symmetry.filter.k": k,
        "symmetry.filter.min_object_angle": min_object_angle, "symmetry.filter.max_diameter": max_diameter,
        "symmetry.axis_threshold": axis_threshold, "symmetry.plane_threshold": plane_threshold,
        "symmetry.point_spread": point_spread,
        "symmetry.min_neighbours": min_neighbours, "symmetry.threads": threads},
        axis_directions=axis_directions, flipped=flipped, plane_normal_approaches=plane_normal_approaches, spread=spread, max_seeds=max_seeds, seed=seed)
    if max_seeds is not None and max_seeds < 1:
        raise ValueError(f"{stage}: max_seeds must be >= 1 (None = all seed spheres), got {max_seeds!r}")
    if top_down is not None:
        up = np.asarray(top_down, dtype=float)
        if up.shape != (3,) or not np.all(np.isfinite(up)) or np.linalg.norm(up) == 0:
            raise ValueError(f"{stage}: top_down must be a non-zero (3,) direction (the table's up) or None, got {top_down!r}")
        o.top_down = up / np.linalg.norm(up)
    arguments.fill(o, stage, top_down_rolls=top_down_rolls, top_down_tilt=top_down_tilt)
    return arguments.checked(o)


def candidate_grasps(medial_axis: _core.MedialAxis, r_n: Optional[float] = None, k: Optional[float] = None,
                     min_object_angle: Optional[float] = None, max_diameter: Optional[float] = None, *,
                     symmetry: Optional[_core.LocalSymmetry] = None, **options) -> _core.Candidates:
    """Candidate grasps from the medial axis (paper Sec. II-D, original defaults).

    Axis spheres give ``axis_directions`` approach directions on the circle around e1, with
    the hand orientation along e1; plane-rim spheres give one approach along +-e2 pointing
    from outside the rim toward the neighbourhood's centre of gravity, orientation along e1;
    spheres inside a plane give none. Point spheres (a ball; beyond the paper) give 48: one seed
    per cube of r_n, approached toward it from the 12 directions of an icosahedron's vertices,
    the hand at two rolls a quarter turn apart. ``plane_normal_approaches`` (off: the paper's rules) adds
    approaches along both normals of a rim sphere's plane (top grasps of flat objects on a
    table; with a ``support`` in the trial the one from below is dropped). ``top_down`` (the
    table's up direction in the object frame; None: off, the paper's rules) also approaches
    every seed straight down, the hand at ``top_down_rolls`` orientations over a half turn
    (reachable at any yaw of the object on the table), and with ``top_down_tilt`` (radians,
    0 = off) each of those also tilted by +- that angle about the hand's +y (a pinch of a
    thin object lying flat). ``flipped`` adds each candidate with the orientation
    negated. ``spread`` (metres) keeps at most one seed sphere per cube of that size and
    ``max_seeds`` caps their number (spatially even, seeded by ``seed``): the sphere filter
    keeps thousands of seeds on real objects, and each seed gives up to 8 candidates.

    r_n, k, min_object_angle, max_diameter (and axis_threshold, plane_threshold,
    min_neighbours): as in ``local_symmetry``; left None they are those of ``symmetry`` when
    given, else the defaults. A ``symmetry`` computed with other values is refused.

    Returns Candidates: ``.targets`` (M, 3) metres, ``.approaches`` (M, 3) unit vectors from
    the hand toward the object, ``.orientations`` (M, 3) unit vectors (the hand's +y axis,
    index toward pinky), ``.classes`` (M,) "axis", "plane_rim" or "point", ``.sphere_index`` (M,),
    ``.rho`` (M,).
    """
    if not isinstance(medial_axis, _core.MedialAxis):
        raise TypeError(f"medial_axis must be a MedialAxis, got {type(medial_axis).__name__}")
    o = candidate_options(r_n, k, min_object_angle, max_diameter, symmetry=symmetry, **options)
    if symmetry is None:
        symmetry = _core._local_symmetry(medial_axis, o.symmetry)
    return _core._candidate_grasps(medial_axis, symmetry, o)
