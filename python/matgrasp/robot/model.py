"""The robot model: ARMAR-IIIb's upper body from its URDF, kinematic chains and frames.

Pinocchio (PyPI ``pin``) parses the URDF and does the single-configuration kinematics: forward
kinematics, frame Jacobians and (through coal) collision. What runs on many configurations at
once (sampling the reachability space, batched IK) uses ``batch_fk`` / ``batch_jacobian``, a
vectorised numpy product of the chain's joint transforms taken from Pinocchio's own model, so
both agree to rounding (tests/python/robot/test_robot_model.py checks 1e-9). Measured here (CPU
time, 8-DoF chain): plain FK costs the same either way, ~1.3 us per configuration for a
Python loop over Pinocchio with the pose copied out and for numpy in blocks of 16,384; the
numpy version exists for the batched IK, which needs every target's Jacobian in one array
per iteration (0.11 ms per pose batched vs 0.24 ms one by one).

Frames: the robot frame is the platform origin on the floor, x = the robot's right,
y = forward, z = up. Joint vectors of a chain are that chain's joints in ``joint_names`` order.
"""

from __future__ import annotations

import dataclasses
import os
import pathlib
from typing import Any, Dict, List, Tuple, Union

import numpy as np

from matgrasp.robot.camera import ARMAR_WIDE, PinholeCamera, StereoCamera


from matgrasp.robot._pinocchio import pinocchio as _pinocchio
from matgrasp.robot.ik import solve_ik


# The chains of ARMAR-IIIb (joint names of data/robots/armar3b.urdf, root to tip).
CHAINS = {
    "torso_right_arm": ["hip_yaw", "right_shoulder_1", "right_shoulder_2", "right_upper_arm", "right_elbow",
                        "right_forearm_roll", "right_wrist_1", "right_wrist_2"],
    "right_arm": ["right_shoulder_1", "right_shoulder_2", "right_upper_arm", "right_elbow",
                  "right_forearm_roll", "right_wrist_1", "right_wrist_2"],
    "head": ["neck_pitch", "neck_roll", "neck_yaw", "head_tilt", "eye_tilt", "left_eye_pan", "right_eye_pan"],
}
#: The chain that executes grasps (the torso's yaw and the right arm): its one home.
ARM_CHAIN = "torso_right_arm"
# Links of the right hand (below hand_base); the grasp planner owns their contact with the
# object, so the arm's collision check against the object leaves them out.
HAND_ROOT = "hand_base"


def bundled_robots() -> list:
    from matgrasp.resources import data_dir
    return sorted(p.stem for p in (data_dir() / "robots").glob("*.urdf"))


def load_robot(name_or_path: Union[str, os.PathLike] = "armar3b") -> "RobotModel":
    """The robot model: a bundled name ("armar3b") or a URDF path."""
    from matgrasp.resources import data_dir
    p = pathlib.Path(name_or_path)
    if p.suffix.lower() != ".urdf":
        p = data_dir() / "robots" / f"{name_or_path}.urdf"
        if not p.is_file():
            raise ValueError(f"load_robot: no bundled robot {str(name_or_path)!r}; bundled: {bundled_robots()}")
    elif not p.is_file():
        raise ValueError(f"load_robot: URDF file {str(p)!r} does not exist")
    return RobotModel(p)


def _axis_of(joint) -> np.ndarray:
    """Unit rotation axis of a revolute Pinocchio joint model, in its own frame."""
    kind = joint.shortname()
    for suffix, axis in (("RX", (1.0, 0, 0)), ("RY", (0, 1.0, 0)), ("RZ", (0, 0, 1.0))):
        if kind == f"JointModel{suffix}":
            return np.array(axis)
    if kind == "JointModelRevoluteUnaligned":
        return np.asarray(joint.extract().axis, dtype=float).copy()
    raise ValueError(f"unsupported joint type {kind} (revolute joints only)")


def _se3(M) -> np.ndarray:
    return np.asarray(M.homogeneous, dtype=float).copy()


