"""The medial axis transform: inscribed spheres with touching points and object angles."""

from __future__ import annotations

from matgrasp import _core, arguments
from matgrasp.planning.mesh import MeshLike, prepare

#: The only route offered; see the README for why the shrinking ball is not.
METHODS = ("voronoi_poles",)

_D = _core.MedialAxisOptions()  # the defaults, from the C++ options struct


def medial_axis_options(samples: int = _D.samples, seed: int = _D.sampling.seed, *,
                        smooth: bool = _D.sampling.smooth, crease_angle: float = _D.sampling.crease_angle,
                        touch_tolerance: float = _D.touch_tolerance,
                        protrusion_tolerance: float = _D.protrusion_tolerance,
                        tangency_tolerance: float = _D.tangency_tolerance, thin_radius: float = _D.thin_radius,
                        check_all: bool = _D.check_all, pole_candidates: int = _D.pole_candidates,
                        exact_fallback: bool = _D.exact_fallback, threads: int = _D.threads,
                        stage: str = "medial_axis") -> _core.MedialAxisOptions:
    """A checked MedialAxisOptions from keyword arguments (see ``medial_axis``)."""
    if isinstance(seed, int) and seed < 0:
        raise ValueError(f"{stage}: seed must be >= 0, got {seed}")
    o = arguments.fill(_core.MedialAxisOptions(), stage, samples=samples, **{
        "sampling.seed": seed, "sampling.smooth": smooth, "sampling.crease_angle": crease_angle},
        touch_tolerance=touch_tolerance, protrusion_tolerance=protrusion_tolerance,
        tangency_tolerance=tangency_tolerance, thin_radius=thin_radius, check_all=check_all,
        pole_candidates=pole_candidates, exact_fallback=exact_fallback, threads=threads)
    return arguments.checked(o)


def medial_axis(mesh: MeshLike, samples: int = _D.samples, seed: int = _D.sampling.seed,
                method: str = "voronoi_poles", **options) -> _core.MedialAxis:
    """Medial spheres of a closed mesh from ``samples`` area-uniform surface samples.

    mesh: a path, (V, F) arrays, a TriangleMesh or a PreparedObject (``matgrasp.prepare``,
    to reuse its queries for the grasp trials).

    Returns a MedialAxis with ``.centers`` (N, 3) metres, ``.radii`` (N,) metres,
    ``.object_angles`` (N,) radians (largest angle between two touching points, paper
    Sec. II-D), the touching samples of each sphere (``touching_points(i)``,
    ``touching_offsets``/``touching_indices``), the ``samples`` themselves and ``stats``.

    Keyword options (defaults from ``_core.MedialAxisOptions``):
    smooth, crease_angle: sample the smooth surface the mesh tessellates (Phong patches) so
        facets do not grow medial sheets of their own; edges sharper than crease_angle stay.
    touch_tolerance: a sample within r (1 + tau) of a centre touches it.
    protrusion_tolerance: balls poking out of the mesh by more than this fraction of the
        bounding-box diagonal are dropped (Delaunay slivers near sharp edges).
    tangency_tolerance, thin_radius, check_all: which poles get the exact protrusion check.
    pole_candidates: a sample whose farthest pole is rejected falls back to its next farthest
        circumcentre, up to this many (1 = the plain inner pole).
    exact_fallback: samples left without a pole get the largest ball tangent to the exact
        mesh there (sharp edges, thin walls).
    threads: worker threads (0 = all cores); the result does not depend on it.
    Same mesh, samples and seed give the same spheres, bit for bit.
    """
    if method not in METHODS:
        raise ValueError(f"medial_axis: method must be one of {METHODS}, got {method!r}")
    o = medial_axis_options(samples, seed, **options)
    return _core._medial_axis(prepare(mesh), o)
