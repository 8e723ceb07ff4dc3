"""Loading, validating and sampling triangle meshes."""

from __future__ import annotations

import os
from typing import Any, Optional, Union

import numpy as np

from matgrasp import _core, arguments
from matgrasp._core import MeshError, MeshReport, TriangleMesh

#: Length units a mesh file may be in, as factors to metres.
UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}

MeshLike = Union[str, os.PathLike, TriangleMesh, tuple, Any]


#: load_mesh's ``repair`` values.
REPAIRS = {"auto": _core.MeshRepair.auto, "off": _core.MeshRepair.off, "fill_holes": _core.MeshRepair.fill_holes,
           "alpha_wrap": _core.MeshRepair.alpha_wrap}


def _options(units, target_size, merge_tolerance, allow_open, fix_orientation, repair="auto") -> _core.MeshOptions:
    o = _core.MeshOptions()
    if repair not in REPAIRS:
        raise MeshError(f"repair must be one of {sorted(REPAIRS)}, got {repair!r}")
    o.repair = REPAIRS[repair]
    if units is None:
        o.scale = 1.0
    elif isinstance(units, str) and units in UNITS:
        o.scale = UNITS[units]
    else:
        try:
            scale = float(units)
        except (TypeError, ValueError):
            raise MeshError(f"units must be one of {sorted(UNITS)} or a number, got {units!r}") from None
        if not np.isfinite(scale) or scale <= 0:
            raise MeshError(f"units as a scale factor must be positive and finite, got {units!r}")
        o.scale = scale
    if target_size is not None:
        if not np.isfinite(target_size) or target_size <= 0:
            raise MeshError(f"target_size must be a positive length in metres, got {target_size!r}")
        o.target_size = float(target_size)
    o.merge_tolerance = float(merge_tolerance)
    o.allow_open = bool(allow_open)
    o.fix_orientation = bool(fix_orientation)
    return o


def _arrays(vertices, faces, what: str):
    v = np.asarray(vertices)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or not np.issubdtype(v.dtype, np.number):
        raise MeshError(f"{what}: vertices must be a numeric (V, 3) array, got shape {v.shape} dtype {v.dtype}")
    if f.ndim != 2 or f.shape[1] != 3:
        raise MeshError(f"{what}: faces must be a (F, 3) integer array, got shape {f.shape}")
    if f.size and not np.issubdtype(f.dtype, np.integer):
        if not np.all(np.equal(np.mod(f, 1), 0)):
            raise MeshError(f"{what}: faces must hold integer vertex indices, got dtype {f.dtype}")
    return np.ascontiguousarray(v, dtype=np.float64), np.ascontiguousarray(f, dtype=np.int64)


def load_mesh(
    source: MeshLike,
    units: Optional[Union[str, float]] = None,
    *,
    target_size: Optional[float] = None,
    allow_open: bool = False,
    fix_orientation: bool = True,
    merge_tolerance: float = 1e-9,
    repair: str = "auto",
) -> TriangleMesh:
    """Load, repair and validate a triangle mesh.

    source: a file path (OBJ, STL, PLY, OFF, glTF/GLB, COLLADA, ... through assimp), a
        ``(vertices, faces)`` pair of arrays with shapes (V, 3) and (F, 3), or any object with
        ``vertices`` and ``faces`` attributes (a trimesh.Trimesh, a TriangleMesh).
    units: what the coordinates are in: "m" (default), "cm", "mm", or a scale factor to metres.
        Never guessed.
    target_size: if given, rescale so the largest bounding-box extent is this many metres.
    allow_open: keep a mesh that is not a solid (boundary or non-manifold edges) as it is,
        unrepaired (the medial axis needs a solid; at your risk).
    fix_orientation: orient faces consistently and outward (many scans face inward).
    repair: what to do with a surface that is still no clean solid after the steps below
        (scans: holes, non-manifold edges, overlapping parts): "auto" fills the holes of an
        open manifold (CGAL hole filling) and alpha wraps what that does not close (CGAL
        alpha wrapping); "fill_holes" only fills; "alpha_wrap" wraps every mesh; "off"
        refuses it.

    Duplicate vertices are merged, degenerate faces dropped and vertices pinched by a weld
    (closed meshes exported as STL) split again. The result's ``report`` is a MeshReport
    with what loading found and repaired (``repair_reason``, ``repair_method``,
    ``repair_distance``: how far the repaired surface lies from the loaded one, m);
    ``source`` names where it came from.
    Raises MeshError (a ValueError) naming the source and the problem, also for a surface that
    cannot be made a solid (a flat sheet, a single triangle).
    """
    o = _options(units, target_size, merge_tolerance, allow_open, fix_orientation, repair)
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        return _core._load_mesh_file(path, o)
    else:
        if isinstance(source, tuple) and len(source) == 2:
            vertices, faces = source
            what = "mesh arrays"
        elif hasattr(source, "vertices") and hasattr(source, "faces"):
            vertices, faces = source.vertices, source.faces
            what = type(source).__name__
        else:
            raise MeshError(
                "load_mesh: source must be a path, a (vertices, faces) pair or an object with "
                f"vertices and faces attributes, got {type(source).__name__}")
        v, f = _arrays(vertices, faces, what)
        return _core._make_mesh(v, f, o, what)


