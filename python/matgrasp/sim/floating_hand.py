"""The floating-hand rig: the planned hand alone, placed at a grasp pose, closed, lifted and
shaken, to test planned grasps physically without an arm.

The hand base is a free body welded (equality) to a mocap body that moves kinematically. It is
not a child of the mocap body: MuJoCo gives bodies fixed to a mocap body zero velocity in the
contact model, so friction would hold the object still in the world while the fingers slid
past it (measured: 0 of 176 bottle grasps "held" that way).

Sequence of one trial (after DexGraspBench's pre-grasp -> grasp -> squeeze, and its external
force test): gravity off, the fingers go from open to the planned joint values plus a squeeze
in ``close_time``, settle; gravity on; lift ``lift`` m along world +z in ``lift_time``; hold;
then, recorded separately, a force of m g along +-x, +-y, +-z for ``shake_time`` each.

With a table (``FloatingHandRig(..., table=scene.table)``), ``approach_trial`` runs a grasp the
way the arm executes it: the object rests on the table under gravity, the hand comes in along
its approach from the pre-grasp in its approach posture, closes, lifts; the object may be
pushed over or away on the way in, as on the robot.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Optional

import numpy as np

from matgrasp.resources import data_dir
from matgrasp.sim._mujoco import mujoco
from matgrasp.planning.hand import SQUEEZE, closing_targets
from matgrasp.sim.hand_mjcf import hand_actuators, hand_parts, parts_touching, to_xml, use_planner_hulls
from matgrasp.sim.objects import SimObject
from matgrasp.sim.physics import (ROBOT_CONAFFINITY, ROBOT_CONTYPE, VISUAL_XML, WORLD_CONAFFINITY, WORLD_CONTYPE,
                                  PhysicsSettings)
from matgrasp.sim.urdf_mjcf import (RESERVED_BODY_NAMES, GeomStyle, body_names, build_body_tree, matrix_quat,
                                   mimic_equalities, read_urdf)


@dataclasses.dataclass
class HoldResult:
    """What happened to one grasp on the rig. Distances in metres."""

    held: bool                 # rose >= min_rise with the hand and moved < max_slip relative to it
    rise: float                # object's rise during lift + hold
    slip: float                # object's displacement relative to the hand during lift + hold
    closing_shift: float       # object's displacement in the world while the fingers closed
    fingers_in_contact: tuple  # hand parts touching the object at the end of the hold
    shake_held: Optional[bool] # stayed within max_slip of the hand under m g along 6 directions
    shake_slip: float          # largest displacement relative to the hand during the shake
    reason: str                # "held", "no_contact", "dropped", "slipped", "knocked_away"
    held_load: float = float("nan")  # approach_trial with ``load``: the extra weight (kg) still held


@dataclasses.dataclass
class ForceResult:
    """DexGraspBench's six-force test of one grasp: how far the object moved (m) and turned
    (degrees) relative to the hand under each force, +x, -x, +y, -y, +z, -z in turn."""

    moved: tuple
    turned: tuple
    fingers_in_contact: tuple  # hand parts touching the object after closing (the first time)

    def held(self, max_move: float = 0.05, max_turn: float = 15.0) -> bool:
        """Under every force the object moved less than ``max_move`` and turned less than
        ``max_turn`` (DexGraspBench's trans_thre 0.05 m and angle_thre 15 degrees)."""
        return max(self.moved) < max_move and max(self.turned) < max_turn


def _pose_qpos(pose):
    return np.concatenate([pose[:3, 3], matrix_quat(pose[:3, :3])])


class FloatingHandRig:
    """One object (free) and the free-floating hand, compiled once; ``trial`` resets and runs
    one grasp. ``hand`` names a URDF in data/hands, is a path, or a HandModel loaded with a
    hand file; ``table``: (size (3,), pose
    (4, 4)) of a table box (Scene.table) for ``approach_trial``, or None."""

    def __init__(self, obj: SimObject, hand="armar3_right", settings: PhysicsSettings = PhysicsSettings(),
                 table=None):
        self.urdf, max_effort = _hand_urdf(hand)
        self.settings = settings
        self.obj = obj
        self.dofs = [j.name for j in self.urdf.actuated_joints()]
        assets = _Assets()
        # the rig's own bodies keep their names; a hand link named as one of them (or "world",
        # MuJoCo's) gets another body name (body_names)
        reserved = RESERVED_BODY_NAMES + ("hand_mocap", "object")
        self._body_of_link = body_names(self.urdf, reserved=reserved)
        root = self._body_of_link[self.urdf.root]
        hand_body = build_body_tree(self.urdf, assets.el, GeomStyle(ROBOT_CONTYPE, ROBOT_CONAFFINITY),
                                    reserved=reserved)
        # The base is the rig's handle, welded to the mocap body: it weighs the rig's 0.3 kg
        # whatever the URDF's root link says (MuJoCo takes one <inertial> per body; the root's
        # mass only sets how softly the weld holds, and the rig's numbers were measured with
        # 0.3 kg), so a hand behaves the same with or without a root <inertial>.
        for urdf_inertial in hand_body.findall("inertial"):
            hand_body.remove(urdf_inertial)
        hand_body.insert(0, _el("freejoint", name="hand_free"))
        hand_body.insert(1, _el("inertial", pos="0 0 0.03", mass="0.3", diaginertia="4e-4 4e-4 4e-4"))
        obj_assets, obj_body, self.assets = obj.mjcf("object")
        table_xml = ""
        if table is not None:
            size, tpose = np.asarray(table[0], dtype=float), np.asarray(table[1], dtype=float)
            table_xml = (f'<geom name="table" type="box" size="{" ".join(f"{v:.9g}" for v in size / 2)}" '
                         f'pos="{" ".join(f"{v:.9g}" for v in tpose[:3, 3])}" '
                         f'quat="{" ".join(f"{v:.9g}" for v in matrix_quat(tpose[:3, :3]))}" '
                         f'contype="{WORLD_CONTYPE}" conaffinity="{WORLD_CONAFFINITY}"/>')
        self.has_table = table is not None
        xml = f"""<mujoco model="floating_hand">
<compiler angle="radian" autolimits="true"/>
{settings.option_xml()}
{VISUAL_XML}
{settings.defaults_xml()}
<asset>{to_xml(list(assets.el))}{obj_assets}</asset>
<worldbody>
<light pos="0.3 -0.3 1.0" dir="-0.3 0.3 -1" diffuse="0.7 0.7 0.7"/>
{table_xml}
<body name="hand_mocap" mocap="true"/>
{to_xml([hand_body])}
{obj_body}
</worldbody>
<equality><weld name="hand_weld" body1="hand_mocap" body2="{root}" solref="0.01 1"/>{to_xml(mimic_equalities(self.urdf))}</equality>
<actuator>{to_xml(hand_actuators(self.urdf, self.dofs, settings, max_effort=max_effort))}</actuator>
</mujoco>"""
        self.xml = xml
        self.model = mujoco.MjModel.from_xml_string(xml, self.assets)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._obj_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "object")
        self._hand_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, root)
        self._obj_qadr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "object_free")]
        self._hand_qadr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "hand_free")]
        self._dof_qadr = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, d)] for d in self.dofs])
        parts = hand_parts(self.urdf)
        self._body_finger = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body): parts[link]
                             for link, body in self._body_of_link.items()}
        self.mass = float(m.body_subtreemass[self._obj_body])
        self._renderer: Any = None                   # mujoco.Renderer of ``picture`` (made on first use)
        self._renderer_key: Optional[tuple] = None   # its (height, width)

    # -- state queries --------------------------------------------------------------------

    def picture(self, width: int = 480, height: int = 360, distance: float = 0.5, azimuth: float = 135.0,
                elevation: float = -25.0, lookat=None) -> np.ndarray:
        """(height, width, 3) uint8 RGB of the scene now, from a camera ``distance`` m from
        ``lookat`` (3,) (default: the object where it is now) looking at it (azimuth and
        elevation in degrees, MuJoCo's free camera)."""
        key = (int(height), int(width))
        if self._renderer_key != key:
            self.close()
            self._renderer = mujoco.Renderer(self.model, *key)
            self._renderer_key = key
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        cam.lookat[:] = self.data.xpos[self._obj_body] if lookat is None else np.asarray(lookat, dtype=float)
        cam.distance, cam.azimuth, cam.elevation = distance, azimuth, elevation
        self._renderer.update_scene(self.data, camera=cam)
        return self._renderer.render().copy()

    def close(self) -> None:
        """Frees the renderer of ``picture`` (if one was made)."""
        if self._renderer is not None:
            self._renderer.close()
        self._renderer, self._renderer_key = None, None

    def object_pose(self) -> np.ndarray:
        d = self.data
        t = np.eye(4)
        t[:3, :3] = d.xmat[self._obj_body].reshape(3, 3)
        t[:3, 3] = d.xpos[self._obj_body]
        return t

    def hand_pose(self) -> np.ndarray:
        d = self.data
        t = np.eye(4)
        t[:3, :3] = d.xmat[self._hand_body].reshape(3, 3)
        t[:3, 3] = d.xpos[self._hand_body]
        return t

    def fingers_in_contact(self) -> tuple:
        """Hand parts (thumb, index, ..., palm) touching the object now."""
        return parts_touching(self.model, self.data, self._obj_body, self._body_finger)

    def closed_contacts(self, grasp_pose, joint_values, squeeze: float = SQUEEZE, close_time: float = 0.5,
                        settle_time: float = 0.5, open_by: Optional[float] = None):
        """Close one grasp as ``force_test`` does (gravity off, with the squeeze) and return the
        simulator's contacts between the hand and the object then: (points (C, 3), unit normals
        (C, 3) pointing into the object), in the object's frame, one row per MuJoCo contact
        (not clustered). What the planner's contacts can be compared with: after the squeeze
        physics often touches where first touch did not (docs/hands.md)."""
        self._close(grasp_pose, joint_values, squeeze, close_time, settle_time, open_by=open_by)
        m, d = self.model, self.data
        to_object = np.linalg.inv(self.object_pose())
        points, normals = [], []
        for con in d.contact[:d.ncon]:
            first, second = int(m.geom_bodyid[con.geom1]), int(m.geom_bodyid[con.geom2])
            other = second if first == self._obj_body else first if second == self._obj_body else None
            if other not in self._body_finger:
                continue  # not between the object and the hand (the table is the world's)
            n = np.array(con.frame[:3])  # MuJoCo: from geom1 toward geom2
            if first == self._obj_body:
                n = -n
            points.append(to_object[:3, :3] @ con.pos + to_object[:3, 3])
            normals.append(to_object[:3, :3] @ n)
        return np.reshape(points, (-1, 3)), np.reshape(normals, (-1, 3))

    def _object_in_hand(self) -> np.ndarray:
        return np.linalg.solve(self.hand_pose(), self.object_pose())[:3, 3]

    def _run(self, seconds: float, mocap_from=None, mocap_to=None, ctrl_from=None, ctrl_to=None, smooth=True):
        n = max(1, int(round(seconds / self.model.opt.timestep)))
        for i in range(n):
            s = (i + 1) / n
            if mocap_to is not None:
                f = (3 * s * s - 2 * s ** 3) if smooth else s
                self.data.mocap_pos[0] = mocap_from + (mocap_to - mocap_from) * f
            if ctrl_to is not None:
                self.data.ctrl[:] = ctrl_from + (ctrl_to - ctrl_from) * s
            mujoco.mj_step(self.model, self.data)

    # -- one trial ------------------------------------------------------------------------

    def _close(self, grasp_pose, joint_values, squeeze, close_time, settle_time, on_stage=None,
               open_by: Optional[float] = None) -> float:
        """Reset, place the hand at ``grasp_pose`` around the object (gravity off), close to
        ``joint_values`` plus ``squeeze`` and settle; returns how far the object moved meanwhile.
        The fingers start open (every DoF at 0), or with ``open_by`` (rad) at a pre-grasp: each
        finger DoF that much short of its planned value (not past open), as DexGraspBench's
        ``pregrasp_qpos`` puts every contact a margin off the surface before closing."""
        pose = np.asarray(grasp_pose, dtype=float)
        q = np.asarray(joint_values, dtype=float)
        if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
            raise ValueError(f"trial: grasp_pose must be a finite (4, 4) matrix, got shape {pose.shape}")
        if q.shape != (len(self.dofs),):
            raise ValueError(f"trial: joint_values must have shape ({len(self.dofs)},), got {q.shape}")
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        m.opt.gravity[:] = 0.0
        d.qpos[self._obj_qadr:self._obj_qadr + 7] = [0, 0, 0, 1, 0, 0, 0]
        d.qpos[self._hand_qadr:self._hand_qadr + 7] = _pose_qpos(pose)
        d.mocap_pos[0] = pose[:3, 3]
        d.mocap_quat[0] = matrix_quat(pose[:3, :3])
        lo, hi = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
        target = closing_targets(q, self.dofs, squeeze, lo, hi)
        begin = np.zeros(m.nu)
        if open_by is not None:
            if not (np.isfinite(open_by) and open_by >= 0):
                raise ValueError(f"trial: open_by must be >= 0 rad, got {open_by!r}")
            fingers = np.array([n != "palm_flexion" for n in self.dofs])
            begin = np.where(fingers, np.clip(q - open_by, np.minimum(0.0, q), np.maximum(0.0, q)), q)
            d.qpos[self._dof_qadr] = begin
        mujoco.mj_forward(m, d)
        if on_stage:
            on_stage("grasp")
        start = self.object_pose()[:3, 3].copy()
        self._run(close_time, ctrl_from=begin, ctrl_to=target)
        self._run(settle_time)
        if on_stage:
            on_stage("closed")
        return float(np.linalg.norm(self.object_pose()[:3, 3] - start))

    def force_test(self, grasp_pose, joint_values, squeeze: float = SQUEEZE, force_per_kg: float = 10.0,
                   force_time: float = 2.0, close_time: float = 0.5, settle_time: float = 0.5,
                   open_by: Optional[float] = None) -> ForceResult:
        """DexGraspBench's force-closure test of one grasp (its ``fc_mocap`` evaluator and
        ``config/task/eval.yaml``, read in Mingrui-Yu/DexGraspBench): for each of the six
        directions +-x, +-y, +-z the rig is reset, the hand closed with the squeeze (gravity off,
        as in ``trial``), then an external force of ``force_per_kg`` N per kg of the object's
        mass (10: about m g; DexGraspBench writes ``10 * direction * obj_mass``) pushes the
        object for ``force_time`` s. Records the object's displacement and turn relative to
        the hand under each. DexGraspBench fixes every object's mass at 0.1 kg; here each keeps
        its own (``self.mass``), so the test is as hard as its weight makes it."""
        moved, turned = [], []
        touching: Optional[tuple] = None
        for axis, sign in ((0, 1), (0, -1), (1, 1), (1, -1), (2, 1), (2, -1)):
            self._close(grasp_pose, joint_values, squeeze, close_time, settle_time, open_by=open_by)
            if touching is None:
                touching = self.fingers_in_contact()
            start = np.linalg.solve(self.hand_pose(), self.object_pose())
            f = np.zeros(6)
            f[axis] = sign * force_per_kg * self.mass
            self.data.xfrc_applied[self._obj_body] = f
            self._run(force_time)
            self.data.xfrc_applied[self._obj_body] = 0.0
            end = np.linalg.solve(self.hand_pose(), self.object_pose())
            moved.append(float(np.linalg.norm(end[:3, 3] - start[:3, 3])))
            cos = (np.trace(start[:3, :3].T @ end[:3, :3]) - 1.0) / 2.0
            turned.append(float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))))
        return ForceResult(tuple(moved), tuple(turned), touching or ())

    def trial(self, grasp_pose, joint_values, squeeze: float = SQUEEZE, close_time: float = 0.5,
              settle_time: float = 0.5, lift: float = 0.10, lift_time: float = 1.0, hold_time: float = 1.0,
              shake_time: float = 0.5, min_rise: float = 0.08, max_slip: float = 0.02, shake: bool = True,
              on_stage=None, open_by: Optional[float] = None) -> HoldResult:
        """Run one grasp: ``grasp_pose`` (4, 4) hand base in the object frame (the object
        starts at the world origin), ``joint_values`` (D,) the planned closed DoFs, ``squeeze``
        rad added to every finger DoF (clipped to its limit). DoFs in ``self.dofs`` order (the
        URDF's, which is HandModel.dof_names' and GraspSet.dof_names'). ``on_stage(name)`` is called at
        "grasp", "closed" and "lifted" (for pictures)."""
        closing_shift = self._close(grasp_pose, joint_values, squeeze, close_time, settle_time, on_stage,
                                    open_by=open_by)
        m, d = self.model, self.data
        m.opt.gravity[:] = (0, 0, -9.81)
        held, reason, rise, slip, end_touch, in_hand0 = self._lift_and_judge(
            closing_shift, lift, lift_time, hold_time, min_rise, max_slip, on_stage)
        shake_held, shake_slip = None, float("nan")
        if shake and held:
            shake_slip = 0.0
            for axis in range(6):
                f = np.zeros(6)
                f[axis % 3] = (1 if axis < 3 else -1) * self.mass * 9.81
                d.xfrc_applied[self._obj_body] = f
                self._run(shake_time)
                shake_slip = max(shake_slip, float(np.linalg.norm(self._object_in_hand() - in_hand0)))
            d.xfrc_applied[self._obj_body] = 0.0
            shake_held = shake_slip < max_slip
        return HoldResult(bool(held), rise, slip, closing_shift, end_touch, shake_held, shake_slip, reason)


    def _lift_and_judge(self, closing_shift, lift, lift_time, hold_time, min_rise, max_slip, on_stage):
        """Lift the closed hand ``lift`` m in ``lift_time`` s, hold ``hold_time`` s, and judge:
        (held, reason, rise m, slip m, fingers touching at the end, the object in the hand's
        frame before the lift)."""
        d = self.data
        touching = self.fingers_in_contact()
        in_hand0 = self._object_in_hand()
        z0 = self.object_pose()[2, 3]
        p0 = d.mocap_pos[0].copy()
        self._run(lift_time, mocap_from=p0, mocap_to=p0 + [0, 0, lift])
        self._run(hold_time)
        if on_stage:
            on_stage("lifted")
        rise = float(self.object_pose()[2, 3] - z0)
        slip = float(np.linalg.norm(self._object_in_hand() - in_hand0))
        end_touch = self.fingers_in_contact()
        held, reason = _outcome(rise, slip, closing_shift, touching, end_touch, min_rise, max_slip)
        return held, reason, rise, slip, end_touch, in_hand0

    def settle(self, object_pose, seconds: float = 1.0) -> np.ndarray:
        """Where the object comes to rest on the table from ``object_pose`` (4, 4), under
        gravity, with the hand 1 m above the table out of the way (needs the table)."""
        if not self.has_table:
            raise ValueError("settle: this rig has no table (FloatingHandRig(..., table=scene.table))")
        T = np.asarray(object_pose, dtype=float)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ValueError(f"settle: object_pose must be a finite (4, 4) matrix, got shape {T.shape}")
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        m.opt.gravity[:] = (0, 0, -9.81)
        away = np.eye(4)
        away[:3, 3] = T[:3, 3] + [0.0, 0.0, 1.0]
        d.qpos[self._obj_qadr:self._obj_qadr + 7] = _pose_qpos(T)
        d.qpos[self._hand_qadr:self._hand_qadr + 7] = _pose_qpos(away)
        d.mocap_pos[0] = away[:3, 3]
        d.mocap_quat[0] = [1.0, 0.0, 0.0, 0.0]
        mujoco.mj_forward(m, d)
        self._run(seconds)
        return self.object_pose()

    def approach_trial(self, object_pose, pregrasp_pose, grasp_pose, approach_values, joint_values,
                       squeeze: float = SQUEEZE, settle_time: float = 0.3, approach_time: float = 1.0,
                       close_time: float = 1.2, hand_speed: float = 2.0, lift: float = 0.10, lift_time: float = 1.0,
                       hold_time: float = 0.5, min_rise: float = 0.08, max_slip: float = 0.02,
                       load: float = 0.0, load_time: float = 1.0, on_stage=None) -> HoldResult:
        """Run one grasp as the arm executes it (needs the table): the object at
        ``object_pose`` (4, 4, the rig's frame: the table's) settles on the table; the hand base
        goes from ``pregrasp_pose`` to ``grasp_pose`` (4, 4 each) at constant speed with the
        DoFs at ``approach_values``, closes to ``joint_values`` plus ``squeeze``, every DoF's
        command ramped at ``hand_speed`` rad/s for ``close_time`` s (as SimulatedArmar closes
        the hand: the DoFs with less to travel arrive first, which decides what touches
        first; closing all DoFs in proportion instead lifted a box the arm then dropped),
        then lifts ``lift`` m. With ``load`` (kg), a held object is then pulled down by a
        weight growing from 0 to ``load`` g in ``load_time``; held_load is the weight it had
        when the object had slipped ``max_slip`` in the hand (``load`` if never): one trial
        tells how heavy an object the grasp holds. closing_shift is here the object's displacement
        from where it settled to where it was when the fingers had closed (the approach's push
        included). DoFs in ``self.dofs`` order. ``on_stage(name)`` is called at "approached",
        "closed" and "lifted" (for pictures)."""
        if not self.has_table:
            raise ValueError("approach_trial: this rig has no table (FloatingHandRig(..., table=scene.table))")
        poses = [np.asarray(p, dtype=float) for p in (object_pose, pregrasp_pose, grasp_pose)]
        for name, p in zip(("object_pose", "pregrasp_pose", "grasp_pose"), poses):
            if p.shape != (4, 4) or not np.all(np.isfinite(p)):
                raise ValueError(f"approach_trial: {name} must be a finite (4, 4) matrix, got shape {p.shape}")
        q_open, q = (np.asarray(v, dtype=float) for v in (approach_values, joint_values))
        for name, v in (("approach_values", q_open), ("joint_values", q)):
            if v.shape != (len(self.dofs),):
                raise ValueError(f"approach_trial: {name} must have shape ({len(self.dofs)},), got {v.shape}")
        T_obj, T_pre, T_grasp = poses
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        m.opt.gravity[:] = (0, 0, -9.81)
        d.qpos[self._obj_qadr:self._obj_qadr + 7] = _pose_qpos(T_obj)
        d.qpos[self._hand_qadr:self._hand_qadr + 7] = _pose_qpos(T_pre)
        d.qpos[self._dof_qadr] = q_open
        d.mocap_pos[0] = T_pre[:3, 3]
        d.mocap_quat[0] = matrix_quat(T_grasp[:3, :3])
        d.ctrl[:] = q_open
        mujoco.mj_forward(m, d)
        self._run(settle_time)
        start = self.object_pose()[:3, 3].copy()
        self._run(approach_time, mocap_from=T_pre[:3, 3].copy(), mocap_to=T_grasp[:3, 3].copy(), smooth=False)
        if on_stage:
            on_stage("approached")
        lo, hi = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
        target = closing_targets(q, self.dofs, squeeze, lo, hi)
        step = hand_speed * m.opt.timestep
        cmd = q_open.copy()
        for _ in range(max(1, int(round(close_time / m.opt.timestep)))):
            cmd += np.clip(target - cmd, -step, step)
            d.ctrl[:] = cmd
            mujoco.mj_step(m, d)
        closing_shift = float(np.linalg.norm(self.object_pose()[:3, 3] - start))
        if on_stage:
            on_stage("closed")
        held, reason, rise, slip, end_touch, in_hand0 = self._lift_and_judge(
            closing_shift, lift, lift_time, hold_time, min_rise, max_slip, on_stage)
        held_load = float("nan")
        if held and load > 0:
            held_load = load
            n = max(1, int(round(load_time / m.opt.timestep)))
            for i in range(n):
                d.xfrc_applied[self._obj_body, 2] = -9.81 * load * (i + 1) / n
                mujoco.mj_step(m, d)
                if i % 10 == 0 and np.linalg.norm(self._object_in_hand() - in_hand0) > max_slip:
                    held_load = load * i / n
                    break
            d.xfrc_applied[self._obj_body] = 0.0
        return HoldResult(bool(held), rise, slip, closing_shift, end_touch, None, float("nan"), reason, held_load)


