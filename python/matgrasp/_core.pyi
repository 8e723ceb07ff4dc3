"""
matgrasp C++ core: meshes, medial axis, grasp candidates and tests
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CandidateOptions', 'Candidates', 'CollisionShape', 'EpsilonMethod', 'GraspResult', 'GraspStatus', 'GraspTestOptions', 'HandJoint', 'HandLink', 'HandModel', 'JointType', 'LocalSymmetry', 'LocalSymmetryOptions', 'MedialAxis', 'MedialAxisOptions', 'MedialAxisStats', 'MeshError', 'MeshOptions', 'MeshReport', 'QualityOptions', 'QualityResult', 'SamplingOptions', 'ShapeType', 'SphereFilterOptions', 'SphereGrid', 'SurfaceSamples', 'TriangleMesh']
class MeshError(ValueError):
    pass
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
    def vertices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (V, 3) float64 vertex positions, metres
        """
    @vertices.setter
    def vertices(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> None:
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
class MeshReport:
    """
    Validation report of a triangle mesh.
    """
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
    def volume(self) -> float:
        """
        signed volume, m^3
        """
class SurfaceSamples:
    """
    Points on a mesh surface with their outward normals.
    """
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
    smooth: bool
    def __init__(self) -> None:
        ...
    @property
    def crease_angle(self) -> float:
        ...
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
class MedialAxisOptions:
    check_all: bool
    exact_fallback: bool
    smooth: bool
    def __init__(self) -> None:
        ...
    @property
    def crease_angle(self) -> float:
        ...
    @crease_angle.setter
    def crease_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        ...
    @samples.setter
    def samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tangency_tolerance(self) -> float:
        ...
    @tangency_tolerance.setter
    def tangency_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thin_radius(self) -> float:
        ...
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
    @staticmethod
    def touching_points(ma: _core.MedialAxis, i: int) -> np.ndarray:
        """
        (k, 3) surface samples touching sphere i.
        """
    def __len__(self) -> int:
        ...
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
class SphereFilterOptions:
    def __init__(self) -> None:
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
    @property
    def min_radius_ratio(self) -> float:
        """
        k in r >= k r_max
        """
    @min_radius_ratio.setter
    def min_radius_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def r_n(self) -> float:
        ...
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
    @property
    def centroids(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) neighbourhood centres of gravity, metres
        """
    @property
    def class_codes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int8], "[m, 1]"]:
        """
        (N,) int8: 0 filtered, 1 too few neighbours, 2 axis, 3 plane rim, 4 plane inside
        """
    @property
    def classes(self) -> np.ndarray:
        """
        (N,) class names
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
    def neighbours(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        (N,) filtered spheres within r_N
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
    def rho(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) lambda2 / lambda1, NaN where not computed
        """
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
        ...
    @max_seeds.setter
    def max_seeds(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def spread(self) -> float:
        ...
    @spread.setter
    def spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Candidates:
    """
    Candidate grasps: target, approach and hand orientation.
    """
    def __len__(self) -> int:
        ...
    @property
    def approaches(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (M, 3) unit vectors from the hand toward the object
        """
    @property
    def class_codes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int8], "[m, 1]"]:
        """
        (M,) int8: 2 axis, 3 plane rim
        """
    @property
    def classes(self) -> np.ndarray:
        """
        (M,) class names: axis or plane_rim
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
    """
    __members__: typing.ClassVar[dict[str, ShapeType]]
    box: typing.ClassVar[ShapeType]
    cylinder: typing.ClassVar[ShapeType]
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
    A collision primitive of one link. size: box (x, y, z) full edge lengths; cylinder (radius, length, 0) along local z; sphere (radius, 0, 0); metres.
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
    def size(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def type(self) -> ShapeType:
        ...
class HandModel:
    """
    An immutable hand: kinematic tree, actuated DoFs (mimic joints follow them), primitive collision shapes and named frames, all in the hand base frame (+z toward the fingertips, -x palm side, +y index to pinky). Metres and radians. dofs arguments are (num_dofs,) float64; omitted, they mean the open preshape. Safe to share across threads.
    """
    @staticmethod
    def shape_poses(hand: HandModel, dofs = None) -> np.ndarray:
        """
        (S, 4, 4) pose of every collision shape in the hand base frame, ordered as
            ``hand.collision_shapes``.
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
    Members:
    
      force_closure
    
      not_force_closure
    
      no_contact
    
      collision_after_retract
    """
    __members__: typing.ClassVar[dict[str, GraspStatus]]
    collision_after_retract: typing.ClassVar[GraspStatus]
    force_closure: typing.ClassVar[GraspStatus]
    no_contact: typing.ClassVar[GraspStatus]
    not_force_closure: typing.ClassVar[GraspStatus]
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
class GraspTestOptions:
    method: EpsilonMethod
    def __init__(self) -> None:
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
    def cone_edges(self) -> int:
        ...
    @cone_edges.setter
    def cone_edges(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def max_retract(self) -> float:
        """
        metres
        """
    @max_retract.setter
    def max_retract(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu(self) -> float:
        ...
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def patch_grid(self) -> int:
        """
        0 = point contacts; n = n x n grid per touching box face
        """
    @patch_grid.setter
    def patch_grid(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def threads(self) -> int:
        ...
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GraspResult:
    """
    One tested candidate.
    """
    @property
    def candidate(self) -> int:
        ...
    @property
    def contacts(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (C, 3) object-side contact points
        """
    @property
    def dofs(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (D,) closed DoF values
        """
    @property
    def epsilon(self) -> float:
        ...
    @property
    def normals(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (C, 3) unit inward normals
        """
    @property
    def pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4) hand base in the object frame
        """
    @property
    def retract(self) -> float:
        """
        metres backed out along -approach
        """
    @property
    def status(self) -> GraspStatus:
        ...
    @property
    def status_name(self) -> str:
        ...
    @property
    def volume(self) -> float:
        ...
def _bundled_hands(hands_dir: str = '') -> list[str]:
    ...
def _candidate_grasps(medial_axis: MedialAxis, symmetry: LocalSymmetry, options: CandidateOptions) -> Candidates:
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
def _grasp_quality(points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], normals: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], options: QualityOptions) -> QualityResult:
    """
    QualityResult of (N, 3) contact points (metres) and inward normals
    """
def _load_hand(name_or_path: str, hands_dir: str = '') -> HandModel:
    """
    a bundled hand by name (resolved in hands_dir) or a URDF file by path
    """
def _load_mesh_file(path: str, options: MeshOptions) -> tuple[TriangleMesh, MeshReport]:
    ...
def _local_symmetry(medial_axis: MedialAxis, options: LocalSymmetryOptions) -> LocalSymmetry:
    ...
def _make_mesh(vertices: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], faces: typing.Annotated[numpy.typing.ArrayLike, numpy.int64, "[m, 3]"], options: MeshOptions, what: str = 'mesh') -> tuple[TriangleMesh, MeshReport]:
    ...
def _medial_axis(mesh: TriangleMesh, options: MedialAxisOptions) -> MedialAxis:
    ...
def _points_inside(mesh: TriangleMesh, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
    ...
def _sample_surface(mesh: TriangleMesh, count: typing.SupportsInt | typing.SupportsIndex, options: SamplingOptions) -> SurfaceSamples:
    ...
def _test_grasps(mesh: TriangleMesh, hand: HandModel, targets: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], approaches: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], orientations: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], options: GraspTestOptions) -> list[GraspResult]:
    """
    list of GraspResult, one per candidate (M, 3) rows
    """
def _validate_mesh(mesh: TriangleMesh) -> MeshReport:
    ...
