"""Kinematic self-calibration with the head cameras: the arm shows its wrist marker at a few
poses, the stereo head triangulates it, and least squares finds the torso / arm joint offsets
(encoder zero errors) that make the model's forward kinematics put the marker where it was
seen. The idea is that of Birbach, Frese and Baeuml (ICRA 2012, "Automatic and self-contained
calibration of a multi-sensorial humanoid's upper body"), reduced to joint offsets, the head
cameras' turn on their mount (execution/camera_calibration.py) and one marker.

Why: visual servoing on the marker corrects the hand's position only (the marker is one
point); the orientation still comes from the kinematic model, and with 0.03 rad offsets per
joint the hand is turned by 2-9 deg (1-1.5 cm at the fingertips); after calibrating, 0.0-0.3 mm
and 0.02-0.5 deg on ten seeds of that error (docs/simulation.md). Offsets upstream of the wrist
move the marker a lot and are observable; the two wrist offsets move it by ~2 mm (the marker
sits 7 cm from the wrist axes) and stay close to the prior.

``CalibratedDriver`` wraps any ArmarDriver with the estimated offsets (it reports encoder
angle + offset and commands target - offset), so execution code runs unchanged on it.
"""

from __future__ import annotations

import dataclasses
from typing import Dict, List, Mapping, Optional, Sequence

import numpy as np

from matgrasp.execution.camera_calibration import ROLL_JOINT, estimate_mount_rotation, head_views, look_past
from matgrasp.execution.gaze import gaze_angles
from matgrasp.execution.marker import MarkerThresholds, marker_pixels
from matgrasp.execution.servo import CHAIN, MARKER_FRAME, chain_q, move_chain
from matgrasp.execution.sweep import HandSweep
from matgrasp.robot.camera import rotation_from_vector, turned_cameras
from matgrasp.robot.driver import ArmarDriver, JointState

#: Prior on each offset (rad, standard deviation): the regulariser that keeps offsets the
#: marker hardly sees (the wrist) near zero. Twice the simulator's default error, so it
#: does not pretend to know the error's size.
PRIOR_STD = 0.06
#: Marker triangulation noise (m, standard deviation) assumed by the least squares.
MARKER_STD = 0.001
#: Extra head poses the marker is seen from at each calibration pose, and how far (rad) the
#: head turns for each (the marker stays well inside the 62 x 48 deg wide-lens view) ...
HEAD_VIEWS = 2
HEAD_TURN = 0.2
#: ... in this long a head move (s).
HEAD_MOVE_TIME = 0.5
#: Joint-space step (rad, largest joint) between collision tests along a move: 2 cm at the
#: hand of a 1 m arm.
PATH_STEP = 0.02


def chain_within_encoder_limits(chain, offsets: Mapping[str, float]):
    """A copy of ``chain`` whose joint limits are those a CalibratedDriver with ``offsets`` can
    really reach, in its (model) angles: the encoder's command is clamped to the URDF's limits,
    so a model angle q needs q - offset within them, and the joint's own stop holds the true
    angle (~ q) within them too: [lo + max(off, 0), hi + min(off, 0)] per joint.

    Why: with the URDF's limits, IK after calibration found approach waypoints whose command
    the driver clamped: on the clown lying down hip_yaw stopped 2.1 deg short of the approach's
    last waypoint (its offset) and the hand closed 30 mm beside the grasp."""
    copy = type(chain)(chain.robot, chain.name, chain.reference_q)
    off = np.array([float(offsets.get(n, 0.0)) for n in chain.joint_names])
    copy.lower_limits = chain.lower_limits + np.maximum(off, 0.0)
    copy.upper_limits = chain.upper_limits + np.minimum(off, 0.0)
    return copy


