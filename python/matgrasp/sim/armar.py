"""SimulatedArmar: ARMAR-IIIb on MuJoCo, generated from data/robots/armar3b.urdf, standing at
the shared scene's table (matgrasp.robot.scene), implementing the ArmarDriver protocol.

- Torso, arm and head: position servos (kp, kv, torque limit) on gravity-compensated links
  (MuJoCo's ``gravcomp``), as a joint position controller with an integral term would hold a
  real arm; ``move_joints`` interpolates the commands (minimum-jerk profile) over the duration.
- Hand: the URDF's mimic joints as joint equalities; one force-limited position actuator per
  DoF (see ``hand_mjcf``), its command ramped at ``hand_speed`` rad/s.
- Head cameras at the URDF's optical frames with ARMAR_WIDE intrinsics (640 x 480, f 530 px).
- Calibration error (``joint_offset_std``): every torso / arm joint really sits at the
  commanded angle plus a seeded offset while its encoder reports the angle without it, so the
  hand misses where the model puts it (``typical_hand_error`` measures by how much), as on the
  real robot, and only visual feedback corrects it. Head joints are exact.
- Errors a joint offset does not explain (what a real robot has besides; all seeded, 0 by
  default): ``link_error_std`` moves every torso / arm joint's origin (link lengths and the
  arm's mounting) by a few millimetres; ``camera_error_std`` turns the head cameras on their
  mount (the images come from the turned cameras, ``stereo_camera`` reports the model's
  poses: an extrinsic calibration error); ``image_noise_std`` adds sensor noise to the stereo
  images (the marker and the object are found in noisy pictures). ``REALISTIC_ERRORS`` holds
  the sizes execution benchmarks use.

Everything outside the protocol (ground truth, contacts, teleporting, pictures) is simulator
only: execution code receives an ArmarDriver and cannot use it.
"""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ET
from typing import Any, Dict, Mapping, Optional, Tuple

import numpy as np

from matgrasp.resources import data_dir
from matgrasp.robot.camera import ARMAR_WIDE, PinholeCamera, StereoCamera, rotation_from_vector
from matgrasp.robot.driver import CHAINS, HandState, JointState, StereoImages, check_duration
from matgrasp.robot.model import ARM_CHAIN, CHAINS as ROBOT_CHAINS
from matgrasp.robot.scene import Scene, standard_scene
from matgrasp.sim._mujoco import mujoco
from matgrasp.sim.hand_mjcf import finger_of, hand_actuators, parts_touching, to_xml
from matgrasp.sim.objects import SimObject
from matgrasp.sim.physics import (ROBOT_CONAFFINITY, ROBOT_CONTYPE, VISUAL_XML, WORLD_CONAFFINITY,
                                  WORLD_CONTYPE, PhysicsSettings)
from matgrasp.sim.urdf_mjcf import GeomStyle, build_body_tree, fmt, matrix_quat, mimic_equalities, read_urdf

#: Torso / arm joint offset (rad, standard deviation) that puts the hand 1-3 cm from where the
#: model says at typical grasp poses (measured: ``SimulatedArmar.typical_hand_error``).
DEFAULT_JOINT_OFFSET_STD = 0.03
#: The errors of a real robot besides the joint offsets (SimulatedArmar's keyword arguments):
#: 2 mm per axis on each torso / arm joint origin (link lengths, mounting: "a few mm"),
#: 0.01 rad per axis on the head cameras' mounting (about 1 deg in all), sensor noise of
#: 2 grey levels.
REALISTIC_ERRORS = {"link_error_std": 0.002, "camera_error_std": 0.01, "image_noise_std": 2.0}
#: Reflected motor inertia of the arm joints (kg m^2): keeps the stiff servos stable at 2 ms.
ARM_ARMATURE = 0.05
HAND_ROOT = "hand_base"
HEAD_LINK = "head_tilt_link"
TORSO_LINK = "torso"
HEAD_GROUP = 4
CAMERA_LINKS = {"left": "left_camera_optical", "right": "right_camera_optical"}


def _pose(xpos, xmat) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = np.asarray(xmat).reshape(3, 3)
    t[:3, 3] = xpos
    return t