class RobotModel:
    """An immutable robot model. ``model`` / ``collision_model`` are Pinocchio's, over every
    joint of the URDF (the hand's mimic joints are ordinary joints here; chains lock them)."""

    def __init__(self, urdf_path):
        pin = _pinocchio()
        self.urdf_path = str(urdf_path)
        self.model = pin.buildModelFromUrdf(self.urdf_path)
        self.collision_model = pin.buildGeomFromUrdf(self.model, self.urdf_path, pin.COLLISION)
        self.name = self.model.name
        self.joint_names: List[str] = list(self.model.names[1:])
        self.lower_limits = np.asarray(self.model.lowerPositionLimit, dtype=float).copy()
        self.upper_limits = np.asarray(self.model.upperPositionLimit, dtype=float).copy()
        self.frame_names: List[str] = [f.name for f in self.model.frames if f.type == pin.FrameType.BODY]
        self._data = self.model.createData()
        self._chains: Dict[str, KinematicChain] = {}
        #: {joint: (driving joint, multiplier, offset)} of the URDF's mimic joints (Pinocchio
        #: loads them as independent joints)
        self.mimic = _mimic_joints(self.urdf_path)

    def __repr__(self) -> str:
        return f"<RobotModel {self.name}: {len(self.joint_names)} joints, chains {list(self.chain_names)}>"

    @property
    def chain_names(self):
        return [c for c, joints in CHAINS.items() if all(j in self.joint_names for j in joints)]

    def neutral(self) -> np.ndarray:
        """(nq,) the zero configuration (the Simox model's zero pose: upper arm down, forearm forward; hand open), clipped
        into the limits."""
        return np.clip(np.zeros(self.model.nq), self.lower_limits, self.upper_limits)

    def _frame_id(self, frame: str) -> int:
        if frame not in self.frame_names:
            raise ValueError(f"frame {frame!r} is not a frame of {self.name}; frames: {self.frame_names}")
        return self.model.getFrameId(frame)

    def fk(self, q, frame: str) -> np.ndarray:
        """(4, 4) pose of ``frame`` in the robot frame for the full configuration q (nq,)."""
        pin = _pinocchio()
        q = self._check_q(q)
        fid = self._frame_id(frame)
        pin.forwardKinematics(self.model, self._data, q)
        return _se3(pin.updateFramePlacement(self.model, self._data, fid))

    def _check_q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,) or not np.all(np.isfinite(q)):
            raise ValueError(f"q: expected {self.model.nq} finite joint values, got shape {q.shape}")
        return q

    def chain(self, name: str, reference_q=None) -> "KinematicChain":
        """The kinematic chain ``name`` (see ``chain_names``); other joints locked at
        ``reference_q`` (full configuration; default: ``neutral()``)."""
        if name not in CHAINS or name not in self.chain_names:
            raise ValueError(f"chain {name!r} is not a chain of {self.name}; chains: {self.chain_names}")
        if reference_q is None:
            if name not in self._chains:
                self._chains[name] = KinematicChain(self, name, self.neutral())
            return self._chains[name]
        return KinematicChain(self, name, self._check_q(reference_q))

    def ik(self, target, chain: str = ARM_CHAIN, frame: str = "gcp", q0=None, **options):
        """``self.chain(chain).ik(target, frame, q0, **options)``: joint values of that chain."""
        return self.chain(chain).ik(target, frame=frame, q0=q0, **options)

    def stereo_camera(self, head_q=None) -> StereoCamera:
        """The wide-lens stereo pair with its optical-frame poses for the head chain's joint
        values (default zeros)."""
        head = self.chain("head")
        q = np.zeros(head.num_dofs) if head_q is None else head_q
        left = PinholeCamera(**ARMAR_WIDE, pose=head.fk(q, "left_camera_optical"))
        right = PinholeCamera(**ARMAR_WIDE, pose=head.fk(q, "right_camera_optical"))
        return StereoCamera(left=left, right=right)


@dataclasses.dataclass(frozen=True)
class _SerialPath:
    """The joints between the root and one frame, for batch_fk: per joint, its placement in
    the parent joint's frame, its axis and its index in the chain's q (-1: locked)."""

    placements: np.ndarray  # (J, 4, 4)
    axes: np.ndarray        # (J, 3)
    q_index: np.ndarray     # (J,) int
    tip: np.ndarray         # (4, 4) frame in its parent joint's frame


def _mimic_joints(urdf_path) -> Dict[str, Tuple[str, float, float]]:
    import xml.etree.ElementTree as ET
    out = {}
    for j in ET.parse(urdf_path).getroot().iter("joint"):
        m = j.find("mimic")
        if m is not None:
            name, driver = j.get("name"), m.get("joint")
            # Pinocchio has read this URDF (urdfdom refuses a joint without a name and a
            # mimic without its joint), so both attributes are there.
            assert name is not None and driver is not None, (urdf_path, name, driver)
            out[name] = (driver, float(m.get("multiplier", 1.0)), float(m.get("offset", 0.0)))
    return out


