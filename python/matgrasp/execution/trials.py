"""Seeded grasp trials in the simulator: placements of an object on the table, one attempt per
placement and condition, judged by ground truth. Shared by ``matgrasp execute`` and
benchmarks/bench_execution.py. This module is the one place where execution meets the
simulator: execute_grasp itself only sees the driver.

Conditions: "open_loop" (exact kinematics, no servoing), "open_loop_error" (calibration
error: joint offsets, and by default link-length, camera-mounting and image-noise errors,
``robot_errors``; no servoing), "servo_error" (calibration error, the arm's self-calibration on the wrist
marker, then visual servoing), "servo_error_uncalibrated" (the same without the
self-calibration: servoing alone, as the paper), "servo_error_perception" (as servo_error,
the object's pose from the head cameras).
"""

from __future__ import annotations

import dataclasses
import math
import time
from pathlib import Path
from typing import Any, Dict, Optional, Tuple

import numpy as np

from matgrasp.fileio import atomic_write
from matgrasp.overrides import with_overrides

from matgrasp.execution.platform import select_at_stand
from matgrasp.execution.records import AttemptRecord
from matgrasp.execution.sequence import (CHAIN, ExecutionOptions, execute_grasp, select_for_execution,
                                         selection_map)
from matgrasp.execution.servo import chain_q, move_chain

CONDITIONS = {
    "open_loop": dict(error=False, servo=False),
    "open_loop_error": dict(error=True, servo=False),
    "servo_error": dict(error=True, servo=True),
    "servo_error_uncalibrated": dict(error=True, servo=True, calibrate=False),
    # the same, with the object pose estimated from the head cameras instead of known
    "servo_error_perception": dict(error=True, servo=True, perception=True),
}
#: the paper's objects are single-coloured; yellow stays clear of the red wrist marker
OBJECT_RGBA = (0.95, 0.8, 0.1, 1.0)


@dataclasses.dataclass
class Trial:
    """One attempt: placement, condition, the execution record and the ground truth."""

    placement: int
    condition: str
    object_pose: np.ndarray
    record: AttemptRecord
    success: bool
    reason: str
    rise: float = float("nan")
    slip: float = float("nan")
    contacts: tuple = ()
    shake_held: Optional[bool] = None
    hand_error: float = float("nan")     # calibration error at the grasp (m), true vs model
    calibrated_hand_error: float = float("nan")  # the same with the self-calibration's offsets
    grasp_error: float = float("nan")    # true hand to where the grasp wants it on the true object (m)
    grasp_rotation_error: float = float("nan")  # the same for the hand's orientation (rad)
    wall_seconds: float = 0.0             # the attempt without grasp selection
    select_seconds: float = 0.0
    pose_error: float = float("nan")      # perception: estimated vs true object position (m)
    rotation_error: float = float("nan")  # perception: the same for orientation (rad, modulo symmetry)
    physics_check: str = ""               # the executed grasp's physics check: "held x of n", "not tried"
    platform_turn: float = 0.0            # the table's turn in the robot's view after its platform moved (rad)
    # select_at_stand's stands tried: turn (deg) -> (grasps selected, the first one's physics score)
    stands: Dict[float, tuple] = dataclasses.field(default_factory=dict)


def unstarted(condition: str, count: int, first: int = 0, reason: str = "no_force_closure_grasp"):
    """``count`` attempts that never started (nothing to execute: no force-closure grasp, a
    mesh refused), numbered from ``first``: failures like any other, with ``reason``."""
    return [Trial(first + i, condition, np.eye(4), AttemptRecord(), False, reason) for i in range(count)]


def object_physics(mesh, mass: Optional[float] = None, friction: Optional[float] = None) -> Dict[str, Any]:
    """sim_object's keyword arguments for an object of ``mass`` kg (as a density over the
    mesh's volume) and ``friction``; either left at sim_object's default when None."""
    physics: Dict[str, Any] = {}
    if mass is not None:
        from matgrasp.planning.mesh import as_mesh, validate_mesh
        physics["density"] = float(mass) / validate_mesh(as_mesh(mesh)).volume
    if friction is not None:
        physics["friction"] = float(friction)
    return physics


