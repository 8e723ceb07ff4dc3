"""Objects for the simulator: any mesh the planner accepts, colliding through a convex
decomposition, looking like the mesh (one colour), weighing volume x density.

MuJoCo collides a mesh geom through its convex hull (MuJoCo docs, "Mesh" / collision), which
closes a mug with an invisible lid; a set of convex parts (V-HACD, Mamou et al.; CoACD, Wei et
al., SIGGRAPH 2022) keeps cavities and handles. A decomposition takes seconds to minutes, so it
is computed once and cached by the mesh's content hash (``matgrasp.mesh_hash``): first the
decompositions shipped in data/decompositions (the bundled objects), then the user cache
($MATGRASP_CACHE, else $XDG_CACHE_HOME/matgrasp, else ~/.cache/matgrasp).
"""

from __future__ import annotations

import dataclasses
import os
import struct
import tempfile
import time
from pathlib import Path
from typing import Dict, List, Optional, Protocol, Tuple, Union

import numpy as np

import matgrasp
from matgrasp.resources import data_dir, user_cache_dir

#: Decomposition methods and their parameters; the tag is part of the cache file name.
METHODS: Dict[str, Dict[str, Union[int, float]]] = {
    "vhacd": dict(maxConvexHulls=32, resolution=100000),
    "coacd": dict(threshold=0.08, max_convex_hull=64, seed=0),
}
#: Parts smaller than this (m^3, one cubic millimetre) are slivers V-HACD leaves on flat faces;
#: MuJoCo rejects flat meshes and they carry no contact the neighbours do not.
MIN_PART_VOLUME = 1e-9


@dataclasses.dataclass
class Decomposition:
    """Convex parts of one mesh: ``parts`` is a list of (n_i, 3) vertex arrays (metres, object
    frame); ``method`` "vhacd" or "coacd"; ``source`` where it came from ("shipped", "cache",
    "computed") and ``seconds`` the time it took to get."""

    parts: List[np.ndarray]
    method: str
    mesh_hash: str
    source: str
    seconds: float

    def __len__(self) -> int:
        return len(self.parts)


def shipped_dir() -> Path:
    """The decompositions shipped with matgrasp (bundled objects)."""
    return data_dir() / "decompositions"


def cache_dir() -> Path:
    """The user cache folder for decompositions (created on first write)."""
    return user_cache_dir("decompositions")


def _hull_volume(points: np.ndarray) -> float:
    from scipy.spatial import ConvexHull, QhullError
    try:
        return float(ConvexHull(points).volume)
    except (QhullError, ValueError):
        return 0.0


def _compute(vertices, faces, method: str) -> List[np.ndarray]:
    if method == "vhacd":
        try:
            import vhacdx
        except ImportError:
            raise ImportError("convex decomposition with method='vhacd' needs vhacdx: "
                              "pip install 'matgrasp[sim]'") from None
        parts = vhacdx.compute_vhacd(vertices, faces.astype(np.uint32), **METHODS["vhacd"])
        return [np.asarray(p[0], dtype=float) for p in parts]
    try:
        import coacd
    except ImportError:
        raise ImportError("convex decomposition with method='coacd' needs coacd: pip install coacd") from None
    coacd.set_log_level("error")
    parts = coacd.run_coacd(coacd.Mesh(vertices, faces), **METHODS["coacd"])
    return [np.asarray(p[0], dtype=float) for p in parts]


def _has_coacd() -> bool:
    import importlib.util
    return importlib.util.find_spec("coacd") is not None


def _load(path: Path) -> List[np.ndarray]:
    with np.load(path) as z:
        return [z[k] for k in sorted(z.files, key=lambda k: int(k.split("_")[1]))]