def validate_mesh(mesh: MeshLike) -> MeshReport:
    """Validation report of a mesh as it is (closed, manifold, oriented, outward, components,
    bounding box, volume, area); nothing is repaired. Accepts the same sources as load_mesh
    for arrays and mesh-like objects."""
    if isinstance(mesh, TriangleMesh):
        return _core._validate_mesh(mesh)
    if isinstance(mesh, (str, os.PathLike)):
        return _core._validate_mesh(load_mesh(mesh, allow_open=True, fix_orientation=False, repair="off"))
    if isinstance(mesh, tuple) and len(mesh) == 2:
        vertices, faces = mesh
    elif hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        vertices, faces = mesh.vertices, mesh.faces
    else:
        raise MeshError(f"validate_mesh: expected a mesh, got {type(mesh).__name__}")
    v, f = _arrays(vertices, faces, "mesh arrays")
    if f.size and (f.min() < 0 or f.max() >= len(v)):
        raise MeshError(f"mesh arrays: face indices must lie in 0..{len(v) - 1}")
    t = TriangleMesh()
    t.vertices = v
    t.faces = f.astype(np.int32)
    return _core._validate_mesh(t)


def as_mesh(mesh: MeshLike, **kwargs) -> TriangleMesh:
    """A TriangleMesh as is, or loaded from any source load_mesh accepts."""
    if isinstance(mesh, _core.PreparedObject):
        return mesh.mesh
    return mesh if isinstance(mesh, TriangleMesh) else load_mesh(mesh, **kwargs)


def prepare(mesh: MeshLike, **kwargs) -> _core.PreparedObject:
    """The object prepared once for the medial axis and the grasp trials (a closed mesh's
    inside / closest-point queries, collision BVH, volume centroid). Pass the result to
    ``medial_axis``, ``try_grasps`` and ``plan_grasps`` to build these only once."""
    if isinstance(mesh, _core.PreparedObject):
        return mesh
    return _core.PreparedObject(as_mesh(mesh, **kwargs))


_SAMPLING = _core.SamplingOptions()


def sample_surface(mesh: MeshLike, count: int, seed: int = _SAMPLING.seed, *, smooth: bool = _SAMPLING.smooth,
                   crease_angle: float = _SAMPLING.crease_angle) -> _core.SurfaceSamples:
    """Area-uniform random points on the surface with outward normals and face ids:
    ``.points`` (N, 3), ``.normals`` (N, 3), ``.face_ids`` (N,). Same seed, same samples.

    smooth: lift the points onto the Phong patches of the triangles (the smooth surface the
        mesh tessellates), with interpolated normals; edges sharper than crease_angle
        (radians) stay sharp."""
    count = arguments.positive_count("sample_surface", "count", count, 1, _core.MAX_SAMPLES)
    o = arguments.checked(arguments.fill(_core.SamplingOptions(), "sample_surface", seed=seed, smooth=smooth,
                                         crease_angle=crease_angle))
    return _core._sample_surface(as_mesh(mesh), count, o)


def points_inside(mesh: MeshLike, points) -> np.ndarray:
    """(N,) bool: which of the (N, 3) points lie strictly inside the closed mesh."""
    return _core._points_inside(as_mesh(mesh), arguments.points(points))


def closest_points(mesh: MeshLike, points):
    """For (N, 3) points: distances (N,), closest surface points (N, 3), face ids (N,)."""
    return _core._closest_points(as_mesh(mesh), arguments.points(points))