def placements(scene, n: int, seed: int, jitter: float = 0.05, placement=None):
    """n object poses on the scene's table: the scene's spot +- ``jitter`` m in x and y,
    a uniform random yaw; seeded; resting as ``placement`` says (a
    matgrasp.execution.placement.Placement; None: the object frame on the table top).
    (run_trials lets each come to rest before using it.)"""
    rng = np.random.default_rng(seed)
    x0, y0 = scene.object_xy
    out = []
    for _ in range(n):
        dx, dy = rng.uniform(-jitter, jitter, 2)
        xy, yaw = (x0 + dx, y0 + dy), float(rng.uniform(-math.pi, math.pi))
        out.append(scene.object_pose(xy=xy, yaw=yaw) if placement is None else
                   placement.object_pose(xy, yaw, scene.table_top_height))
    return out


def check_support(grasp_set, placement) -> None:
    """Warns when the grasps were planned for another table plane than the placement's (or for
    none): their hands may then reach under the table or miss grasps that clear it. A plane
    raised by up to 5 cm (a clearance, as plan_for_placement keeps) counts as the same."""
    import warnings
    planned = (grasp_set.info.get("parameters") or {}).get("support")
    want = np.r_[placement.pose.normal, placement.pose.offset]
    if planned is None or np.degrees(np.arccos(np.clip(np.dot(planned[:3], want[:3]), -1, 1))) > 1.0 \
            or not (-1e-3 <= planned[3] - want[3] <= 0.05):
        warnings.warn(f"run_trials: the grasps were planned for support {planned}, the object is placed on "
                      f"{np.round(want, 4).tolist()} ({placement!r}); plan with plan_grasps(mesh, support=placement.pose)",
                      stacklevel=3)


@dataclasses.dataclass(frozen=True)
class TrialOptions:
    """What run_trials tries, on what world.

    trials: seeded placements (>= 1), numbered from ``first`` (attempts of one object over
    several resting poses are numbered on), each tried in every one of ``conditions``
    (CONDITIONS). shake: after a lift, shake the hand (HoldMonitor.shake) to judge how well it
    holds. joint_offset_std (rad): the calibration error's joint offsets (default
    DEFAULT_JOINT_OFFSET_STD); robot_errors: in the conditions with a calibration error, the
    errors besides the joint offsets (SimulatedArmar's link_error_std, camera_error_std,
    image_noise_std; default REALISTIC_ERRORS; {} for joint offsets alone, the error the
    self-calibration models exactly). mass (kg), friction (against the fingers): the simulated
    object's (default: density 200 kg/m^3 and friction 1.0, sim_object's). execution: the
    sequence's ExecutionOptions (each condition sets its servoing and self-calibration)."""

    trials: int = 10
    seed: int = 0
    first: int = 0
    conditions: Tuple[str, ...] = ("servo_error",)
    shake: bool = True
    joint_offset_std: Optional[float] = None
    robot_errors: Optional[Dict[str, float]] = None
    mass: Optional[float] = None
    friction: Optional[float] = None
    execution: ExecutionOptions = ExecutionOptions()

    def __post_init__(self):
        if int(self.trials) != self.trials or self.trials < 1:
            raise ValueError(f"trials: expected an integer >= 1, got {self.trials!r}")
        for c in self.conditions:
            if c not in CONDITIONS:
                raise ValueError(f"conditions: unknown {c!r}; known: {list(CONDITIONS)}")
        if not isinstance(self.execution, ExecutionOptions):
            raise TypeError(f"TrialOptions.execution: expected an ExecutionOptions, got {type(self.execution).__name__}")