def _smoothstep(s):
    s = np.clip(s, 0.0, 1.0)
    return s * s * s * (10 - 15 * s + 6 * s * s)


class SimulatedArmar:
    """ARMAR-IIIb, a table and optionally one object, simulated by MuJoCo.

    obj: a SimObject (``matgrasp.sim.sim_object``) or None; object_pose (4, 4): its frame in
    the robot frame (default: the scene's object pose); scene: the shared Scene; q0: initial
    joint angles by name (default: arm at zero, head from the scene); joint_offset_std (rad):
    calibration error (0: none; DEFAULT_JOINT_OFFSET_STD gives 1-3 cm), seeded by ``seed``;
    link_error_std (m), camera_error_std (rad), image_noise_std (grey levels): the errors a
    joint offset does not explain (module docstring; REALISTIC_ERRORS), seeded by ``seed``;
    hand_speed: rad/s of the hand commands; settle: seconds of physics after placing the
    object (see ``reset``).
    """

    def __init__(self, obj: Optional[SimObject] = None, object_pose=None, *, scene: Optional[Scene] = None,
                 robot: str = "armar3b", settings: PhysicsSettings = PhysicsSettings(),
                 q0: Optional[Mapping[str, float]] = None, joint_offset_std: float = 0.0, seed: int = 0,
                 hand_speed: float = 2.0, settle: float = 0.3, link_error_std: float = 0.0,
                 camera_error_std: float = 0.0, image_noise_std: float = 0.0):
        for name, v in (("joint_offset_std", joint_offset_std), ("link_error_std", link_error_std),
                        ("camera_error_std", camera_error_std), ("image_noise_std", image_noise_std)):
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{name}: expected a finite value >= 0, got {v!r}")
        if not (np.isfinite(hand_speed) and hand_speed > 0):
            raise ValueError(f"hand_speed: expected > 0 rad/s, got {hand_speed!r}")
        self.scene = scene or standard_scene()
        self.settings = settings
        self.obj = obj
        path = robot if str(robot).endswith(".urdf") else data_dir() / "robots" / f"{robot}.urdf"
        self.urdf = read_urdf(path)
        self._chains = {"torso": [j for j in ROBOT_CHAINS[ARM_CHAIN] if j not in ROBOT_CHAINS["right_arm"]],
                        "arm": list(ROBOT_CHAINS["right_arm"]), "head": list(ROBOT_CHAINS["head"])}
        # Errors beyond the joint offsets draw from their own stream, so a seed's joint offsets
        # stay what they were without them.
        err = np.random.default_rng([seed, 0xE77])
        self.link_errors = {j: err.normal(0.0, link_error_std, 3)
                            for j in self._chains["torso"] + self._chains["arm"]}
        self.urdf.joints = [dataclasses.replace(j, xyz=j.xyz + self.link_errors[j.name]) if j.name in self.link_errors
                            else j for j in self.urdf.joints]
        self.camera_error = rotation_from_vector(err.normal(0.0, camera_error_std, 3))
        self.image_noise_std = float(image_noise_std)
        self._noise = np.random.default_rng([seed, 0x1A6E])
        self.body_joints = [j for c in CHAINS for j in self._chains[c]]
        hand_links = self._subtree(HAND_ROOT)
        self.hand_dofs = [j.name for j in self.urdf.actuated_joints() if j.child in hand_links]
        self.xml, self.assets = self._mjcf()
        self.model = mujoco.MjModel.from_xml_string(self.xml, self.assets)
        self.data = mujoco.MjData(self.model)
        m = self.model
        jid = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)
        aid = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n)
        self._body_qadr = np.array([m.jnt_qposadr[jid(j)] for j in self.body_joints])
        self._body_vadr = np.array([m.jnt_dofadr[jid(j)] for j in self.body_joints])
        self._body_act = np.array([aid(j) for j in self.body_joints])
        self._hand_qadr = np.array([m.jnt_qposadr[jid(j)] for j in self.hand_dofs])
        self._hand_act = np.array([aid(j) for j in self.hand_dofs])
        self._hand_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, HAND_ROOT)
        self._cam_body = {k: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, v) for k, v in CAMERA_LINKS.items()}
        self._obj_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "object") if obj is not None else -1
        self._obj_qadr = m.jnt_qposadr[jid("object_free")] if obj is not None else -1
        self._table_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "table")
        hand_bodies = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, l) for l in hand_links}
        self._finger_of_body = {b: finger_of(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b))
                                for b in hand_bodies if b >= 0}
        rng = np.random.default_rng(seed)
        calibrated = set(self._chains["torso"]) | set(self._chains["arm"])
        self.joint_offsets = np.array([rng.normal(0.0, joint_offset_std) if j in calibrated else 0.0
                                       for j in self.body_joints])
        self.hand_speed = float(hand_speed)
        self._renderers: Dict[Tuple[int, int], Any] = {}  # mujoco.Renderer (mujoco ships no types)
        self.reset(object_pose, q0, settle=settle)

    # -- model generation -------------------------------------------------------------------

    def _subtree(self, link: str) -> set:
        out, todo = set(), [link]
        while todo:
            l = todo.pop()
            out.add(l)
            todo += [j.child for j in self.urdf.children(l)]
        return out

    def _mjcf(self):
        s, sc = self.settings, self.scene
        assets_el = ET.Element("asset")
        robot = build_body_tree(self.urdf, assets_el, GeomStyle(ROBOT_CONTYPE, ROBOT_CONAFFINITY))
        arm = set(self.body_joints)
        for body in robot.iter("body"):
            body.set("gravcomp", "1")
            name = body.get("name")
            if name is not None and name in CAMERA_LINKS.values():
                # MuJoCo cameras look along their -z with +y up; the optical frame has +z
                # forward and +y down: a half turn about x.
                fovy = math.degrees(2 * math.atan(ARMAR_WIDE["height"] / 2 / ARMAR_WIDE["fy"]))
                # camera_error: the real camera turned on its mount, the body keeps the model's pose
                ET.SubElement(body, "camera", name=name.replace("_optical", ""),
                              quat=fmt(matrix_quat(self.camera_error @ np.diag([1.0, -1.0, -1.0]))),
                              fovy=f"{fovy:.6f}")
        # The head's own shell encloses the URDF's optical frames, and the torso's hull box
        # (wider than the real torso) blocks their view down onto the table: hide both from
        # the head cameras (geom group 4, off for them, on for the external pictures).
        head_links = self._subtree(HEAD_LINK) | {TORSO_LINK}
        for body in robot.iter("body"):
            if body.get("name") in head_links:
                for geom in body.findall("geom"):
                    geom.set("group", str(HEAD_GROUP))
        for joint in robot.iter("joint"):
            if joint.get("name") in arm:
                joint.set("armature", fmt([ARM_ARMATURE]))
        actuators = []
        for name in self.body_joints:
            j = self.urdf.joint(name)
            actuators.append(ET.Element("position", name=name, joint=name, kp=fmt([s.arm_kp]), kv=fmt([s.arm_kv]),
                                        ctrlrange=fmt([j.lower - 0.2, j.upper + 0.2]),
                                        forcerange=fmt([-s.arm_max_torque, s.arm_max_torque])))
        actuators += hand_actuators(self.urdf, self.hand_dofs, s)
        assets: Dict[str, bytes] = {}
        obj_assets, obj_body = "", ""
        if self.obj is not None:
            obj_assets, obj_body, assets = self.obj.mjcf("object")
        tsize, tpose = sc.table
        hip = np.array([0.0, 0.158, 0.89])
        target = np.array([*sc.object_xy, sc.table_top_height])
        xml = f"""<mujoco model="armar3b_sim">
<compiler angle="radian" autolimits="true"/>
{s.option_xml()}
{VISUAL_XML}
{s.defaults_xml()}
<asset>{to_xml(list(assets_el))}{obj_assets}
<texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.55 0.58" rgb2="0.45 0.45 0.48" width="256" height="256"/>
<material name="floor" texture="grid" texrepeat="8 8"/></asset>
<worldbody>
<light pos="0.6 0.2 2.6" dir="-0.2 0.3 -1" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
<light pos="-0.8 1.6 2.2" dir="0.3 -0.4 -1" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
<geom name="floor" type="plane" size="3 3 0.1" material="floor" contype="{WORLD_CONTYPE}" conaffinity="{WORLD_CONAFFINITY}"/>
<geom name="table" type="box" size="{fmt(np.asarray(tsize) / 2)}" pos="{fmt(tpose[:3, 3])}" quat="{fmt(matrix_quat(tpose[:3, :3]))}" rgba="0.62 0.5 0.38 1"
      contype="{WORLD_CONTYPE}" conaffinity="{WORLD_CONAFFINITY}"/>
<camera name="external" mode="targetbody" target="external_target" pos="{fmt(target + [0.75, 0.3, 0.35])}"/>
<body name="external_target" pos="{fmt(target + 0.3 * (hip - target) + [0, 0, 0.08])}"/>
{to_xml([robot])}
{obj_body}
</worldbody>
<equality>{to_xml(mimic_equalities(self.urdf))}</equality>
<actuator>{to_xml(actuators)}</actuator>
</mujoco>"""
        return xml, assets

    # -- simulator-only set-up and ground truth ----------------------------------------------

    def reset(self, object_pose=None, q0: Optional[Mapping[str, float]] = None, settle: float = 0.3) -> None:
        """Back to time 0: joints at ``q0`` (model angles by name; default arm zero, head from
        the scene), hand open, the object at ``object_pose`` (default the scene's), then
        ``settle`` s of physics so the object rests on the table."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        q = {j: 0.0 for j in self.body_joints}
        q.update(zip(self._chains["head"], self.scene.head_q))
        if q0:
            unknown = set(q0) - set(q)
            if unknown:
                raise ValueError(f"q0: unknown joints {sorted(unknown)}")
            q.update(q0)
        self.teleport(q)
        if self.obj is not None:
            self.set_object_pose(self.scene.object_pose() if object_pose is None else object_pose)
        self._hand_goal = np.zeros(len(self.hand_dofs))
        self._hand_cmd = np.zeros(len(self.hand_dofs))
        d.ctrl[self._hand_act] = 0.0
        mujoco.mj_forward(m, d)
        if settle > 0:
            self.wait(settle)

    def teleport(self, q: Mapping[str, float]) -> None:
        """Put body joints at model angles ``q`` (by name) at once, commands included."""
        if not hasattr(self, "_cmd"):
            self._cmd = np.zeros(len(self.body_joints))
        for name, v in q.items():
            i = self.body_joints.index(name)
            self._cmd[i] = float(v)
            self.data.qpos[self._body_qadr[i]] = float(v) + self.joint_offsets[i]
            self.data.qvel[self._body_vadr[i]] = 0.0
        self.data.ctrl[self._body_act] = self._cmd + self.joint_offsets
        self._traj_start = self._cmd.copy()
        self._traj_goal = self._cmd.copy()
        self._traj_t0 = np.zeros(len(self._cmd))
        self._traj_t1 = np.zeros(len(self._cmd))
        mujoco.mj_forward(self.model, self.data)

    def set_object_pose(self, pose) -> None:
        T = np.asarray(pose, dtype=float)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ValueError(f"set_object_pose: pose must be a finite (4, 4) matrix, got {T.shape}")
        if self.obj is None:
            raise ValueError("set_object_pose: this simulation has no object")
        a = self._obj_qadr
        self.data.qpos[a:a + 3] = T[:3, 3]
        self.data.qpos[a + 3:a + 7] = matrix_quat(T[:3, :3])
        self.data.qvel[self.model.jnt_dofadr[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, "object_free")]:][:6] = 0
        mujoco.mj_forward(self.model, self.data)

    def settle_object(self, max_seconds: float = 5.0, speed: float = 1e-3) -> np.ndarray:
        """Run physics until the object is at rest (linear speed below ``speed`` m/s for 0.2 s)
        or ``max_seconds`` passed; its pose then (a stable resting pose for its placement)."""
        if self.obj is None:
            raise ValueError("settle_object: this simulation has no object")
        dof = self.model.jnt_dofadr[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, "object_free")]
        still, t_end = 0.0, self.data.time + max_seconds
        while self.data.time < t_end and still < 0.2:
            self.wait(0.05)
            moving = np.linalg.norm(self.data.qvel[dof:dof + 3]) > speed or np.linalg.norm(self.data.qvel[dof + 3:dof + 6]) > 0.01
            still = 0.0 if moving else still + 0.05
        return self.object_pose()

    def object_pose(self) -> np.ndarray:
        """Ground truth (4, 4) pose of the object frame in the robot frame."""
        if self.obj is None:
            raise ValueError("object_pose: this simulation has no object")
        return _pose(self.data.xpos[self._obj_body], self.data.xmat[self._obj_body])

    def hand_pose(self) -> np.ndarray:
        """Ground truth (4, 4) pose of the hand base in the robot frame (with the calibration
        error, unlike the model's forward kinematics of ``joint_state``)."""
        return _pose(self.data.xpos[self._hand_body], self.data.xmat[self._hand_body])

    def object_contacts(self) -> Tuple[str, ...]:
        """Hand parts (thumb, index, middle, ring, pinky, palm) touching the object now."""
        if self.obj is None:
            return ()
        return parts_touching(self.model, self.data, self._obj_body, self._finger_of_body)

    @property
    def object_mass(self) -> float:
        if self.obj is None:
            raise ValueError("object_mass: this simulation has no object")
        return float(self.model.body_subtreemass[self._obj_body])

    def push_object(self, force, seconds: float) -> None:
        """Apply ``force`` (3,) N at the object's centre of mass for ``seconds`` (the robot's
        commands go on), then remove it."""
        f = np.asarray(force, dtype=float)
        if f.shape != (3,) or not np.all(np.isfinite(f)):
            raise ValueError(f"push_object: force must be a finite (3,) vector in N, got {f.shape}")
        self.data.xfrc_applied[self._obj_body, :3] = f
        try:
            self.wait(seconds)
        finally:
            self.data.xfrc_applied[self._obj_body] = 0.0

    def robot_touches_table(self) -> bool:
        m, d = self.model, self.data
        for c in d.contact[: d.ncon]:
            if self._table_geom in (c.geom1, c.geom2):
                other = c.geom2 if c.geom1 == self._table_geom else c.geom1
                if m.geom_contype[other] == ROBOT_CONTYPE:
                    return True
        return False

    def picture(self, camera: str = "external", width: int = 640, height: int = 480) -> np.ndarray:
        """(height, width, 3) uint8 RGB from a named MJCF camera (default the external one)."""
        key = (int(height), int(width))
        if key not in self._renderers:
            self._renderers[key] = mujoco.Renderer(self.model, *key)
        r = self._renderers[key]
        option = mujoco.MjvOption()
        option.geomgroup[HEAD_GROUP] = 0 if camera in {c.replace("_optical", "") for c in CAMERA_LINKS.values()} else 1
        r.update_scene(self.data, camera=camera, scene_option=option)
        return r.render().copy()

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    # -- the ArmarDriver protocol -----------------------------------------------------------

    def joint_names(self, chain: str) -> Tuple[str, ...]:
        if chain not in CHAINS:
            raise ValueError(f"joint_names: chain must be one of {CHAINS}, got {chain!r}")
        return tuple(self._chains[chain])

    def joint_state(self) -> JointState:
        d = self.data
        return JointState(tuple(self.body_joints), d.qpos[self._body_qadr] - self.joint_offsets,
                          d.qvel[self._body_vadr].copy(), float(d.time))

    def move_joints(self, targets: Mapping[str, float], duration: float) -> None:
        duration = check_duration(duration)
        now = self.data.time
        current = self._command_at(now)
        for name, v in targets.items():
            if name not in self.body_joints:
                raise ValueError(f"move_joints: unknown joint {name!r}; joints: {self.body_joints}")
            v = float(v)
            if not np.isfinite(v):
                raise ValueError(f"move_joints: target of {name} is not finite")
            j = self.urdf.joint(name)
            i = self.body_joints.index(name)
            # each joint follows its own latest command; joints not named keep theirs
            self._traj_start[i], self._traj_goal[i] = current[i], min(max(v, j.lower), j.upper)
            self._traj_t0[i], self._traj_t1[i] = now, now + duration

    def hand_dof_names(self) -> Tuple[str, ...]:
        return tuple(self.hand_dofs)

    def command_hand(self, targets: Mapping[str, float], max_effort) -> None:
        effort = np.broadcast_to(np.asarray(max_effort, dtype=float), (len(self.hand_dofs),))
        if np.any(~np.isfinite(effort)) or np.any(effort <= 0) or np.any(effort > self.settings.hand_max_torque + 1e-12):
            raise ValueError(f"command_hand: max_effort must be in (0, {self.settings.hand_max_torque}] N m, got {max_effort!r}")
        for name, v in targets.items():
            if name not in self.hand_dofs:
                raise ValueError(f"command_hand: unknown hand DoF {name!r}; DoFs: {self.hand_dofs}")
            lo, hi = self.model.actuator_ctrlrange[self._hand_act[self.hand_dofs.index(name)]]
            self._hand_goal[self.hand_dofs.index(name)] = min(max(float(v), lo), hi)
        self.model.actuator_forcerange[self._hand_act, 0] = -effort
        self.model.actuator_forcerange[self._hand_act, 1] = effort

    def hand_state(self) -> HandState:
        d = self.data
        return HandState(tuple(self.hand_dofs), d.qpos[self._hand_qadr].copy(), d.actuator_force[self._hand_act].copy(),
                         float(d.time))

    def stereo_camera(self) -> StereoCamera:
        """The head cameras with their current poses (what the calibrated head reports)."""
        cams = {k: PinholeCamera(**ARMAR_WIDE, pose=_pose(self.data.xpos[b], self.data.xmat[b]))
                for k, b in self._cam_body.items()}
        return StereoCamera(left=cams["left"], right=cams["right"])

    def stereo_images(self) -> StereoImages:
        w, h = ARMAR_WIDE["width"], ARMAR_WIDE["height"]
        left, right = (self._noisy(self.picture(CAMERA_LINKS[k].replace("_optical", ""), w, h))
                       for k in ("left", "right"))
        return StereoImages(left, right, self.stereo_camera(), float(self.data.time))

    def _noisy(self, image: np.ndarray) -> np.ndarray:
        if self.image_noise_std <= 0:
            return image
        noise = self._noise.normal(0.0, self.image_noise_std, image.shape)
        return np.clip(np.rint(image + noise), 0, 255).astype(np.uint8)

    def time(self) -> float:
        return float(self.data.time)

    def wait(self, seconds: float) -> None:
        seconds = float(seconds)
        if not np.isfinite(seconds) or seconds < 0:
            raise ValueError(f"wait: seconds must be finite and >= 0, got {seconds!r}")
        m, d = self.model, self.data
        dt = m.opt.timestep
        step = self.hand_speed * dt
        for _ in range(int(round(seconds / dt))):
            d.ctrl[self._body_act] = self._command_at(d.time) + self.joint_offsets
            self._hand_cmd += np.clip(self._hand_goal - self._hand_cmd, -step, step)
            d.ctrl[self._hand_act] = self._hand_cmd
            mujoco.mj_step(m, d)

    def _command_at(self, t: float) -> np.ndarray:
        span = self._traj_t1 - self._traj_t0
        s = np.where(span > 0, _smoothstep((t - self._traj_t0) / np.where(span > 0, span, 1.0)), 1.0)
        self._cmd = self._traj_start + (self._traj_goal - self._traj_start) * s
        return self._cmd

    # -- calibration ------------------------------------------------------------------------

    def typical_hand_error(self, robot_model, q_model: Mapping[str, float]) -> float:
        """Distance (m) between where the model puts the hand base for the model angles
        ``q_model`` and where the offset joints put it (forward kinematics of both)."""
        full = robot_model.neutral()
        true = full.copy()
        for name, v in q_model.items():
            i = robot_model.joint_names.index(name)
            full[i] = v
            true[i] = v + self.joint_offsets[self.body_joints.index(name)]
        return float(np.linalg.norm(robot_model.fk(full, HAND_ROOT)[:3, 3] - robot_model.fk(true, HAND_ROOT)[:3, 3]))


__all__ = ["SimulatedArmar", "DEFAULT_JOINT_OFFSET_STD", "REALISTIC_ERRORS"]