def save_parts(path: Path, parts: List[np.ndarray]) -> None:
    """Write parts atomically (temporary file, then rename), float32: 0.1 um at 1 m."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".decomp-", suffix=".npz", dir=path.parent)
    os.close(fd)
    try:
        # allow_pickle=False: float arrays never pickle; naming it keeps mypy from matching the
        # parts against it (bool)
        np.savez_compressed(tmp, allow_pickle=False,
                            **{f"part_{i}": p.astype(np.float32) for i, p in enumerate(parts)})
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def convex_decomposition(mesh, method: str = "auto", use_cache: bool = True) -> Decomposition:
    """Convex parts of ``mesh`` (a TriangleMesh, a path or (V, F), metres).

    ``method``: "auto" takes a shipped decomposition of any method, else a cached one, else
    computes with CoACD when installed (it keeps a mug's cavity empty where V-HACD fills 70-80 %
    of it; see docs/simulation.md), else with V-HACD; "vhacd" or "coacd" ask for that method (shipped, cached or
    computed). ``use_cache=False`` always computes and writes nothing.
    """
    if method not in ("auto", *METHODS):
        raise ValueError(f"convex_decomposition: method must be 'auto', 'vhacd' or 'coacd', got {method!r}")
    if not hasattr(mesh, "vertices"):
        mesh = matgrasp.load_mesh(mesh)
    key = matgrasp.mesh_hash(mesh)
    t0 = time.perf_counter()
    tags = list(METHODS) if method == "auto" else [method]
    if use_cache:
        for tag in tags:
            shipped = sorted(shipped_dir().glob(f"*-{key}-{tag}.npz"))
            if shipped:
                return Decomposition(_load(shipped[0]), tag, key, "shipped", time.perf_counter() - t0)
        for tag in tags:
            cached = cache_dir() / f"{key}-{tag}.npz"
            if cached.is_file():
                return Decomposition(_load(cached), tag, key, "cache", time.perf_counter() - t0)
    tag = method if method != "auto" else ("coacd" if _has_coacd() else "vhacd")
    v = np.ascontiguousarray(mesh.vertices, dtype=float)
    f = np.ascontiguousarray(mesh.faces, dtype=np.int32)
    parts = [p for p in _compute(v, f, tag) if len(p) >= 4 and _hull_volume(p) >= MIN_PART_VOLUME]
    if not parts:
        raise ValueError(f"convex_decomposition: {tag} found no convex part of volume >= "
                         f"{MIN_PART_VOLUME} m^3 (is the mesh in metres?)")
    if use_cache:
        save_parts(cache_dir() / f"{key}-{tag}.npz", parts)
    return Decomposition(parts, tag, key, "computed", time.perf_counter() - t0)


def mesh_volume(mesh) -> float:
    """Enclosed volume (m^3) of a closed, outward mesh (divergence theorem)."""
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def binary_stl(vertices, faces) -> bytes:
    """A binary STL of the triangles (MuJoCo reads meshes from an assets dict as files)."""
    v = np.asarray(vertices, dtype=np.float32)
    f = np.asarray(faces)
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    rec = np.zeros(len(f), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["n"] = n
    rec["v"] = tri
    return b"\0" * 80 + struct.pack("<I", len(f)) + rec.tobytes()


class MeshArrays(Protocol):
    """A mesh as its arrays: a TriangleMesh, or anything else with these two (a trimesh.Trimesh)."""

    @property
    def vertices(self) -> np.ndarray: ...  # (V, 3), metres

    @property
    def faces(self) -> np.ndarray: ...     # (F, 3) vertex indices


@dataclasses.dataclass
class SimObject:
    """An object ready for an MJCF scene: the mesh, its convex parts, mass and colour."""

    name: str
    mesh: MeshArrays
    decomposition: Decomposition
    density: float
    rgba: Tuple[float, float, float, float]
    friction: float
    # A plate fixed under the object (the paper's cardboard the moon and star were wired to):
    # (pose (4, 4) of the plate's centre in the object frame, full sizes (3,)), or None.
    base: Optional[Tuple[np.ndarray, np.ndarray]] = None

    @property
    def volume(self) -> float:
        return mesh_volume(self.mesh)

    @property
    def mass(self) -> float:
        """The object's mass (kg), without a base plate."""
        return self.volume * self.density

    def mjcf(self, body_name: str = "object", pos=(0, 0, 0), quat=(1, 0, 0, 0)) -> Tuple[str, str, Dict[str, bytes]]:
        """(asset XML, body XML, assets dict): a free body whose visual mesh (no contact) has
        the density, and whose convex parts collide without mass."""
        from matgrasp.sim.urdf_mjcf import fmt
        visual = f"{body_name}_visual.stl"
        assets = {visual: binary_stl(self.mesh.vertices, self.mesh.faces)}
        asset_xml = [f'<mesh name="{body_name}_visual" file="{visual}" inertia="exact"/>']
        geoms = [f'<geom name="{body_name}_visual" type="mesh" mesh="{body_name}_visual" '
                 f'contype="0" conaffinity="0" group="1" density="{self.density:.9g}" rgba="{fmt(self.rgba)}"/>']
        for i, p in enumerate(self.decomposition.parts):
            asset_xml.append(f'<mesh name="{body_name}_part{i}" vertex="{fmt(p)}"/>')
            geoms.append(f'<geom name="{body_name}_part{i}" type="mesh" mesh="{body_name}_part{i}" '
                         f'class="object_collision" density="0" friction="{self.friction:.9g} 0.005 0.0001"/>')
        if self.base is not None:
            from matgrasp.sim.urdf_mjcf import matrix_quat
            T, size = self.base
            geoms.append(f'<geom name="{body_name}_base" type="box" size="{fmt(np.asarray(size) / 2)}" '
                         f'pos="{fmt(T[:3, 3])}" quat="{fmt(matrix_quat(T[:3, :3]))}" class="object_collision" '
                         f'group="1" density="{BASE_DENSITY:.9g}" rgba="{fmt(BASE_RGBA)}" '
                         f'friction="{self.friction:.9g} 0.005 0.0001"/>')
        body = (f'<body name="{body_name}" pos="{fmt(pos)}" quat="{fmt(quat)}">'
                f'<freejoint name="{body_name}_free"/>' + "".join(geoms) + "</body>")
        return "\n".join(asset_xml), body, assets