def run_trials(mesh, grasp_set, *, name: str = "object", placement=None, database=None, robot=None, scene=None,
               pictures: Optional[Path] = None, picture_conditions=None, progress=None,
               options: Optional[TrialOptions] = None, **overrides):
    """Run ``trials`` seeded placements x ``conditions`` (TrialOptions; keyword arguments
    override its fields: ``run_trials(mesh, gs, trials=3, conditions=("open_loop",))``);
    returns a list of Trial. Pictures (external camera at pre-grasp, grasp and lift) of the
    first placement of each condition go to ``pictures`` (a folder) when given, for
    ``picture_conditions`` (default all). ``progress(trial)`` is called after each.
    Perception conditions estimate the object's pose from the head cameras with ``database``
    (a matgrasp.perception.ObjectDatabase holding ``name``), select and execute with that
    estimate; ground truth only judges the outcome. ``placement``: how the object stands on
    the table (default ``placement_for(mesh, name)``: the paper's set-up for the bundled
    objects); the grasps should be planned for its table plane (a warning says when they were
    not). Raises ValueError for an unknown condition or a perception condition without a
    database that knows ``name``."""
    from matgrasp.execution.placement import placement_for
    from matgrasp.robot import load_robot, standard_scene
    from matgrasp.sim import sim_object
    from matgrasp.sim.armar import DEFAULT_JOINT_OFFSET_STD, REALISTIC_ERRORS, SimulatedArmar
    o = with_overrides(TrialOptions, options, overrides)
    for c in o.conditions:
        if CONDITIONS[c].get("perception") and (database is None or name not in database.names):
            raise ValueError(f"conditions: {c!r} needs a database (matgrasp.perception.ObjectDatabase) that knows {name!r}")
    execution, seed = o.execution, o.seed
    robot = robot or load_robot()
    scene = scene or standard_scene()
    std = DEFAULT_JOINT_OFFSET_STD if o.joint_offset_std is None else o.joint_offset_std
    extra: Dict[str, Any] = dict(REALISTIC_ERRORS if o.robot_errors is None else o.robot_errors)
    placement = placement_for(mesh, name) if placement is None else placement
    check_support(grasp_set, placement)
    obj = sim_object(mesh, name, rgba=OBJECT_RGBA, base=placement.base_box(), **object_physics(mesh, o.mass, o.friction))
    world = _TrialWorld(mesh, grasp_set, name, database, robot, scene, placement, obj, robot.chain(CHAIN), std, extra,
                        seed, execution, o.shake, pictures, picture_conditions)
    out = []
    for p, pose in enumerate(placements(scene, o.trials, seed, placement=placement), start=o.first):
        # the object as it comes to rest where it was put (some bundled objects fall over)
        probe = SimulatedArmar(obj, pose, scene=scene, settle=0.0)
        rest = probe.settle_object()
        probe.close()
        selections: Dict[float, tuple] = {}   # per platform stand: selection, settled pose, seconds
        for c in o.conditions:
            trial = _attempt(world, p, c, rest, selections)
            out.append(trial)
            if progress:
                progress(trial)
    return out


@dataclasses.dataclass
class _TrialWorld:
    """What every attempt of one run_trials call shares: the object (mesh, grasps, name, its
    simulated body and placement), the robot and its errors, the perception database, the
    options and where pictures go."""

    mesh: Any
    grasp_set: Any
    name: str
    database: Any
    robot: Any
    scene: Any
    placement: Any
    obj: Any
    chain: Any
    std: float
    extra: Dict[str, Any]
    seed: int
    execution: ExecutionOptions
    shake: bool
    pictures: Optional[Path]
    picture_conditions: Any