class CalibratedDriver:
    """An ArmarDriver seen through joint offset estimates ``offsets`` {joint: rad}: the true
    angle is taken to be the encoder's plus the offset."""

    def __init__(self, driver: ArmarDriver, offsets: Mapping[str, float], camera_rotation=None):
        if not isinstance(driver, ArmarDriver):
            raise ValueError(f"driver: expected an ArmarDriver, got {type(driver).__name__}")
        self._driver = driver
        self.offsets = {str(k): float(v) for k, v in offsets.items()}
        bad = [k for k, v in self.offsets.items() if not np.isfinite(v)]
        if bad:
            raise ValueError(f"offsets: not finite for {bad}")
        w = np.zeros(3) if camera_rotation is None else np.asarray(camera_rotation, dtype=float)
        if w.shape != (3,) or not np.all(np.isfinite(w)):
            raise ValueError(f"camera_rotation: expected a finite rotation vector (3,), got {camera_rotation!r}")
        self.camera_rotation = w

    def joint_names(self, chain):
        return self._driver.joint_names(chain)

    def joint_state(self) -> JointState:
        s = self._driver.joint_state()
        pos = np.array([p + self.offsets.get(n, 0.0) for n, p in zip(s.names, s.positions)])
        return JointState(s.names, pos, s.velocities, s.time)

    def move_joints(self, targets, duration):
        self._driver.move_joints({n: float(v) - self.offsets.get(n, 0.0) for n, v in targets.items()}, duration)

    def hand_dof_names(self):
        return self._driver.hand_dof_names()

    def command_hand(self, targets, max_effort):
        self._driver.command_hand(targets, max_effort)

    def hand_state(self):
        return self._driver.hand_state()

    def stereo_images(self):
        # the images as taken, with the cameras where the estimated mount rotation puts them
        images = self._driver.stereo_images()
        if not np.any(self.camera_rotation):
            return images
        return dataclasses.replace(images, camera=turned_cameras(images.camera, self.camera_rotation))

    def time(self):
        return self._driver.time()

    def wait(self, seconds):
        self._driver.wait(seconds)


@dataclasses.dataclass(frozen=True)
class OffsetEstimate:
    """offsets, std (rad, per chain joint): the estimate and its standard deviation (from the
    linearised least squares); residuals (m): per observation used, seen minus modelled marker
    after the fit; used: which observations were kept (outliers dropped); translations (m,
    (J + 1, 3)): the estimated shifts of the path's joint origins, each in its parent's frame,
    and last of the marker on its link (zeros when ``link_prior_std`` was 0)."""

    offsets: np.ndarray
    std: np.ndarray
    residuals: np.ndarray
    used: np.ndarray
    translations: np.ndarray


#: An observation this far (m) from the fitted model is a wrong blob or a bad triangulation.
OUTLIER = 0.01
#: Prior on each joint origin's (and the marker's) shift on its link (m, standard deviation
#: per axis): link lengths and mounting as built. Twice the simulator's REALISTIC_ERRORS.
#: Why they are estimated at all: fitted with joint offsets alone, the shifts are explained
#: by turning joints, mostly the wrists the marker is 7 cm from; with 2 mm shifts that left
#: the modelled hand 4.9 deg off (median, near-table poses, 8 seeds), 1.2 deg with them.
LINK_PRIOR_STD = 0.004


def marker_model(path, q: np.ndarray, shifts: np.ndarray):
    """The marker's position along the serial ``path`` (KinematicChain.serial_path) at chain
    angles ``q``, with joint origins (and last the marker) shifted by ``shifts`` (J + 1, 3),
    each in its parent's frame; with its Jacobians (3, dofs) in q and (3, 3 (J + 1)) in the
    shifts. A shift moves everything after it rigidly, so its Jacobian is the parent's
    rotation."""
    R, p = np.eye(3), np.zeros(3)
    Jq = np.zeros((3, len(q)))
    Js = np.zeros((3, 3 * len(shifts)))
    joints = []
    for j, (M, axis, k) in enumerate(zip(path.placements, path.axes, path.q_index)):
        Js[:, 3 * j:3 * j + 3] = R
        p = p + R @ (M[:3, 3] + shifts[j])
        R = R @ M[:3, :3]
        joints.append((R @ axis, p.copy(), k))
        if k >= 0:
            R = R @ rotation_from_vector(q[k] * axis)
    Js[:, -3:] = R
    marker = p + R @ (path.tip[:3, 3] + shifts[-1])
    for axis_w, origin, k in joints:
        if k >= 0:
            Jq[:, k] = np.cross(axis_w, marker - origin)
    return marker, Jq, Js