#: A base plate is cardboard: ~700 kg/m^3, brown (clear of the yellow objects and the red marker).
BASE_DENSITY = 700.0
BASE_RGBA = (0.55, 0.42, 0.3, 1.0)


def sim_object(mesh, name: Optional[str] = None, density: float = 200.0, rgba=(0.85, 0.2, 0.15, 1.0),
               friction: float = 1.0, decomposition: str = "auto", base=None) -> SimObject:
    """A simulator object from a mesh (TriangleMesh, path or (V, F), metres).

    ``density`` kg/m^3 (default 200: the paper's objects are light, hollow household items; a
    0.6 l bottle weighs 0.12 kg); ``friction`` the sliding coefficient against the fingers;
    ``decomposition`` as ``convex_decomposition``'s method; ``base`` (pose (4, 4) in the
    object frame, sizes (3,)) a cardboard plate fixed under the object (see
    matgrasp.execution.placement).
    """
    if not (np.isfinite(density) and density > 0):
        raise ValueError(f"sim_object: density must be > 0 kg/m^3, got {density!r}")
    if not (np.isfinite(friction) and friction > 0):
        raise ValueError(f"sim_object: friction must be > 0, got {friction!r}")
    rgba = tuple(float(x) for x in rgba)
    if len(rgba) != 4:
        raise ValueError(f"sim_object: rgba must have 4 values, got {rgba!r}")
    if name is None:
        name = Path(mesh).stem if isinstance(mesh, (str, os.PathLike)) else "object"
    if not hasattr(mesh, "vertices"):
        mesh = matgrasp.load_mesh(mesh)
    if base is not None:
        T, size = np.asarray(base[0], dtype=float), np.asarray(base[1], dtype=float)
        if T.shape != (4, 4) or size.shape != (3,) or not (np.all(np.isfinite(T)) and np.all(size > 0)):
            raise ValueError("sim_object: base must be (pose (4, 4), three positive sizes)")
        base = (T, size)
    return SimObject(name, mesh, convex_decomposition(mesh, method=decomposition), float(density), rgba,
                     float(friction), base)


__all__ = ["METHODS", "Decomposition", "convex_decomposition", "cache_dir", "shipped_dir", "mesh_volume",
           "binary_stl", "SimObject", "sim_object", "save_parts"]