def _attempt(w: _TrialWorld, p: int, c: str, rest: np.ndarray, selections: Dict[float, tuple]) -> Trial:
    """Placement ``p`` (the object at rest at ``rest``) in condition ``c``: the robot with the
    condition's errors, the platform's stand, selection (kept in ``selections`` per stand
    for the conditions after it), perception, execution and the judgement."""
    from matgrasp.sim.monitor import HoldMonitor
    # the world's parts by the names the steps below use
    mesh, grasp_set, name, database, robot = w.mesh, w.grasp_set, w.name, w.database, w.robot
    placement, chain, execution, pictures, picture_conditions = w.placement, w.chain, w.execution, w.pictures, \
        w.picture_conditions

    cfg = CONDITIONS[c]
    sim, here, turn, stands, first_look, stand_s = _robot_at_its_stand(w, p, cfg, rest, selections)
    selection, settled, select_s = selections[turn]
    select_s += stand_s
    monitor = HoldMonitor(sim)
    frames: Dict[str, np.ndarray] = {}
    want_pictures = pictures is not None and p == 0 and (picture_conditions is None or c in picture_conditions)
    at_grasp: Dict[str, np.ndarray] = {}

    def on_stage(stage, sim=sim, monitor=monitor, frames=frames, want=want_pictures, at=at_grasp):
        if stage == "approach":
            at["hand"], at["object"] = sim.hand_pose(), sim.object_pose()
        if stage == "close":
            monitor.grasped()
            # the encoders and the true hand when closing: the calibration error there
            at["q_close"] = np.array([sim.joint_state().position(n) for n in chain.joint_names])
            at["hand_close"] = sim.hand_pose()
        if want and stage in ("pregrasp", "close", "hold"):
            frames[stage] = sim.picture()

    assert settled is not None  # set with the first condition's selection
    believed, chosen, chosen_s = settled, selection, select_s
    pose_error = rotation_error = float("nan")
    calibration = None
    t = time.perf_counter()
    if cfg.get("perception"):
        believed, pose_error, rotation_error = first_look if first_look is not None else \
            _perceive(sim, database, name, settled, robot, here, placement, mesh)
        if believed is not None and cfg["servo"] and cfg.get("calibrate", True):
            # the self-calibration finds the cameras' turn on their mount: look again
            # through the corrected cameras, or the object would stay where the
            # turned ones put it while the servo puts the hand where it is (the first
            # look keeps the calibration's arm off the object)
            from matgrasp.execution.calibration import CalibratedDriver, calibrate_arm
            calibration = calibrate_arm(sim, robot, scene=here, object_mesh=mesh, object_pose=believed)
            calibrated_at = chain_q(sim, chain)
            believed, pose_error, rotation_error = _perceive(
                CalibratedDriver(sim, calibration.offsets, calibration.camera_rotation), database, name,
                settled, robot, here, placement, mesh)
            # back where the calibration left the arm, high over the table: the paths to
            # the pre-grasp start there, as without perception (from out of view they
            # collided more often)
            move_chain(sim, chain, calibrated_at, execution.joint_speed, execution.min_move_time)
        if believed is None:
            sim.close()
            return Trial(p, c, settled, AttemptRecord(), False, "not_recognized", platform_turn=turn,
                         stands=stands)
        t_select = time.perf_counter()
        chosen = select_for_execution(grasp_set, believed, robot, execution, scene=here, object_mesh=mesh,
                                      base=placement.base_box())
        chosen_s = time.perf_counter() - t_select
    if calibration is None:
        t = time.perf_counter()
    rec = execute_grasp(sim, grasp_set, believed, robot, scene=here, object_mesh=mesh, selection=chosen,
                        options=dataclasses.replace(execution, visual_servoing=cfg["servo"],
                                                    self_calibration=cfg.get("calibrate", True)),
                        calibration=calibration, on_stage=on_stage)
    trial = Trial(p, c, settled, rec, False, rec.reason or "incomplete",
                  select_seconds=chosen_s, pose_error=pose_error, rotation_error=rotation_error,
                  platform_turn=turn, stands=stands)
    trial.physics_check = _physics_score(chosen, rec.grasp)
    _judge(trial, rec, at_grasp, monitor, chain, grasp_set, w.shake)
    trial.wall_seconds = time.perf_counter() - t
    if frames and pictures is not None:
        _save_frames(Path(pictures) / f"execution_{name}_{c}.png", frames,
                     f"{name}, placement {p}, {c}: {'success' if trial.success else 'FAIL'} ({trial.reason})")
    sim.close()
    return trial