class KinematicChain:
    """A chain of a robot (joints root to tip), the robot's other joints locked.

    Not thread-safe: fk, jacobian and the IK solvers share the chain's one Pinocchio workspace
    (``data``), and ``RobotModel.chain(name)`` returns the same cached chain to every caller.
    Give each thread its own: ``robot.chain(name, reference_q=robot.neutral())`` builds a new
    one."""

    def __init__(self, robot: RobotModel, name: str, reference_q: np.ndarray):
        pin = _pinocchio()
        self.robot = robot
        self.name = name
        self.joint_names: List[str] = list(CHAINS[name])
        full = robot.model
        lock = [full.getJointId(n) for n in robot.joint_names if n not in self.joint_names]
        self.model, self.collision_model = pin.buildReducedModel(full, robot.collision_model, lock, reference_q)
        if list(self.model.names[1:]) != self.joint_names:
            # Pinocchio orders joints depth-first; the chains above are listed in that order.
            order = list(self.model.names[1:])
            raise ValueError(f"chain {name}: joint order {order} differs from {self.joint_names}")
        self.num_dofs = self.model.nq
        self.lower_limits = np.asarray(self.model.lowerPositionLimit, dtype=float).copy()
        self.upper_limits = np.asarray(self.model.upperPositionLimit, dtype=float).copy()
        self.frame_names = robot.frame_names
        self.reference_q = reference_q.copy()
        self._data = self.model.createData()
        self._paths: Dict[str, _SerialPath] = {}
        self._native: Dict[str, Any] = {}

    def __repr__(self) -> str:
        return f"<KinematicChain {self.name}: {self.num_dofs} joints {self.joint_names}>"

    @property
    def data(self):
        """The chain's Pinocchio workspace (``pin.Data`` of ``model``), shared by every query
        on this chain: the reason it is not thread-safe."""
        return self._data

    # --- validation ------------------------------------------------------------------------

    def frame_id(self, frame: str) -> int:
        if frame not in self.frame_names:
            raise ValueError(f"frame {frame!r} is not a frame of {self.robot.name}; frames: {self.frame_names}")
        return self.model.getFrameId(frame)

    def check_q(self, q, name="q") -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape[-1:] != (self.num_dofs,) or not np.all(np.isfinite(q)):
            raise ValueError(f"{name}: expected {self.num_dofs} finite joint values {self.joint_names} "
                             f"per row, got shape {q.shape}")
        return q

    def within_limits(self, q, tol=1e-9) -> np.ndarray:
        q = self.check_q(q)
        return np.all((q >= self.lower_limits - tol) & (q <= self.upper_limits + tol), axis=-1)

    def full_q(self, q) -> np.ndarray:
        """(nq,) the robot's full configuration: the reference with this chain's joints set to q."""
        q = self.check_q(q)
        full = self.reference_q.copy()
        for name, v in zip(self.joint_names, q):
            full[self.robot.model.joints[self.robot.model.getJointId(name)].idx_q] = v
        return full

    def random_q(self, n: int, seed=0) -> np.ndarray:
        """(n, dofs) joint vectors uniform within the limits (seeded)."""
        rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
        return rng.uniform(self.lower_limits, self.upper_limits, size=(int(n), self.num_dofs))

    # --- single configuration (Pinocchio) --------------------------------------------------

    def fk(self, q, frame: str = "gcp") -> np.ndarray:
        """(4, 4) pose of ``frame`` in the robot frame; q (dofs,) or (N, dofs) -> (N, 4, 4)."""
        q = self.check_q(q)
        if q.ndim == 2:
            return self.batch_fk(q, frame)
        pin = _pinocchio()
        fid = self.frame_id(frame)
        pin.forwardKinematics(self.model, self._data, q)
        return _se3(pin.updateFramePlacement(self.model, self._data, fid))

    def jacobian(self, q, frame: str = "gcp") -> np.ndarray:
        """(6, dofs) Jacobian of ``frame``: rows linear (m/rad) then angular velocity, both in
        the robot frame's axes, at the frame's origin."""
        pin = _pinocchio()
        q = self.check_q(q)
        fid = self.frame_id(frame)
        return np.asarray(pin.computeFrameJacobian(self.model, self._data, q, fid, pin.LOCAL_WORLD_ALIGNED)).copy()

    def manipulability(self, q, frame: str = "gcp") -> float:
        """Yoshikawa's measure sqrt(det(J J^T)) of the frame's Jacobian."""
        J = self.jacobian(q, frame)
        return float(np.sqrt(max(np.linalg.det(J @ J.T), 0.0)))

    def ik(self, target, frame: str = "gcp", q0=None, **options):
        """Inverse kinematics of ``frame`` to the (4, 4) ``target`` in the robot frame; see
        matgrasp.robot.ik.solve_ik for the options and the result."""
        return solve_ik(self, target, frame=frame, q0=q0, **options)

    # --- many configurations (numpy) -------------------------------------------------------

    def serial_path(self, frame: str) -> _SerialPath:
        """The root-to-frame joint path, read from the reduced Pinocchio model."""
        if frame in self._paths:
            return self._paths[frame]
        fid = self.frame_id(frame)
        f = self.model.frames[fid]
        joints = []
        j = f.parentJoint
        while j > 0:
            joints.append(j)
            j = self.model.parents[j]
        joints.reverse()
        path = _SerialPath(
            placements=(np.stack([_se3(self.model.jointPlacements[j]) for j in joints]) if joints
                        else np.zeros((0, 4, 4))),
            axes=np.stack([_axis_of(self.model.joints[j]) for j in joints]) if joints else np.zeros((0, 3)),
            q_index=np.array([self.model.joints[j].idx_q for j in joints], dtype=int),
            tip=_se3(f.placement))
        self._paths[frame] = path
        return path

    def native_chain(self, frame: str):
        """The root-to-``frame`` path as a ``_core._SerialChain`` for the native IK (cached), or
        None where a joint on it is not revolute (solve_ik then runs its Python loop)."""
        if frame not in self._native:
            from matgrasp import _core
            try:
                path = self.serial_path(frame)
            except ValueError:      # not a revolute joint: _axis_of refuses it
                self._native[frame] = None
            else:
                self._native[frame] = _core._SerialChain(path.placements, path.axes, path.q_index.tolist(), path.tip,
                                                         self.lower_limits, self.upper_limits)
        return self._native[frame]

    def batch_fk(self, q, frame: str = "gcp", with_joints: bool = False):
        """(N, 4, 4) poses of ``frame`` for (N, dofs) joint vectors, vectorised. With
        ``with_joints``, also the (N, J, 3) world axes and (N, J, 3) origins of the path's
        joints and their q indices (for Jacobians)."""
        q = self.check_q(q)
        q = np.atleast_2d(q)
        path = self.serial_path(frame)
        n = len(q)
        R = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
        p = np.zeros((n, 3))
        axes, origins = [], []
        for M, axis, k in zip(path.placements, path.axes, path.q_index):
            # frame_j = frame_parent * placement * Rot(axis, q_k). einsum: BLAS is slow on
            # millions of 3x3 products (measured 1.5 s vs 0.2 s per million here).
            p = p + np.einsum("nij,j->ni", R, M[:3, 3])
            R = np.einsum("nij,jk->nik", R, M[:3, :3])
            if with_joints:
                axes.append(np.einsum("nij,j->ni", R, axis))
                origins.append(p.copy())
            R = _rotate_about_axis(R, axis, q[:, k])
        out = np.empty((n, 4, 4))
        out[:, :3, :3] = np.einsum("nij,jk->nik", R, path.tip[:3, :3])
        out[:, :3, 3] = p + np.einsum("nij,j->ni", R, path.tip[:3, 3])
        out[:, 3] = (0.0, 0.0, 0.0, 1.0)
        if with_joints:
            if axes:
                return out, np.stack(axes, axis=1), np.stack(origins, axis=1), path.q_index
            return out, np.zeros((n, 0, 3)), np.zeros((n, 0, 3)), path.q_index
        return out

    def batch_jacobian(self, q, frame: str = "gcp"):
        """(N, 4, 4) poses and (N, 6, dofs) Jacobians (as ``jacobian``), vectorised."""
        T, axes, origins, idx = self.batch_fk(q, frame, with_joints=True)
        q = np.atleast_2d(q)
        J = np.zeros((len(q), 6, self.num_dofs))
        lever = T[:, None, :3, 3] - origins
        J[:, :3, idx] = np.cross(axes, lever).transpose(0, 2, 1)
        J[:, 3:, idx] = axes.transpose(0, 2, 1)
        return T, J