def estimate_joint_offsets(chain, qs, markers, *, prior_std: float = PRIOR_STD, marker_std: float = MARKER_STD,
                           link_prior_std: float = LINK_PRIOR_STD, iterations: int = 10) -> OffsetEstimate:
    """Joint offsets d (chain order) and joint-origin shifts s that minimise
    sum_k |marker(q_k + d, s) - m_k|^2 / marker_std^2 + |d|^2 / prior_std^2
    + |s|^2 / link_prior_std^2 (Gauss-Newton; qs (K, dofs) encoder angles, markers (K, 3) seen
    marker centres, robot frame; ``link_prior_std`` 0 fits the offsets alone). The shifts are
    estimated so that they do not show up as offsets: the servo corrects the hand's position,
    only the offsets turn it. While an observation is more than OUTLIER m from the fit of the
    offsets alone, the one worst predicted by the fit of the others is dropped (at least three
    stay)."""
    qs = chain.check_q(np.atleast_2d(np.asarray(qs, dtype=float)), "qs")
    markers = np.asarray(markers, dtype=float).reshape(-1, 3)
    if len(qs) != len(markers) or len(qs) == 0 or not np.all(np.isfinite(markers)):
        raise ValueError(f"estimate_joint_offsets: expected as many finite marker positions as joint vectors "
                         f"(>= 1), got {len(markers)} and {len(qs)}")
    if not (prior_std > 0 and marker_std > 0 and link_prior_std >= 0):
        raise ValueError("estimate_joint_offsets: prior_std and marker_std must be > 0, link_prior_std >= 0")
    path = chain.serial_path(MARKER_FRAME)
    n = chain.num_dofs
    no_shifts = np.zeros((len(path.placements) + 1, 3))

    def fit(rows, shifted):
        m = no_shifts.size if shifted else 0
        prior = np.concatenate([np.full(n, prior_std ** -2.0), np.full(m, link_prior_std ** -2.0 if m else 1.0)])
        x = np.zeros(n + m)

        def predicted(k):
            return marker_model(path, qs[k] + x[:n], x[n:].reshape(-1, 3) if m else no_shifts)

        for _ in range(iterations):
            A = np.diag(prior)
            b = -prior * x
            for k in rows:
                at, Jq, Js = predicted(k)
                J = np.hstack([Jq, Js]) if m else Jq
                A += J.T @ J / marker_std ** 2
                b += J.T @ (markers[k] - at) / marker_std ** 2
            step = np.linalg.solve(A, b)
            x = x + step
            if np.max(np.abs(step)) < 1e-7:
                break
        res = np.array([np.linalg.norm(markers[k] - predicted(k)[0]) for k in range(len(qs))])
        return x, np.linalg.inv(A), res

    rows = list(range(len(qs)))
    # outliers are found with the offsets alone, whose fit of the others predicts a good
    # observation to a few mm (with the shifts free a 5 cm wrong blob is fitted to 1 cm and
    # good observations are predicted 1 cm off): a wrong observation pulls the fit toward
    # itself and can make good ones look off, so test each against the fit of the others and
    # drop the worst, while one is more than OUTLIER off
    x, cov, res = fit(rows, False)
    while np.max(res[rows]) > OUTLIER and len(rows) > 3:
        errors = {k: fit([r for r in rows if r != k], False)[2][k] for k in rows}
        worst = max(errors, key=errors.__getitem__)
        if errors[worst] <= OUTLIER:
            break
        rows.remove(worst)
        x, cov, res = fit(rows, False)
    if link_prior_std > 0:
        x, cov, res = fit(rows, True)
    used = np.zeros(len(qs), bool)
    used[rows] = True
    d, shifts = x[:n], (x[n:].reshape(-1, 3) if link_prior_std > 0 else no_shifts)
    return OffsetEstimate(d, np.sqrt(np.diag(cov)[:n]), res[rows], used, shifts)