def _robot_at_its_stand(w: _TrialWorld, p: int, cfg: dict, rest: np.ndarray, selections: Dict[float, tuple]):
    """The simulated robot with condition ``cfg``'s errors, where it stands: moved beside the
    table (select_at_stand) when no grasp selected from its own stand passes the physics
    check. Fills ``selections`` for that stand (selection, settled pose, seconds) when not
    yet there. Returns (sim, scene there, turn, stands tried, perception's first look or
    None, seconds spent choosing the stand)."""
    from matgrasp.sim.armar import SimulatedArmar
    mesh, grasp_set, name, database, robot, scene = w.mesh, w.grasp_set, w.name, w.database, w.robot, w.scene
    placement, obj, std, extra, seed, execution = w.placement, w.obj, w.std, w.extra, w.seed, w.execution

    def robot_at(stand_scene, pose, cfg=cfg, p=p):
        return SimulatedArmar(obj, pose, scene=stand_scene, joint_offset_std=std if cfg["error"] else 0.0,
                              seed=seed * 1000 + p, **(extra if cfg["error"] else {}))

    sim, here, turn, stand_s = robot_at(scene, rest), scene, 0.0, 0.0
    stands: Dict[float, tuple] = {}
    first_look = None   # perception's look from where the robot stood, kept while it stays
    if execution.move_platform:
        # where the object is, as this condition knows it: the truth, or a first look
        t = time.perf_counter()
        if cfg.get("perception"):
            first_look = _perceive(sim, database, name, sim.object_pose(), robot, scene, placement, mesh)
        known = first_look[0] if first_look is not None else sim.object_pose()
        if known is not None:
            cache: Dict[tuple, tuple] = {}   # physics scores: the same at every stand

            def select_here(stand_scene, pose, cache=cache):
                return select_for_execution(grasp_set, pose, robot, execution, scene=stand_scene,
                                            object_mesh=mesh, base=placement.base_box(), physics_cache=cache)

            stand = select_at_stand(grasp_set, known, robot, scene, select_here, object_mesh=mesh,
                                    reachability=selection_map(robot, execution))
            stands = stand.tried
            if stand.turn:
                sim.close()
                turn, here, first_look = stand.turn, scene.moved(stand.world_change), None
                sim = robot_at(here, stand.world_change @ rest)
            if not cfg.get("perception") and turn not in selections:
                # selected for the true pose at that stand (its seconds are stand_s)
                selections[turn] = (stand.selection, sim.object_pose(), 0.0)
        stand_s = time.perf_counter() - t
    if turn not in selections:
        settled = sim.object_pose()
        t = time.perf_counter()
        selections[turn] = (select_for_execution(grasp_set, settled, robot, execution, scene=here,
                                                 object_mesh=mesh, base=placement.base_box()),
                            settled, time.perf_counter() - t)
    return sim, here, turn, stands, first_look, stand_s


def _judge(trial: Trial, rec: AttemptRecord, at_grasp: Dict[str, np.ndarray], monitor, chain, grasp_set,
           shake: bool) -> None:
    """Fill ``trial`` with the ground truth: the calibration error at the grasp (with and
    without the self-calibration's offsets), how far the hand ended from where the grasp wants
    it, and, for an attempt that completed, the monitor's judgement (and the shake after a
    success when ``shake``)."""
    if "q_close" in at_grasp:
        trial.hand_error = _model_error(chain, at_grasp, None)
        if rec.calibration:
            trial.calibrated_hand_error = _model_error(chain, at_grasp, rec.calibration["offsets"])
    if at_grasp and rec.grasp >= 0:
        wanted = at_grasp["object"] @ grasp_set.poses[rec.grasp]
        trial.grasp_error = float(np.linalg.norm(at_grasp["hand"][:3, 3] - wanted[:3, 3]))
        cos = (np.trace(wanted[:3, :3].T @ at_grasp["hand"][:3, :3]) - 1) / 2
        trial.grasp_rotation_error = float(np.arccos(np.clip(cos, -1.0, 1.0)))
    if rec.completed:
        gt = monitor.judge()
        trial.success, trial.reason = gt.success, gt.reason
        trial.rise, trial.slip, trial.contacts = gt.rise, gt.slip, gt.contacts
        if shake and gt.success:
            trial.shake_held = monitor.shake(gt).shake_held