def _rotate_about_axis(R: np.ndarray, axis: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """(N, 3, 3) R @ Rot(axis, angle) per row. For a coordinate axis (every arm joint of a
    DH-built URDF) that only mixes two columns; other axes go through Rodrigues' formula."""
    c, s = np.cos(angles), np.sin(angles)
    a = np.asarray(axis, dtype=float)
    k = np.flatnonzero(np.abs(a) > 1e-12)
    if len(k) == 1:
        i = k[0]
        s = np.sign(a[i]) * s
        j, l = (i + 1) % 3, (i + 2) % 3
        out = R.copy()
        cj, cl = R[:, :, j], R[:, :, l]
        out[:, :, j] = cj * c[:, None] + cl * s[:, None]
        out[:, :, l] = cl * c[:, None] - cj * s[:, None]
        return out
    x, y, z = a
    C = 1.0 - c
    rot = np.empty((len(angles), 3, 3))
    rot[:, 0, 0] = c + x * x * C
    rot[:, 0, 1] = x * y * C - z * s
    rot[:, 0, 2] = x * z * C + y * s
    rot[:, 1, 0] = y * x * C + z * s
    rot[:, 1, 1] = c + y * y * C
    rot[:, 1, 2] = y * z * C - x * s
    rot[:, 2, 0] = z * x * C - y * s
    rot[:, 2, 1] = z * y * C + x * s
    rot[:, 2, 2] = c + z * z * C
    return np.einsum("nij,njk->nik", R, rot)