@dataclasses.dataclass
class ArmCalibration:
    """The result of ``calibrate_arm``: offsets and std {joint: rad}; shown: calibration
    poses the marker was seen at (of ``poses``); skipped: poses left out because the way there
    collides; residual_rms (m) of the fit; sim_seconds: robot time taken; camera_rotation,
    camera_rotation_std (3,) rad: the head cameras' estimated turn on their mount, a rotation
    vector in the optical frame (zeros when not estimated, ``head_views_per_pose=0``);
    link_shifts: the joint origins' estimated shifts (estimate_joint_offsets)."""

    offsets: Dict[str, float]
    std: Dict[str, float]
    shown: int
    poses: int
    skipped: int
    residual_rms: float
    sim_seconds: float
    camera_rotation: List[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    camera_rotation_std: List[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
    #: (J + 1, 3) m: the estimated shifts of the marker path's joint origins, and last of the
    #: marker (OffsetEstimate.translations); not applied by CalibratedDriver
    link_shifts: List[List[float]] = dataclasses.field(default_factory=list)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def calibration_poses(robot, chain: str = CHAIN) -> np.ndarray:
    """(P, dofs) the robot's shipped calibration poses (data/robots/<robot>_calibration_poses.json,
    written by data/generate_calibration_poses.py)."""
    import json
    from matgrasp.resources import data_dir
    path = data_dir() / "robots" / f"{robot.name}_calibration_poses.json"
    if not path.is_file():
        raise FileNotFoundError(f"no calibration poses for robot {robot.name!r}: expected {path} "
                                f"(data/generate_calibration_poses.py writes it)")
    doc = json.loads(path.read_text())
    names = list(robot.chain(chain).joint_names)
    if doc.get("joint_names") != names:
        raise ValueError(f"{path}: poses for joints {doc.get('joint_names')}, the chain {chain} has {names}")
    return np.asarray(doc["poses"], dtype=float)


def calibrate_arm(driver: ArmarDriver, robot, *, scene=None, object_mesh=None, object_pose=None,
                  poses: Optional[Sequence[Sequence[float]]] = None, joint_speed: float = 0.8,
                  min_move_time: float = 0.6, settle: float = 0.3,
                  thresholds: MarkerThresholds = MarkerThresholds(), prior_std: float = PRIOR_STD,
                  marker_std: float = MARKER_STD, link_prior_std: float = LINK_PRIOR_STD,
                  head_views_per_pose: int = HEAD_VIEWS, head_turn: float = HEAD_TURN) -> ArmCalibration:
    """Show the wrist marker to the head cameras at each calibration pose (default the robot's
    shipped ones), triangulate it, and estimate the torso / arm joint offsets. A pose whose
    straight joint-space way from the previous one collides with the table, the object (arm and
    open hand, when ``object_mesh`` and ``object_pose`` are given) or the robot itself is
    skipped. With no
    marker seen the offsets are zero (and ``shown`` says 0). The arm ends at the last pose
    reached. The joint origins' shifts are estimated beside the offsets (``link_prior_std``;
    estimate_joint_offsets) and not applied: the servo corrects the hand's position.

    At each pose the head also sees the marker from ``head_views_per_pose`` more head poses,
    rolled or looking past it by ``head_turn`` rad (``head_views``): the marker has not moved, so where it seems to, the cameras' mount is
    off (``estimate_mount_rotation``); the offsets are then fitted to the marker as the turned
    cameras see it, and CalibratedDriver(..., camera_rotation=) corrects every later image."""
    from matgrasp.robot.scene import standard_scene
    scene = scene or standard_scene()
    chain = robot.chain(CHAIN)
    P = calibration_poses(robot) if poses is None else chain.check_q(np.atleast_2d(np.asarray(poses, float)), "poses")
    with_object = object_mesh is not None and object_pose is not None
    checker = scene.collision_checker(chain, object_mesh=object_mesh, object_pose=object_pose) \
        if with_object else scene.collision_checker(chain)
    sweep = None
    if with_object:
        sweep = HandSweep(chain, None, object_mesh, object_pose)
    t0 = driver.time()
    qs: List[np.ndarray] = []
    seen: List[np.ndarray] = []
    views: list = []  # (arm pose index, cameras, marker) for the mount's rotation
    skipped = 0
    here = chain_q(driver, chain)
    for target in P:
        steps = max(2, int(np.ceil(np.max(np.abs(target - here)) / PATH_STEP)) + 1)
        blocked = [checker.in_collision(q) or (sweep is not None and sweep.collides(q))
                   for q in (here + (target - here) * s for s in np.linspace(0, 1, steps))]
        # where the arm starts touching something (the open hand at rest can reach the
        # object) only what follows the first clear sample counts
        first_clear = blocked.index(False) if False in blocked else len(blocked)
        if first_clear == len(blocked) or any(blocked[first_clear:]):
            skipped += 1
            continue
        state = driver.joint_state().as_dict()
        state.update(zip(chain.joint_names, target))
        driver.move_joints(gaze_angles(robot, state, chain.fk(target, MARKER_FRAME)[:3, 3]), 1.0)
        move_chain(driver, chain, target, joint_speed, min_move_time, settle=settle)
        here = chain_q(driver, chain)
        images = driver.stereo_images()
        found = marker_pixels(images, thresholds)
        if found is None:
            continue
        m = found[0]
        k = len(qs)
        qs.append(here)
        seen.append(m)
        views.append((k, images.camera, found[1], found[2]))
        centre = (images.camera.left.pose[:3, 3] + images.camera.right.pose[:3, 3]) / 2
        start = driver.joint_state().as_dict()
        for kind, angle in head_views(head_views_per_pose, head_turn, first=k * head_views_per_pose):
            state = dict(start)
            state[ROLL_JOINT] = start.get(ROLL_JOINT, 0.0) + (angle if kind == "roll" else 0.0)
            point = m if kind == "roll" else m + np.linalg.norm(m - centre) * look_past(m - centre, kind, angle)
            driver.move_joints({ROLL_JOINT: state[ROLL_JOINT], **gaze_angles(robot, state, point)}, HEAD_MOVE_TIME)
            driver.wait(HEAD_MOVE_TIME + settle)
            more = driver.stereo_images()
            again = marker_pixels(more, thresholds)
            if again is not None:
                views.append((k, more.camera, again[1], again[2]))
        if head_views_per_pose:
            driver.move_joints({ROLL_JOINT: start.get(ROLL_JOINT, 0.0)}, HEAD_MOVE_TIME)
    names = list(chain.joint_names)
    if not seen:
        zero = {n: 0.0 for n in names}
        return ArmCalibration(zero, {n: prior_std for n in names}, 0, len(P), skipped, float("nan"),
                              driver.time() - t0)
    w, w_std = np.zeros(3), np.zeros(3)
    if head_views_per_pose > 0:
        mount = estimate_mount_rotation(views)
        w, w_std = mount.rotation, mount.std
        seen = list(mount.points)
    est = estimate_joint_offsets(chain, np.array(qs), np.array(seen), prior_std=prior_std, marker_std=marker_std,
                                 link_prior_std=link_prior_std)
    return ArmCalibration(dict(zip(names, est.offsets.tolist())), dict(zip(names, est.std.tolist())),
                          int(est.used.sum()), len(P), skipped, float(np.sqrt(np.mean(est.residuals ** 2))),
                          driver.time() - t0, w.tolist(), w_std.tolist(), est.translations.tolist())


__all__ = ["HEAD_VIEWS", "HEAD_TURN", "CalibratedDriver", "chain_within_encoder_limits", "OffsetEstimate", "ArmCalibration", "estimate_joint_offsets", "calibration_poses",
           "calibrate_arm", "marker_model", "PRIOR_STD", "MARKER_STD", "LINK_PRIOR_STD", "OUTLIER"]
