"""
matgrasp C++ core: meshes, medial axis, grasp candidates, trials and the planner
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CandidateOptions', 'Candidates', 'CollisionShape', 'ContourModel', 'EpsilonMethod', 'GraspStatus', 'GraspTrialOptions', 'GraspTrials', 'HandJoint', 'HandLink', 'HandModel', 'JointType', 'LocalSymmetry', 'LocalSymmetryOptions', 'MAX_SAMPLES', 'MedialAxis', 'MedialAxisOptions', 'MedialAxisStats', 'MeshError', 'MeshOptions', 'MeshRepair', 'MeshReport', 'Plan', 'PlanTimings', 'PlannerOptions', 'PreparedObject', 'QualityOptions', 'QualityResult', 'SamplingOptions', 'ShapeType', 'SphereFilterOptions', 'SphereGrid', 'SurfaceSamples', 'SymmetryClass', 'TriangleMesh']
class MeshError(ValueError):
    pass
class MeshReport:
    """
    Validation report of a triangle mesh.
    """
    def __repr__(self) -> str:
        ...
    @property
    def area(self) -> float:
        """
        surface area, m^2
        """
    @property
    def bbox_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) metres
        """
    @property
    def bbox_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) metres
        """
    @property
    def boundary_edges(self) -> int:
        ...
    @property
    def closed(self) -> bool:
        ...
    @property
    def components(self) -> int:
        ...
    @property
    def diagonal(self) -> float:
        """
        bounding-box diagonal, metres
        """
    @property
    def extent(self) -> float:
        """
        largest bounding-box extent, metres
        """
    @property
    def filled_holes(self) -> int:
        ...
    @property
    def flipped_faces(self) -> int:
        ...
    @property
    def manifold(self) -> bool:
        ...
    @property
    def merged_vertices(self) -> int:
        ...
    @property
    def misoriented_edges(self) -> int:
        ...
    @property
    def non_manifold_edges(self) -> int:
        ...
    @property
    def num_faces(self) -> int:
        ...
    @property
    def num_vertices(self) -> int:
        ...
    @property
    def oriented(self) -> bool:
        ...
    @property
    def outward(self) -> bool:
        ...
    @property
    def removed_degenerate_faces(self) -> int:
        ...
    @property
    def repair_distance(self) -> float:
        """
        how far the repaired surface strays from the loaded one (one-sided Hausdorff), metres
        """
    @property
    def repair_method(self) -> str:
        """
        '' (none), 'hole_filling', 'alpha_wrap' or 'hole_filling+alpha_wrap' (a patch crossed the surface)
        """
    @property
    def repair_reason(self) -> str:
        """
        what made the surface no solid ('' when nothing needed repair)
        """
    @property
    def split_vertices(self) -> int:
        """
        vertex copies made to undo pinches of a weld (closed meshes exported as STL)
        """
    @property
    def volume(self) -> float:
        """
        signed volume, m^3
        """
    @property
    def wrap_alpha(self) -> float:
        """
        alpha of the alpha wrap, metres (0: not wrapped)
        """
    @property
    def wrap_offset(self) -> float:
        """
        offset of the alpha wrap, metres
        """
class TriangleMesh:
    """
    A triangle mesh in metres, faces counter-clockwise from outside.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def faces(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 3]"]:
        """
        (F, 3) int32 vertex indices
        """
    @faces.setter
    def faces(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 3]"]) -> None:
        ...
    @property
    def report(self) -> MeshReport | None:
        """
        MeshReport of what loading found and repaired; None for a mesh built field by field
        """
    @property
    def source(self) -> str:
        """
        the file (or what the arrays were), for messages
        """
    @source.setter
    def source(self, arg0: str) -> None:
        ...
    @property
    def vertices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (V, 3) float64 vertex positions, metres
        """
    @vertices.setter
    def vertices(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> None:
        ...
class MeshRepair:
    """
    What load_mesh does with a surface that is not a closed solid.
    
    Members:
    
      off
    
      auto
    
      fill_holes
    
      alpha_wrap
    """
    __members__: typing.ClassVar[dict[str, MeshRepair]]
    alpha_wrap: typing.ClassVar[MeshRepair]
    auto: typing.ClassVar[MeshRepair]
    fill_holes: typing.ClassVar[MeshRepair]
    off: typing.ClassVar[MeshRepair]
    @typing.overload
    def __eq__(self, other: MeshRepair) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: MeshRepair) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class MeshOptions:
    def __init__(self) -> None:
        ...
    @property
    def allow_open(self) -> bool:
        """
        accept meshes with boundary edges
        """
    @allow_open.setter
    def allow_open(self, arg0: bool) -> None:
        ...
    @property
    def fix_orientation(self) -> bool:
        """
        orient faces consistently and outward
        """
    @fix_orientation.setter
    def fix_orientation(self, arg0: bool) -> None:
        ...
    @property
    def merge_tolerance(self) -> float:
        """
        vertex merge distance / bbox diagonal
        """
    @merge_tolerance.setter
    def merge_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def repair(self) -> MeshRepair:
        """
        what to do with a surface that is not a solid
        """
    @repair.setter
    def repair(self, arg0: MeshRepair) -> None:
        ...
    @property
    def scale(self) -> float:
        """
        multiplies every coordinate (0.001 for millimetres)
        """
    @scale.setter
    def scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_size(self) -> float:
        """
        if > 0, largest extent after scaling, metres
        """
    @target_size.setter
    def target_size(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wrap_alpha(self) -> float:
        """
        alpha wrapping's alpha / bbox diagonal
        """
    @wrap_alpha.setter
    def wrap_alpha(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wrap_offset(self) -> float:
        """
        alpha wrapping's offset / bbox diagonal
        """
    @wrap_offset.setter
    def wrap_offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SurfaceSamples:
    """
    Points on a mesh surface with their outward normals.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def face_ids(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        (N,) int32 face of each sample
        """
    @property
    def normals(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) float64 unit outward normals
        """
    @property
    def points(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) float64, metres
        """
class SamplingOptions:
    def __init__(self) -> None:
        ...
    @property
    def crease_angle(self) -> float:
        """
        radians; sharper edges stay sharp
        """
    @crease_angle.setter
    def crease_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phong_alpha(self) -> float:
        ...
    @phong_alpha.setter
    def phong_alpha(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def smooth(self) -> bool:
        """
        sample the Phong surface the mesh tessellates
        """
    @smooth.setter
    def smooth(self, arg0: bool) -> None:
        ...
class PreparedObject:
    """
    A closed mesh prepared once for the medial axis and the grasp trials: inside and closest-point queries, collision BVH (built on first use), volume centroid.
    """
    def __init__(self, mesh: TriangleMesh) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def centroid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) volume centroid, metres
        """
    @property
    def diagonal(self) -> float:
        """
        bounding-box diagonal, metres
        """
    @property
    def max_radius(self) -> float:
        """
        largest centroid-to-vertex distance, metres
        """
    @property
    def mesh(self) -> TriangleMesh:
        ...
    @property
    def report(self) -> MeshReport:
        ...
class SphereGrid:
    """
    Uniform 3D grid over points for radius queries.
    """
    def __init__(self, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], cell_size: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        points: (N, 3) float64 metres; cell_size: metres, about the typical query radius
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def nearest(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], max_radius: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        index of the nearest point within max_radius, or -1
        """
    def within(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], radius: typing.SupportsFloat | typing.SupportsIndex) -> list[int]:
        """
        sorted indices of points within radius of point
        """
    @property
    def cell_size(self) -> float:
        ...
    @property
    def occupied_cells(self) -> int:
        ...
class MedialAxisOptions:
    check_all: bool
    exact_fallback: bool
    def __init__(self) -> None:
        ...
    @property
    def pole_candidates(self) -> int:
        ...
    @pole_candidates.setter
    def pole_candidates(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def protrusion_tolerance(self) -> float:
        ...
    @protrusion_tolerance.setter
    def protrusion_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def samples(self) -> int:
        """
        surface samples, 8 .. MAX_SAMPLES
        """
    @samples.setter
    def samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def sampling(self) -> SamplingOptions:
        """
        SamplingOptions: seed, smooth, crease_angle
        """
    @sampling.setter
    def sampling(self, arg0: SamplingOptions) -> None:
        ...
    @property
    def tangency_tolerance(self) -> float:
        """
        radians
        """
    @tangency_tolerance.setter
    def tangency_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thin_radius(self) -> float:
        """
        sample spacings
        """
    @thin_radius.setter
    def thin_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        ...
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def touch_tolerance(self) -> float:
        ...
    @touch_tolerance.setter
    def touch_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MedialAxisStats:
    def __repr__(self) -> str:
        ...
    @property
    def exact_fallbacks(self) -> int:
        ...
    @property
    def poles(self) -> int:
        ...
    @property
    def protrusion_checked(self) -> int:
        ...
    @property
    def rejected_outside(self) -> int:
        ...
    @property
    def rejected_protruding(self) -> int:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def seconds_delaunay(self) -> float:
        ...
    @property
    def seconds_filter(self) -> float:
        ...
    @property
    def seconds_poles(self) -> float:
        ...
    @property
    def seconds_sampling(self) -> float:
        ...
class MedialAxis:
    """
    Medial spheres of a solid (paper Sec. II-D).
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def touching_points(self, i: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (k, 3) surface samples touching sphere i, metres
        """
    @property
    def centers(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) float64 sphere centres, metres
        """
    @property
    def diagonal(self) -> float:
        """
        bounding-box diagonal of the mesh, metres
        """
    @property
    def object_angles(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) float64 object angles, radians
        """
    @property
    def radii(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) float64 radii, metres
        """
    @property
    def samples(self) -> SurfaceSamples:
        ...
    @property
    def stats(self) -> MedialAxisStats:
        ...
    @property
    def touching_indices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        int32 indices into samples
        """
    @property
    def touching_offsets(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        (N + 1,) int32; sphere i touches samples touching_indices[off[i]:off[i+1]]
        """
class SymmetryClass:
    """
    Class of a medial sphere's neighbourhood (paper Sec. II-D).
    
    Members:
    
      filtered : did not pass the sphere filters
    
      too_few : fewer than min_neighbours filtered spheres within r_N
    
      axis : rho_N <= axis_threshold: a local symmetry axis
    
      plane_rim : between the thresholds: the rim of a symmetry plane
    
      plane_inside : rho_N > plane_threshold: inside a plane, no candidate
    
      point : the neighbourhood spreads less than point_spread r_N: the medial axis is a point, the object a ball there; approached from every side (beyond the paper)
    """
    __members__: typing.ClassVar[dict[str, SymmetryClass]]
    axis: typing.ClassVar[SymmetryClass]
    filtered: typing.ClassVar[SymmetryClass]
    plane_inside: typing.ClassVar[SymmetryClass]
    plane_rim: typing.ClassVar[SymmetryClass]
    point: typing.ClassVar[SymmetryClass]
    too_few: typing.ClassVar[SymmetryClass]
    @typing.overload
    def __eq__(self, other: SymmetryClass) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SymmetryClass) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SphereFilterOptions:
    def __init__(self) -> None:
        ...
    @property
    def k(self) -> float:
        """
        k in r >= k r_max
        """
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_diameter(self) -> float:
        """
        metres, 0 = off
        """
    @max_diameter.setter
    def max_diameter(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_object_angle(self) -> float:
        """
        radians
        """
    @min_object_angle.setter
    def min_object_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LocalSymmetryOptions:
    filter: SphereFilterOptions
    def __init__(self) -> None:
        ...
    @property
    def axis_threshold(self) -> float:
        ...
    @axis_threshold.setter
    def axis_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_neighbours(self) -> int:
        ...
    @min_neighbours.setter
    def min_neighbours(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def plane_threshold(self) -> float:
        ...
    @plane_threshold.setter
    def plane_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def point_spread(self) -> float:
        """
        a neighbourhood spreading less than this fraction of r_N is a point (a ball); 0 = off
        """
    @point_spread.setter
    def point_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_n(self) -> float:
        """
        neighbourhood radius, metres
        """
    @r_n.setter
    def r_n(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        ...
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class LocalSymmetry:
    """
    Per-sphere local symmetry of a medial axis.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def centroids(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) neighbourhood centres of gravity, metres
        """
    @property
    def class_codes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int8], "[m, 1]"]:
        """
        (N,) int8 SymmetryClass values
        """
    @property
    def classes(self) -> typing.Any:
        """
        (N,) class names (SymmetryClass)
        """
    @property
    def e1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) first principal direction
        """
    @property
    def e2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) second principal direction
        """
    @property
    def e3(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) third principal direction
        """
    @property
    def k(self) -> float:
        ...
    @property
    def neighbours(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        (N,) filtered spheres within r_N
        """
    @property
    def options(self) -> LocalSymmetryOptions:
        """
        the LocalSymmetryOptions it was computed with
        """
    @property
    def passed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        (N,) bool: passed the sphere filters
        """
    @property
    def r_max(self) -> float:
        """
        largest sphere radius, metres
        """
    @property
    def r_n(self) -> float:
        """
        metres
        """
    @property
    def rho(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) lambda2 / lambda1, NaN where not computed
        """
class JointType:
    """
    Members:
    
      fixed
    
      revolute
    
      continuous
    
      prismatic
    """
    __members__: typing.ClassVar[dict[str, JointType]]
    continuous: typing.ClassVar[JointType]
    fixed: typing.ClassVar[JointType]
    prismatic: typing.ClassVar[JointType]
    revolute: typing.ClassVar[JointType]
    @typing.overload
    def __eq__(self, other: JointType) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: JointType) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ShapeType:
    """
    Members:
    
      box
    
      cylinder
    
      sphere
    
      mesh
    """
    __members__: typing.ClassVar[dict[str, ShapeType]]
    box: typing.ClassVar[ShapeType]
    cylinder: typing.ClassVar[ShapeType]
    mesh: typing.ClassVar[ShapeType]
    sphere: typing.ClassVar[ShapeType]
    @typing.overload
    def __eq__(self, other: ShapeType) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ShapeType) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class HandLink:
    """
    A link (frame) of a hand model.
    """
    def __repr__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def parent_joint(self) -> int:
        """
        index into joints, -1 for the root
        """