def _physics_score(selection, grasp: int) -> str:
    """What the physics check (execution/physics_check) said of the executed grasp."""
    check = selection.info.get("physics_check")
    if check is None or grasp < 0:
        return ""
    rows = np.flatnonzero(np.asarray(selection.index) == grasp)
    score = check["scores"][int(rows[0])] if len(rows) else None
    return "not tried" if score is None else f"held {score:.2f} of {check['of']}"


def _model_error(chain, at_close: dict, offsets) -> float:
    """Distance (m) between the true hand base when closing and where the model puts it for
    the encoder angles then (plus the calibration's ``offsets`` {joint: rad} when given)."""
    q = at_close["q_close"]
    if offsets is not None:
        q = q + np.array([offsets[n] for n in chain.joint_names])
    return float(np.linalg.norm(at_close["hand_close"][:3, 3] - chain.fk(q, "hand_base")[:3, 3]))


#: the arm's pictures: stage -> panel label, in order
ARM_STAGES = {"pregrasp": "pre-grasp", "close": "closed", "hold": "after the lift"}


def _save_frames(path: Path, frames: dict, title: str = "", labels: Optional[Dict[str, str]] = None) -> None:
    """The frames of ``labels``' stages (default the arm's: pre-grasp, close and hold) side by
    side, each panel named and the attempt (object, placement, condition, outcome) written
    above them."""
    from PIL import Image, ImageDraw
    labels = ARM_STAGES if labels is None else labels
    stages = [k for k in labels if k in frames]
    if not stages:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    img = Image.fromarray(np.hstack([frames[k] for k in stages]))
    img = img.resize((img.width // 2, img.height // 2), Image.Resampling.LANCZOS)
    out = Image.new("RGB", (img.width, img.height + 22), "white")
    out.paste(img, (0, 22))
    draw = ImageDraw.Draw(out)
    draw.text((6, 5), title, fill="black")
    width = img.width // len(stages)
    for j, k in enumerate(stages):
        label = labels[k]
        draw.rectangle([j * width + 4, 26, j * width + 8 + 7 * len(label), 40], fill="white")
        draw.text((j * width + 6, 27), label, fill="black")
    with atomic_write(path) as f:   # whole or not at all: a partial PNG never stays behind
        out.save(f, format="PNG")


def _perceive(sim, database, name, truth, robot, scene, placement=None, mesh=None):
    """The object's pose as the head cameras see it (None when it is not recognised), and its
    position and orientation errors against the simulator's truth. The robot first moves its
    arm out of view and looks at the table spot where objects are put (it knows the table, not
    the object's pose), and how it was put down: stood up as ``placement`` says, or, dropped,
    in one of its stable resting poses (``stable_up_axes`` of ``mesh``), not which. Of a symmetric object's look-alike poses the
    one standing as ``placement`` says is taken (``upright_equivalent``: the one there are
    grasps for)."""
    from matgrasp.execution.observe import look_at_table
    from matgrasp.execution.placement import stable_up_axes, upright_equivalent
    look_at_table(sim, robot, scene)
    images = sim.stereo_images()
    # what the robot knows of how the object rests: stood up as placed, or, dropped, in one of
    # its stable resting poses (not which)
    ups = None if placement is None else stable_up_axes(mesh) if placement.dropped else placement.pose.normal
    upright = {name: ups} if ups is not None else None
    found = [d for d in database.recognize(images.left, images.right, images.camera, upright=upright)
             if d.name == name]
    if not found:
        return None, float("nan"), float("nan")
    est, sym = found[0].pose, found[0].symmetry
    if placement is not None:
        est = upright_equivalent(est, sym, placement)
    if sym is None:
        return est, float(np.linalg.norm(est[:3, 3] - truth[:3, 3])), float("nan")
    # errors modulo the symmetry (BOP): the look-alike pose nearest the truth in rotation,
    # and its position (an object frame off the symmetry axis moves with the turn)
    look_alikes = est[None] @ sym.transforms()
    angles = [np.arccos(np.clip((np.trace(T[:3, :3].T @ truth[:3, :3]) - 1) / 2, -1, 1)) for T in look_alikes]
    nearest = look_alikes[int(np.argmin(angles))]
    rot = sym.rotation_error(est[:3, :3], truth[:3, :3])
    return est, float(np.linalg.norm(nearest[:3, 3] - truth[:3, 3])), float(rot)


def _stands_text(t: Trial, label: str = "stands tried") -> str:
    """", stands tried: +0 deg 20 selected (best held 2.5), -30 deg ..." when more than one was."""
    if len(t.stands) < 2:
        return ""
    parts = [f"{a:+.0f} deg {n} selected" + (f" (best held {s:.2f})" if s is not None else "")
             for a, (n, s) in t.stands.items()]
    return f", {label}: " + ", ".join(parts)


def _perceived_text(t: Trial) -> str:
    """" perceived pose off by 2.1 mm, 1.5 deg" with perception, else ""."""
    if not np.isfinite(t.pose_error):
        return ""
    return f" perceived pose off by {1000 * t.pose_error:.1f} mm, {np.degrees(t.rotation_error):.1f} deg"


#: The sequence's stages before the servo: an attempt stopped there has no servo to report.
BEFORE_SERVO = ("select", "calibrate", "pregrasp")


def trial_line(t: Trial) -> str:
    """One line per attempt: outcome, stage, and what was measured (nothing that was not)."""
    r = t.record
    if r.grasp < 0 and r.stage == "select":  # nothing moved: no measurements to print
        perceived = np.isfinite(t.pose_error)
        return (f"placement {t.placement} {t.condition}: FAIL ({t.reason}) before any motion: no grasp selected"
                + (" on the perceived pose" if perceived else "")
                + (f" ({len(r.tried)} passed over)" if r.tried else "")
                + (f", platform turned the table {np.degrees(t.platform_turn):+.0f} deg" if t.platform_turn else "")
                # with perception the stand is chosen on the first look, selection on the second
                + _stands_text(t, "stands tried on the first look" if perceived else "stands tried")
                + (";" if perceived else "") + _perceived_text(t))
    servo = (f" servo {1000 * r.servo_errors[0]:.1f}->{1000 * r.servo_errors[-1]:.1f} mm" if r.servo_errors else
             " servo: marker not seen" if t.condition.startswith("servo") and r.stage not in BEFORE_SERVO else "")
    # what was measured, and only that: an attempt that stopped before the lift has no rise
    lift = (f" rise {t.rise:.3f} m slip {1000 * t.slip:.1f} mm" if np.isfinite(t.rise) else " never lifted")
    hand = ""
    if np.isfinite(t.hand_error):
        hand = f" calibration error {1000 * t.hand_error:.1f} mm" + (
            f" ({1000 * t.calibrated_hand_error:.1f} mm calibrated)" if np.isfinite(t.calibrated_hand_error) else "")
    if np.isfinite(t.grasp_error):
        hand += (f"{',' if hand else ''} hand off the grasp {1000 * t.grasp_error:.1f} mm "
                 f"{np.degrees(t.grasp_rotation_error):.1f} deg")
    return (f"placement {t.placement} {t.condition}: {'success' if t.success else 'FAIL'} ({t.reason}) grasp {r.grasp} "
            f"stage {r.stage}{lift} contacts {','.join(t.contacts) or '-'}"
            + (f" shake {'held' if t.shake_held else 'dropped'}" if t.shake_held is not None else "")
            + hand
            + f"{servo} sim {r.total_sim_seconds:.1f} s wall {t.wall_seconds:.1f} s (+ select {t.select_seconds:.1f} s)"
            + (f", physics check {t.physics_check}" if t.physics_check else "")
            + (f", platform turned the table {np.degrees(t.platform_turn):+.0f} deg" if t.platform_turn else "")
            + _stands_text(t)
            + _perceived_text(t))


__all__ = ["CONDITIONS", "Trial", "check_support", "placements", "run_trials", "trial_line", "unstarted"]