def _hand_urdf(hand):
    """(UrdfModel the rig simulates, its hand file's max_effort or None): a URDF path, a bundled
    hand by name, or a HandModel loaded with a hand file (load_hand(path, config=...)); a hand
    with a hand file (a bundled one such as allegro_right, or the HandModel's) is simulated as
    load_hand rewrites it (held joints fixed, +q closing, mesh paths resolved), so the rig's
    DoFs are the planner's. Mesh collisions are simulated as the planner's convex hulls
    (``use_planner_hulls``), so a hand given by its URDF alone is loaded with load_hand for them."""
    import os
    import tempfile
    from matgrasp.planning.hand import hand_description, load_hand
    if isinstance(hand, (str, os.PathLike)):
        hand = os.fspath(hand)
        if hand.endswith(".urdf") or not (data_dir() / "hands" / f"{hand}.toml").is_file():
            source = Path(hand if hand.endswith(".urdf") else data_dir() / "hands" / f"{hand}.urdf")
            urdf = read_urdf(source)
            meshes = [str(g.mesh) for link in urdf.links.values() for g in link.collisions if g.kind == "mesh"]
            if meshes:
                here = source.resolve().parent   # load_hand's default package_dirs, given so package:// resolves
                try:
                    model = load_hand(source, package_dirs=[here, here.parent, here.parent.parent])
                except ValueError as e:
                    unreadable = [m for m in meshes if Path(m).suffix.lower() not in MUJOCO_MESH_FORMATS]
                    if unreadable:
                        raise ValueError(f"FloatingHandRig: {source}: MuJoCo cannot read {unreadable[0]}, and the "
                                         f"planner's hull of it needs the hand to load ({e}); give the HandModel "
                                         "(load_hand(path, config=...)) instead") from None
                    # MuJoCo reads these files and collides each by its convex hull, the planner's shape
                    return urdf, None
                use_planner_hulls(urdf, model)
            return urdf, None
        name, model = hand, load_hand(hand)
        description = hand_description(model)
        assert description is not None   # a bundled hand with a hand file is loaded with it
    else:
        description = hand_description(hand)
        if description is None:
            raise ValueError(f"FloatingHandRig: hand {getattr(hand, 'name', hand)!r} was loaded without a hand file; "
                             "give its URDF path or bundled name instead")
        name, model = hand.name, hand
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, f"{name}.urdf")
        with open(path, "w") as f:
            f.write(description.normalised_urdf)
        urdf = read_urdf(path)
    use_planner_hulls(urdf, model)
    return urdf, description.max_effort


#: Mesh files MuJoCo reads itself (its mesh decoders); the planner reads any format assimp does.
MUJOCO_MESH_FORMATS = (".stl", ".obj", ".msh")


def _outcome(rise, slip, closing_shift, touching, end_touch, min_rise, max_slip):
    """(held, reason) of one trial from what was measured: rise and slip during lift and hold,
    the object's shift while closing, the hand parts touching it after closing and at the end."""
    if rise >= min_rise and slip < max_slip and len(end_touch) >= 2:
        return True, "held"
    if len(touching) == 0:
        return False, "no_contact"
    if closing_shift > max_slip and len(touching) < 2:
        return False, "knocked_away"
    return False, "dropped" if rise < min_rise else "slipped"


class _Assets:
    def __init__(self):
        import xml.etree.ElementTree as ET
        self.el = ET.Element("asset")


def _el(tag, **attrs):
    import xml.etree.ElementTree as ET
    return ET.Element(tag, **attrs)


__all__ = ["FloatingHandRig", "HoldResult"]