class HandJoint:
    """
    A joint of a hand model; q = multiplier * dofs[dof] + offset.
    """
    def __repr__(self) -> str:
        ...
    @property
    def axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) unit axis in the child link frame
        """
    @property
    def child_link(self) -> int:
        ...
    @property
    def dof(self) -> int:
        """
        the DoF driving this joint, -1 if fixed
        """
    @property
    def lower(self) -> float:
        """
        limit as in the URDF (m or rad)
        """
    @property
    def mimic(self) -> bool:
        ...
    @property
    def multiplier(self) -> float:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def offset(self) -> float:
        ...
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4) child link frame in the parent link frame at q = 0, metres
        """
    @property
    def parent_link(self) -> int:
        ...
    @property
    def type(self) -> JointType:
        ...
    @property
    def upper(self) -> float:
        """
        limit as in the URDF (m or rad)
        """
class CollisionShape:
    """
    A collision shape of one link. size: box (x, y, z) full edge lengths; cylinder (radius, length, 0) along local z; sphere (radius, 0, 0); mesh: its bounding box's edge lengths (the hull need not be centred on its frame); metres.
    """
    @property
    def faces(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 3]"]:
        """
        mesh: (F, 3) hull triangles, counter-clockwise seen from outside; (0, 3) otherwise
        """
    @property
    def link(self) -> int:
        """
        index into links
        """
    @property
    def local(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4) shape frame in its link frame
        """
    @property
    def mesh_file(self) -> str:
        """
        mesh: the resolved file; '' otherwise
        """
    @property
    def mesh_scale(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        mesh: (3,) the URDF's per-axis scale
        """
    @property
    def size(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def type(self) -> ShapeType:
        ...
    @property
    def vertices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        mesh: (V, 3) convex hull vertices in the shape frame, scaled, metres; (0, 3) otherwise
        """
class HandModel:
    """
    An immutable hand: kinematic tree, actuated DoFs (mimic joints follow them), primitive collision shapes and named frames, all in the hand base frame (+z toward the fingertips, -x palm side, +y index to pinky). Metres and radians. dofs arguments are (num_dofs,) float64; omitted, they mean the open preshape. Safe to share across threads.
    """
    def __repr__(self) -> str:
        ...
    def clamp(self, dofs: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dofs clamped into the limits
        """
    def close_direction(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (num_dofs,) +1 where closing moves toward the upper limit, else 0
        """
    def closed_preshape(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (num_dofs,) the upper limits
        """
    def frame_pose(self, name: str, dofs: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4) pose of a named link (frame)
        """
    def has_frame(self, name: str) -> bool:
        ...
    def joint_index(self, name: str) -> int:
        """
        -1 if absent
        """
    def joint_positions(self, dofs: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (num_joints,) joint values (0 for fixed joints)
        """
    def link_index(self, name: str) -> int:
        """
        -1 if absent
        """
    def link_poses(self, dofs: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        (L, 4, 4) pose of every link in the hand base frame
        """
    def open_preshape(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (num_dofs,) the open hand: per DoF the value inside the limits nearest to 0
        """
    def shape_poses(self, dofs: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        (S, 4, 4) pose of every collision shape in the hand base frame
        """
    @property
    def collision_shapes(self) -> list[CollisionShape]:
        ...
    @property
    def dof_names(self) -> list[str]:
        """
        actuated joints, in URDF order
        """
    @property
    def gcp_link(self) -> int:
        ...
    @property
    def joints(self) -> list[HandJoint]:
        """
        joints; joint i moves link i + 1
        """
    @property
    def link_names(self) -> list[str]:
        ...
    @property
    def links(self) -> list[HandLink]:
        ...
    @property
    def lower_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (num_dofs,) lower DoF limits, narrowed so coupled joints stay in theirs
        """
    @property
    def name(self) -> str:
        """
        the URDF's robot name
        """
    @property
    def num_dofs(self) -> int:
        ...
    @property
    def num_links(self) -> int:
        ...
    @property
    def source(self) -> str:
        """
        the URDF file it was loaded from
        """
    @property
    def tcp_link(self) -> int:
        """
        -1 if the hand has no tcp frame
        """
    @property
    def upper_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (num_dofs,) upper DoF limits
        """
class _SerialChain:
    """
    A chain of revolute joints for the native IK (matgrasp.robot.ik.solve_ik builds one from KinematicChain.serial_path; serial_ik.hpp)
    """
    def __init__(self, placements: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], axes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q_index: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], tip: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"], lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def fk(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]]:
        """
        (pose (4, 4), Jacobian (6, dofs): linear rows first, world axes at the frame)
        """
    def solve(self, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"], q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], position_tolerance: typing.SupportsFloat | typing.SupportsIndex, orientation_tolerance: typing.SupportsFloat | typing.SupportsIndex, timeout: typing.SupportsFloat | typing.SupportsIndex, max_restarts: typing.SupportsInt | typing.SupportsIndex, iterations_per_start: typing.SupportsInt | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex, error_damping: typing.SupportsFloat | typing.SupportsIndex, clock: str, next_starts: collections.abc.Callable[[], typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]], in_collision: collections.abc.Callable[[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]], bool] | None = None) -> tuple[bool, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], float, float, int, int, float, str]:
        """
        (success, q, position_error, orientation_error, iterations, restarts, seconds, reason): solve_ik's loop (serial_ik.hpp); next_starts() gives restarts' joints, (k, dofs) at a time; in_collision(q) may reject a solution
        """
    @property
    def num_dofs(self) -> int:
        ...
class ContourModel:
    """
    A SilhouetteModel's arrays for the C++ pose refinement (built once per model)
    """
    def __init__(self, face_normals: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], face_centers: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], edge_faces: typing.Annotated[numpy.typing.ArrayLike, numpy.int64, "[m, 2]"], edge_midpoints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], centroid: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class CandidateOptions:
    flipped: bool
    symmetry: LocalSymmetryOptions
    def __init__(self) -> None:
        ...
    @property
    def axis_directions(self) -> int:
        ...
    @axis_directions.setter
    def axis_directions(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_seeds(self) -> int:
        """
        0 = all seed spheres
        """
    @max_seeds.setter
    def max_seeds(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def plane_normal_approaches(self) -> bool:
        """
        rim spheres also approached along their plane's normals (top grasps of flat objects)
        """
    @plane_normal_approaches.setter
    def plane_normal_approaches(self, arg0: bool) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def spread(self) -> float:
        """
        metres, 0 = off
        """
    @spread.setter
    def spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def top_down(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) the table's up direction in the object frame: every seed also approached straight down against it; zero = off
        """
    @top_down.setter
    def top_down(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def top_down_rolls(self) -> int:
        """
        hand orientations of the top-down approaches over a half turn (twins with flipped)
        """
    @top_down_rolls.setter
    def top_down_rolls(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def top_down_tilt(self) -> float:
        """
        radians, 0 = off: each top-down approach also tilted by +- this about the hand's +y
        """
    @top_down_tilt.setter
    def top_down_tilt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Candidates:
    """
    Candidate grasps: target, approach and hand orientation.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def approaches(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (M, 3) unit vectors from the hand toward the object
        """
    @property
    def class_codes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int8], "[m, 1]"]:
        """
        (M,) int8 SymmetryClass: axis, plane_rim or point
        """
    @property
    def classes(self) -> typing.Any:
        """
        (M,) class names: axis, plane_rim or point
        """
    @property
    def orientations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (M, 3) unit vectors: the hand's +y axis
        """
    @property
    def rho(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M,) rho_N of the seed sphere
        """
    @property
    def sphere_index(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        (M,) seed sphere in the MedialAxis
        """
    @property
    def targets(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (M, 3) target points (sphere centres), metres
        """
    @property
    def unthinned(self) -> int:
        """
        how many candidates every seed sphere would give, before thinning by spread / max_seeds
        """
class EpsilonMethod:
    """
    Members:
    
      hull : full qhull hull: epsilon and volume
    
      expanding : expanding polytope: epsilon only, faster
    """
    __members__: typing.ClassVar[dict[str, EpsilonMethod]]
    expanding: typing.ClassVar[EpsilonMethod]
    hull: typing.ClassVar[EpsilonMethod]
    @typing.overload
    def __eq__(self, other: EpsilonMethod) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: EpsilonMethod) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class QualityOptions:
    method: EpsilonMethod
    def __init__(self) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] | None:
        """
        (3,) torque reference point, metres; None = centroid of the contacts
        """
    @center.setter
    def center(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None) -> None:
        ...
    @property
    def cone_edges(self) -> int:
        """
        edges of the linearised cone, >= 3
        """
    @cone_edges.setter
    def cone_edges(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mu(self) -> float:
        """
        Coulomb friction coefficient, >= 0
        """
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_scale(self) -> float | None:
        """
        lambda, 1/metres; None = 1 / largest distance from center to a contact
        """
    @torque_scale.setter
    def torque_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def torsional_friction(self) -> float:
        """
        soft-finger contacts: moment about the normal up to this times the normal force, metres; 0 = point contacts
        """
    @torsional_friction.setter
    def torsional_friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class QualityResult:
    """
    Epsilon and volume of a grasp wrench space.
    """
    def __repr__(self) -> str:
        ...
    @property
    def epsilon(self) -> float:
        """
        distance from the origin to the nearest GWS facet; 0 if not force closure
        """
    @property
    def force_closure(self) -> bool:
        ...
    @property
    def num_wrenches(self) -> int:
        ...
    @property
    def volume(self) -> float:
        """
        6-D volume of the GWS; NaN if not computed
        """
class GraspStatus:
    """
    Outcome of a grasp trial.
    
    Members:
    
      force_closure : epsilon > 0
    
      not_force_closure : >= 2 contacts, epsilon 0
    
      no_contact : fewer than 2 contacts after closing
    
      collision_after_retract : still colliding after max_retract: nothing else tried
    
      support_collision : the hand cannot be placed clear of the support plane (the table)
    """
    __members__: typing.ClassVar[dict[str, GraspStatus]]
    collision_after_retract: typing.ClassVar[GraspStatus]
    force_closure: typing.ClassVar[GraspStatus]
    no_contact: typing.ClassVar[GraspStatus]
    not_force_closure: typing.ClassVar[GraspStatus]
    support_collision: typing.ClassVar[GraspStatus]
    @typing.overload
    def __eq__(self, other: GraspStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GraspStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GraspTrialOptions:
    def __init__(self) -> None:
        ...
    @property
    def centre_on_object(self) -> bool:
        """
        a DoF closing two opposing jaws keeps closing after the first touches, the hand moving so that jaw stays put, until the other touches (a gripper centring on a free object)
        """
    @centre_on_object.setter
    def centre_on_object(self, arg0: bool) -> None:
        ...
    @property
    def cluster_radius(self) -> float:
        """
        metres
        """
    @cluster_radius.setter
    def cluster_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_distance(self) -> float:
        """
        metres
        """
    @contact_distance.setter
    def contact_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gap_tolerance(self) -> float:
        """
        metres
        """
    @gap_tolerance.setter
    def gap_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lift_off_support(self) -> bool:
        """
        a grasp the support stopped is tried again with the hand lifted off it
        """
    @lift_off_support.setter
    def lift_off_support(self, arg0: bool) -> None:
        ...
    @property
    def max_retract(self) -> float:
        """
        metres
        """
    @max_retract.setter
    def max_retract(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def palm_clearance(self) -> float:
        """
        metres: the palm and base (no DoF moves them) are kept this much farther above the support than the fingers
        """
    @palm_clearance.setter
    def palm_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def patch_grid(self) -> int:
        """
        0 = point contacts; n = n x n grid per touching flat face (box, mesh hull); -1 = the hand's own (3 for a gripper, 0 otherwise)
        """
    @patch_grid.setter
    def patch_grid(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def quality(self) -> QualityOptions:
        """
        QualityOptions: mu, cone_edges, method
        """
    @quality.setter
    def quality(self, arg0: QualityOptions) -> None:
        ...
    @property
    def retract_step(self) -> float:
        """
        metres
        """
    @retract_step.setter
    def retract_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def self_collision(self) -> bool:
        """
        closing DoFs also stop at hand-hand contact
        """
    @self_collision.setter
    def self_collision(self, arg0: bool) -> None:
        ...
    @property
    def support_normal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) the table's plane normal in the object frame, pointing into the object's side; zero = no table
        """
    @support_normal.setter
    def support_normal(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def support_offset(self) -> float:
        """
        metres: the table is the plane support_normal . x = support_offset
        """
    @support_offset.setter
    def support_offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        ...
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GraspTrials:
    """
    Grasp trials, one row per candidate (G rows, D hand DoFs).
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def contacts(self, g: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]]:
        """
        (C, 3) contact points and (C, 3) inward normals of trial g
        """
    @property
    def approach_joint_values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (G, D) DoF values to approach with: open, fingers that would cross the support curled off it
        """
    @property
    def contact_normals(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (C, 3) unit inward object normals
        """
    @property
    def contact_offsets(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int64], "[m, 1]"]:
        """
        (G + 1,) int64: contacts of grasp g are rows offsets[g]:offsets[g+1]
        """
    @property
    def contact_points(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (C, 3) object-side contact points, metres
        """
    @property
    def epsilon(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (G,) 0 unless force closure
        """
    @property
    def force_closure(self) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        (G,) bool
        """
    @property
    def joint_values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (G, D) closed DoF values
        """
    @property
    def poses(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (G, 4, 4) hand base in the object frame after the retract
        """
    @property
    def retract(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (G,) metres backed out along -approach
        """
    @property
    def status(self) -> typing.Any:
        """
        (G,) GraspStatus names
        """
    @property
    def status_codes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int8], "[m, 1]"]:
        """
        (G,) int8 GraspStatus values
        """
    @property
    def volume(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (G,) GWS volume (NaN unless quality.method is hull)
        """
class PlannerOptions:
    candidates: CandidateOptions
    medial_axis: MedialAxisOptions
    trial: GraspTrialOptions
    def __init__(self) -> None:
        ...
    @property
    def max_extent(self) -> float:
        """
        metres; larger objects are refused (0 = off)
        """
    @max_extent.setter
    def max_extent(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_extent(self) -> float:
        """
        metres; smaller objects are refused (0 = off)
        """
    @min_extent.setter
    def min_extent(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        ...
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class PlanTimings:
    @property
    def candidates(self) -> float:
        """
        seconds
        """
    @property
    def medial_axis(self) -> float:
        """
        seconds
        """
    @property
    def trials(self) -> float:
        """
        seconds
        """
class Plan:
    """
    Every stage's result of one planning run.
    """
    def __repr__(self) -> str:
        ...
    @property
    def candidates(self) -> Candidates:
        ...
    @property
    def medial_axis(self) -> MedialAxis:
        ...
    @property
    def seconds(self) -> PlanTimings:
        ...
    @property
    def symmetry(self) -> LocalSymmetry:
        ...
    @property
    def trials(self) -> GraspTrials:
        ...
def _bundled_hands(hands_dir: str) -> list[str]:
    ...
def _candidate_grasps(medial_axis: MedialAxis, symmetry: LocalSymmetry, options: CandidateOptions) -> Candidates:
    ...
def _candidates_from_arrays(targets: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], approaches: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], orientations: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> Candidates:
    """
    Candidates from (M, 3) arrays of your own (class 'filtered', no seed sphere)
    """
@typing.overload
def _check(options: SamplingOptions) -> None:
    ...
@typing.overload
def _check(options: MedialAxisOptions) -> None:
    ...
@typing.overload
def _check(options: SphereFilterOptions) -> None:
    ...
@typing.overload
def _check(options: LocalSymmetryOptions) -> None:
    ...
@typing.overload
def _check(options: CandidateOptions) -> None:
    ...
@typing.overload
def _check(options: QualityOptions) -> None:
    ...
@typing.overload
def _check(options: GraspTrialOptions) -> None:
    ...
@typing.overload
def _check(options: PlannerOptions) -> None:
    ...
def _closest_points(mesh: TriangleMesh, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]]:
    ...
def _contact_wrenches(points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], normals: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], options: QualityOptions) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
    """
    (N*m, 6) float64 edge wrenches [f; lambda (p - c) x f] of (N, 3) contacts and inward normals; rows i*m .. i*m+m-1 belong to contact i
    """
def _epsilon_from_wrenches(wrenches: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 6]"], method: EpsilonMethod) -> QualityResult:
    """
    QualityResult of (K, 6) float64 wrenches
    """
def _folded_map_reachable(poses: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], axis_xy: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"], yaw_limits: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"], origin: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"], position_resolution: typing.SupportsFloat | typing.SupportsIndex, orientation_resolution: typing.SupportsFloat | typing.SupportsIndex, shape: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(5)"], table: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], sectors: typing.Annotated[numpy.typing.ArrayLike, numpy.uint64], neighbours: bool) -> numpy.typing.NDArray[numpy.bool]:
    """
    (N,) bool: FoldedReachabilityMap.is_reachable's lookup (matgrasp.robot.reachability_folded calls it)
    """
def _grasp_quality(points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], normals: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], options: QualityOptions) -> QualityResult:
    """
    QualityResult of (N, 3) contact points (metres) and inward normals
    """
def _hand_from_urdf_string(xml: str, source: str, mesh_dir: str) -> HandModel:
    """
    a hand from URDF text; source names it in errors, relative mesh paths start at mesh_dir
    """
def _load_hand(name_or_path: str, hands_dir: str) -> HandModel:
    """
    a bundled hand by name (resolved in hands_dir) or a URDF file by path
    """
def _load_mesh_file(path: str, options: MeshOptions) -> TriangleMesh:
    ...
def _local_symmetry(medial_axis: MedialAxis, options: LocalSymmetryOptions) -> LocalSymmetry:
    ...
def _make_mesh(vertices: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], faces: typing.Annotated[numpy.typing.ArrayLike, numpy.int64, "[m, 3]"], options: MeshOptions, what: str = 'mesh arrays') -> TriangleMesh:
    ...
def _medial_axis(object: PreparedObject, options: MedialAxisOptions) -> MedialAxis:
    ...
def _plan_grasps(object: PreparedObject, hand: HandModel, options: PlannerOptions, medial_axis: MedialAxis | None = None) -> Plan:
    ...
def _points_inside(mesh: TriangleMesh, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
    ...
def _refine_contour_pose(model: ContourModel, pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"], views: list, iterations: typing.SupportsInt | typing.SupportsIndex, max_model_points: typing.SupportsInt | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"], float, int, int]:
    """
    (pose (4, 4), rms px, inliers, iterations): matgrasp.perception.refine.refine_pose's loop
    """
def _resolved_patch_grid(hand: HandModel, options: GraspTrialOptions) -> int:
    """
    the patch_grid a trial of this hand uses: options.patch_grid, or for -1 the hand's own
    """
def _sample_surface(mesh: TriangleMesh, count: typing.SupportsInt | typing.SupportsIndex, options: SamplingOptions) -> SurfaceSamples:
    ...
def _scale_problem(report: MeshReport, options: PlannerOptions) -> str:
    """
    '' when the object's largest extent suits the planner's bounds, else why not
    """
def _silhouette_coverage(vertices: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], faces: typing.Annotated[numpy.typing.ArrayLike, numpy.int64, "[m, 3]"], pose_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"], K: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], height: typing.SupportsInt | typing.SupportsIndex, width: typing.SupportsInt | typing.SupportsIndex, x0: typing.SupportsInt | typing.SupportsIndex, y0: typing.SupportsInt | typing.SupportsIndex, factor: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.uint8], "[m, n]"]:
    """
    (height, width) uint8, 1 where at least half of a pixel's factor x factor samples fall in a front-facing triangle of the mesh at pose_cam (object in the camera's optical frame) seen through K, for the window whose top-left pixel is (x0, y0)
    """
def _try_grasps(object: PreparedObject, hand: HandModel, candidates: Candidates, options: GraspTrialOptions) -> GraspTrials:
    ...
def _validate_mesh(mesh: TriangleMesh) -> MeshReport:
    ...
MAX_SAMPLES: int = 20000000
