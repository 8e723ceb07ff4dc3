"""The medial axis transform: inscribed spheres with touching points and object angles."""

from __future__ import annotations

import numpy as np

from matgrasp import _core
from matgrasp.mesh import MeshLike, as_mesh

#: The only route offered; see the README for why the shrinking ball is not.
METHODS = ("voronoi_poles",)


def medial_axis(
    mesh: MeshLike,
    samples: int = 20000,
    seed: int = 0,
    method: str = "voronoi_poles",
    *,
    smooth: bool = False,
    crease_angle: float = np.deg2rad(30.0),
    touch_tolerance: float = 0.02,
    protrusion_tolerance: float = 1e-3,
    tangency_tolerance: float = np.deg2rad(15.0),
    thin_radius: float = 4.0,
    check_all: bool = False,
    pole_candidates: int = 3,
    exact_fallback: bool = True,
    threads: int = 0,
) -> _core.MedialAxis:
    """Medial spheres of a closed mesh from ``samples`` area-uniform surface samples.

    Returns a MedialAxis with ``.centers`` (N, 3) metres, ``.radii`` (N,) metres,
    ``.object_angles`` (N,) radians (largest angle between two touching points, paper
    Sec. II-D), the touching samples of each sphere (``touching_points(i)``,
    ``touching_offsets``/``touching_indices``), the ``samples`` themselves and ``stats``.

    smooth, crease_angle: sample the smooth surface the mesh tessellates (Phong patches) so
        facets do not grow medial sheets of their own; edges sharper than crease_angle stay.
    touch_tolerance: a sample within r (1 + tau) of a centre touches it.
    protrusion_tolerance: balls poking out of the mesh by more than this fraction of the
        bounding-box diagonal are dropped (Delaunay slivers near sharp edges).
    tangency_tolerance, check_all: which poles get the exact protrusion check (radians).
    pole_candidates: a sample whose farthest pole is rejected falls back to its next farthest
        circumcentre, up to this many (1 = the plain inner pole).
    exact_fallback: samples left without a pole get the largest ball tangent to the exact
        mesh there (sharp edges, thin walls).
    threads: worker threads (0 = all cores); the result does not depend on it.
    Same mesh, samples and seed give the same spheres, bit for bit.
    """
    if method not in METHODS:
        raise ValueError(f"medial_axis: method must be one of {METHODS}, got {method!r}")
    if not 8 <= int(samples) <= 20_000_000:
        raise ValueError(f"medial_axis: samples must be in 8..20,000,000 (about 0.5 GB per million), got {samples}")
    if int(seed) < 0:
        raise ValueError(f"medial_axis: seed must be >= 0, got {seed}")
    o = _core.MedialAxisOptions()
    o.samples = int(samples)
    o.seed = int(seed)
    o.smooth = bool(smooth)
    o.crease_angle = float(crease_angle)
    o.touch_tolerance = float(touch_tolerance)
    o.protrusion_tolerance = float(protrusion_tolerance)
    o.tangency_tolerance = float(tangency_tolerance)
    o.thin_radius = float(thin_radius)
    o.check_all = bool(check_all)
    o.pole_candidates = int(pole_candidates)
    o.exact_fallback = bool(exact_fallback)
    o.threads = int(threads)
    return _core._medial_axis(as_mesh(mesh), o)


def touching_points(ma: _core.MedialAxis, i: int) -> np.ndarray:
    """(k, 3) surface samples touching sphere i."""
    off = ma.touching_offsets
    idx = ma.touching_indices[off[i]:off[i + 1]]
    return ma.samples.points[idx]


_core.MedialAxis.touching_points = touching_points
