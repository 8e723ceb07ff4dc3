"""Inverse kinematics of a kinematic chain: one pose (the loop in C++, or on Pinocchio from Python) or many at once (numpy).

The step is Levenberg-Marquardt with Sugihara's damping (T. Sugihara, "Solvability-unconcerned
inverse kinematics by the Levenberg-Marquardt method", IEEE T-RO 2011): lambda = E + w, with
E = e.e / 2 the squared error, so far from the goal the step is a short gradient step and near
it a Gauss-Newton step, without a line search; we scale E by 0.1 (measured: 6.8 instead of 10.6 iterations on
average). Joint limits by an active set: a joint at its limit that the step would push
further is taken out of the Jacobian and the step solved again (two passes), then the step is
clipped. Plain clipping alone solved 96 % of random reachable poses within 250 iterations,
the active set 100 % (benchmarks/README_robot.md). A start that stalls (limits, singularities, a local minimum) is
abandoned for a uniformly random one, as TRAC-IK does with KDL's solver (Beeson and Ames,
"TRAC-IK", Humanoids 2015), until the tolerance is met or the time budget is spent.

Error: position (m) = |p_target - p|; orientation (rad) = the angle of R_target R^T.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Callable, Optional

import numpy as np

from typing import TYPE_CHECKING

from matgrasp.overrides import with_overrides
from matgrasp.robot._pinocchio import pinocchio as _pinocchio

if TYPE_CHECKING:  # a KinematicChain's ik method calls solve_ik: no import back at run time
    from matgrasp.robot.model import KinematicChain


@dataclasses.dataclass
class IKResult:
    """success: both errors within tolerance (and collision-free when a checker was given);
    q (dofs,): the best joint vector found (within the limits); position_error (m),
    orientation_error (rad) at q; iterations (all starts), restarts; seconds; reason: "" on
    success, else "collision" (solutions were found, all in collision; q is one of them) or
    "not_converged"."""

    success: bool
    q: np.ndarray
    position_error: float
    orientation_error: float
    iterations: int
    restarts: int
    seconds: float
    reason: str = ""


def check_pose(target, name="target") -> np.ndarray:
    T = np.asarray(target, dtype=float)
    if T.shape[-2:] != (4, 4) or not np.all(np.isfinite(T)):
        raise ValueError(f"{name}: expected finite (4, 4) homogeneous transforms, got shape {T.shape}")
    R = T[..., :3, :3]
    if np.abs(R @ np.swapaxes(R, -1, -2) - np.eye(3)).max() > 1e-6 or np.abs(T[..., 3, :] - [0, 0, 0, 1]).max() > 1e-9:
        raise ValueError(f"{name}: the rotation part must be orthonormal and the last row (0, 0, 0, 1)")
    return T


@dataclasses.dataclass(frozen=True)
class IKOptions:
    """What one IK solve aims for and may spend.

    position_tolerance (m), orientation_tolerance (rad): success when both errors are within.
    timeout (s): the budget per solve, measured by ``clock``: this thread's CPU time by
    default, a budget other processes cannot shrink (bench_ik.py on 1,000 FK poses with two
    benchmarks running beside it, load 5.6 on 2 cores: 99.1 % solved within 5 ms of CPU time
    against 90.9 % within 5 ms of wall time); time.perf_counter for a real-time (wall)
    deadline. max_restarts: random restarts after the first start (0: that start only).
    iterations_per_start: steps before a start is abandoned; damping, error_damping: the
    step's lambda = error_damping E + damping (module docstring). native: run the loop in C++
    (``_core._SerialChain``: the same loop and restarts, the same results up to rounding, 8-12x
    faster) where the chain's joints are revolute and the clock is thread_time, perf_counter
    or monotonic; False: the Python loop on Pinocchio (the reference)."""

    position_tolerance: float = 1e-5
    orientation_tolerance: float = 1e-5
    timeout: float = 0.005
    max_restarts: int = 1000
    iterations_per_start: int = 40
    damping: float = 1e-6
    error_damping: float = 0.1
    clock: Callable[[], float] = time.thread_time
    native: bool = True

    def __post_init__(self):
        for name in ("position_tolerance", "orientation_tolerance", "timeout", "damping"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"IKOptions.{name}: expected a positive number, got {v!r}")
        if not (np.isfinite(self.error_damping) and self.error_damping >= 0):
            raise ValueError(f"IKOptions.error_damping: expected a number >= 0, got {self.error_damping!r}")
        for name, least in (("max_restarts", 0), ("iterations_per_start", 1)):
            v = getattr(self, name)
            if int(v) != v or v < least:
                raise ValueError(f"IKOptions.{name}: expected an integer >= {least}, got {v!r}")


def solve_ik(chain: KinematicChain, target, frame: str = "gcp", q0=None, *, options: Optional[IKOptions] = None,
             collision=None, seed=0, **overrides) -> IKResult:
    """Solve ``frame`` to ``target`` (4, 4, robot frame) from q0 (default: mid-range), then
    from random starts until the tolerances are met, ``max_restarts`` restarts are spent or
    ``timeout`` seconds have passed (IKOptions; keyword arguments override its fields:
    ``solve_ik(chain, T, timeout=0.05)``).

    collision: a matgrasp.robot.collision.CollisionChecker for this chain; a solution in
    collision counts as a failure and the search goes on. Raises ValueError for a target that
    is not a rigid (4, 4) transform, TypeError for an unknown option.
    """
    o = with_overrides(IKOptions, options, overrides)
    T = check_pose(target)
    lo, hi = chain.lower_limits, chain.upper_limits
    q = (lo + hi) / 2 if q0 is None else np.clip(chain.check_q(q0, "q0"), lo, hi)
    clock_name = _NATIVE_CLOCKS.get(o.clock)
    native = chain.native_chain(frame) if o.native and clock_name is not None else None
    if native is None:
        return _solve_ik_python(chain, T, frame, q, o, collision, np.random.default_rng(seed))
    rngs: list = []

    def next_starts():
        # the restarts the Python loop draws one by one (rng.uniform(lo, hi) per restart):
        # numpy gives the same numbers in one (k, dofs) call; the generator is made only when
        # a first start fails (10 us, a fifth of a solve that succeeds at once)
        if not rngs:
            rngs.append(np.random.default_rng(seed))
        return rngs[0].uniform(lo, hi, size=(_STARTS_PER_CALL, len(lo)))

    ok, q, ep, eo, iterations, restarts, seconds, reason = native.solve(
        T, q, o.position_tolerance, o.orientation_tolerance, o.timeout, o.max_restarts, o.iterations_per_start,
        o.damping, o.error_damping, clock_name, next_starts, None if collision is None else collision.in_collision)
    return IKResult(ok, q, ep, eo, iterations, restarts, seconds, reason)


#: Restarts drawn per call from the native loop (selection allows 20, a standalone solve 1000).
_STARTS_PER_CALL = 24


#: The clocks the native loop reads itself (Linux: time.thread_time is the thread's CPU clock,
#: perf_counter and monotonic CLOCK_MONOTONIC); any other clock runs the Python loop.
_NATIVE_CLOCKS = {time.thread_time: "thread_cpu", time.perf_counter: "monotonic", time.monotonic: "monotonic"}


def _solve_ik_python(chain: KinematicChain, T, frame: str, q, o: IKOptions, collision, rng) -> IKResult:
    """solve_ik's loop on Pinocchio from Python: for a chain or clock the native loop
    (_core._SerialChain.solve, the same loop) does not take, and its reference in the tests."""
    pin = _pinocchio()
    lo, hi = chain.lower_limits, chain.upper_limits
    model, data, fid = chain.model, chain.data, chain.frame_id(frame)
    Rt, pt = T[:3, :3], T[:3, 3]
    clock = o.clock
    start = clock()
    deadline = start + o.timeout
    best: tuple[float, np.ndarray, float, float] = (np.inf, q.copy(), np.inf, np.inf)
    iterations = n_restarts = 0
    reason = "not_converged"
    while True:
        prev = np.inf
        for step in range(o.iterations_per_start):
            pin.computeJointJacobians(model, data, q)
            M = pin.updateFramePlacement(model, data, fid)
            e = np.empty(6)
            e[:3] = pt - M.translation
            e[3:] = pin.log3(Rt @ M.rotation.T)
            ep, eo = float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))
            err = 0.5 * float(e @ e)
            if err < best[0]:
                best = (err, q.copy(), ep, eo)
            if ep <= o.position_tolerance and eo <= o.orientation_tolerance:
                if collision is None or not collision.in_collision(q):
                    return IKResult(True, q.copy(), ep, eo, iterations, n_restarts, clock() - start)
                reason = "collision"  # a solution, but in collision: try other starts
                break
            if step > 5 and err > 0.99 * prev:
                break  # stalled: no progress worth waiting for
            prev = err
            J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            q = _limited_step(q, J, e, o.error_damping * err + o.damping, lo, hi)
            iterations += 1
            if clock() >= deadline:
                break
        if n_restarts >= o.max_restarts or clock() >= deadline:
            break
        n_restarts += 1
        q = rng.uniform(lo, hi)
    _, q, ep, eo = best
    return IKResult(False, q, ep, eo, iterations, n_restarts, clock() - start, reason)


_EYE6 = np.eye(6)


def _limited_step(q, J, e, lam, lo, hi):
    """One damped step dq = J^T (J J^T + lam I)^-1 e with the joint-limit active set: a joint
    at its limit that the step pushes further is taken out of J and the step solved again.
    One pose (q (D,), J (6, D), e (6,), lam scalar) or many ((N, D), (N, 6, D), (N, 6), (N,))."""
    one = J.ndim == 2   # (the plain 2D forms keep one pose's step as fast as before it served both)
    lam_i = lam * _EYE6 if one else np.asarray(lam)[:, None, None] * _EYE6
    rhs = e[..., None]
    for _ in range(3):
        Jt = J.T if one else np.swapaxes(J, 1, 2)
        qn = q + (Jt @ np.linalg.solve(J @ Jt + lam_i, rhs))[..., 0]
        blocked = ((qn < lo) & (q <= lo + 1e-12)) | ((qn > hi) & (q >= hi - 1e-12))
        if not blocked.any():
            break
        J = J * ~blocked[..., None, :]
    return np.minimum(np.maximum(qn, lo), hi)


def solve_ik_dls(chain: KinematicChain, target, frame: str = "gcp", q0=None, *,
                 position_tolerance: float = 1e-5, orientation_tolerance: float = 1e-5,
                 timeout: float = 0.005, damping: float = 1e-3, clock=time.thread_time) -> IKResult:
    """The baseline: plain damped least squares, dq = J^T (J J^T + damping^2 I)^-1 e, clipped
    to the limits, one start (mid-range unless q0), until the tolerances or the budget."""
    pin = _pinocchio()
    T = check_pose(target)
    lo, hi = chain.lower_limits, chain.upper_limits
    q = (lo + hi) / 2 if q0 is None else np.clip(chain.check_q(q0, "q0"), lo, hi)
    model, data, fid = chain.model, chain.data, chain.frame_id(frame)
    Rt, pt = T[:3, :3], T[:3, 3]
    reg = damping ** 2 * np.eye(6)
    start = clock()
    deadline = start + timeout
    iterations = 0
    while True:
        pin.computeJointJacobians(model, data, q)
        M = pin.updateFramePlacement(model, data, fid)
        e = np.concatenate([pt - M.translation, pin.log3(Rt @ M.rotation.T)])
        ep, eo = float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))
        if ep <= position_tolerance and eo <= orientation_tolerance:
            return IKResult(True, q, ep, eo, iterations, 0, clock() - start)
        if clock() >= deadline:
            return IKResult(False, q, ep, eo, iterations, 0, clock() - start, "not_converged")
        J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        q = np.clip(q + J.T @ np.linalg.solve(J @ J.T + reg, e), lo, hi)
        iterations += 1


# --- many targets at once --------------------------------------------------------------------

@dataclasses.dataclass
class BatchIKResult:
    """Per target: success (N,) bool, q (N, dofs), position_error (N,) m, orientation_error
    (N,) rad, iterations (N,), restarts (N,); seconds for the whole batch."""

    success: np.ndarray
    q: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray
    iterations: np.ndarray
    restarts: np.ndarray
    seconds: float


def batch_log3(R: np.ndarray) -> np.ndarray:
    """(N, 3) rotation vectors of (N, 3, 3) rotations (the inverse of Rodrigues' formula),
    accurate at 0 and at pi."""
    tr = np.clip((R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2] - 1.0) / 2.0, -1.0, 1.0)
    theta = np.arccos(tr)
    v = np.stack([R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]], axis=1)
    s = np.sin(theta)
    small = theta < 1e-6
    near_pi = theta > np.pi - 1e-4
    scale = np.where(small, 0.5 + theta ** 2 / 12.0, theta / (2.0 * np.where(small | near_pi, 1.0, s)))
    w = v * scale[:, None]
    if np.any(near_pi):
        # Near pi the antisymmetric part vanishes: the axis is the column of R + I of largest
        # norm; its sign follows the (small) antisymmetric part.
        Rp = R[near_pi] + np.eye(3)
        col = np.argmax(np.linalg.norm(Rp, axis=1), axis=1)
        axis = Rp[np.arange(len(Rp)), :, col]
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        sign = np.where(np.einsum("ni,ni->n", axis, v[near_pi]) < 0, -1.0, 1.0)
        w[near_pi] = axis * (theta[near_pi] * sign)[:, None]
    return w


def pose_errors(T: np.ndarray, targets: np.ndarray):
    """(N,) position (m) and orientation (rad) errors between poses and targets."""
    ep = np.linalg.norm(targets[:, :3, 3] - T[:, :3, 3], axis=1)
    eo = np.linalg.norm(batch_log3(targets[:, :3, :3] @ np.swapaxes(T[:, :3, :3], 1, 2)), axis=1)
    return ep, eo


def solve_ik_batch(chain: KinematicChain, targets, frame: str = "gcp", q0=None, *, options: Optional[IKOptions] = None,
                   max_iterations: int = 300, seed=0, **overrides) -> BatchIKResult:
    """The same Levenberg-Marquardt step and random restarts as ``solve_ik``, vectorised over
    (N, 4, 4) targets: one numpy pass per iteration for every target still open. No collision
    check (confirm the few that matter with ``solve_ik``). max_iterations bounds the work per
    target, in place of IKOptions' timeout and clock (not used here)."""
    o = with_overrides(IKOptions, options, overrides)
    if int(max_iterations) != max_iterations or max_iterations < 0:
        raise ValueError(f"max_iterations: expected a non-negative integer, got {max_iterations!r}")
    T_target = check_pose(targets, "targets")
    if T_target.ndim != 3:
        raise ValueError(f"targets: expected shape (N, 4, 4), got {T_target.shape}")
    n = len(T_target)
    lo, hi = chain.lower_limits, chain.upper_limits
    rng = np.random.default_rng(seed)
    if q0 is None:
        q = np.tile((lo + hi) / 2, (n, 1))
    else:
        q = np.clip(np.broadcast_to(chain.check_q(q0, "q0"), (n, chain.num_dofs)), lo, hi).copy()
    start = time.perf_counter()
    success = np.zeros(n, bool)
    iterations = np.zeros(n, int)
    n_restarts = np.zeros(n, int)
    since_start = np.zeros(n, int)
    prev = np.full(n, np.inf)
    best_err = np.full(n, np.inf)
    best_q = q.copy()
    open_ = np.arange(n)
    for _ in range(max_iterations + 1):
        if len(open_) == 0:
            break
        qa = q[open_]
        T, J = chain.batch_jacobian(qa, frame)
        tgt = T_target[open_]
        e = np.empty((len(open_), 6))
        e[:, :3] = tgt[:, :3, 3] - T[:, :3, 3]
        e[:, 3:] = batch_log3(tgt[:, :3, :3] @ np.swapaxes(T[:, :3, :3], 1, 2))
        ep = np.linalg.norm(e[:, :3], axis=1)
        eo = np.linalg.norm(e[:, 3:], axis=1)
        err = 0.5 * np.einsum("ni,ni->n", e, e)
        better = err < best_err[open_]
        best_err[open_[better]] = err[better]
        best_q[open_[better]] = qa[better]
        done = (ep <= o.position_tolerance) & (eo <= o.orientation_tolerance)
        success[open_[done]] = True
        stalled = ~done & (since_start[open_] > 5) & (err > 0.99 * prev[open_])
        exhausted = ~done & (since_start[open_] >= o.iterations_per_start)
        out_of_work = iterations[open_] >= max_iterations
        # Restart the stalled and exhausted ones from random joint vectors, while they have
        # restarts left; the others among them are finished.
        may_restart = n_restarts[open_] < o.max_restarts
        restart = (stalled | exhausted) & ~out_of_work & may_restart
        keep = ~done & ~out_of_work & (may_restart | ~(stalled | exhausted))
        idx_restart = open_[restart]
        prev[open_] = err
        step_rows = keep & ~restart
        rows = open_[step_rows]
        if len(rows):
            lam = o.error_damping * err[step_rows] + o.damping
            q[rows] = _limited_step(qa[step_rows], J[step_rows], e[step_rows], lam, lo, hi)
            iterations[rows] += 1
            since_start[rows] += 1
        if len(idx_restart):
            q[idx_restart] = rng.uniform(lo, hi, size=(len(idx_restart), chain.num_dofs))
            n_restarts[idx_restart] += 1
            since_start[idx_restart] = 0
            prev[idx_restart] = np.inf
            iterations[idx_restart] += 1
        open_ = open_[keep]
    q_out = np.where(success[:, None], q, best_q)
    Tq = chain.batch_fk(q_out, frame)
    ep, eo = pose_errors(Tq, T_target)
    return BatchIKResult(success, q_out, ep, eo, iterations, n_restarts, time.perf_counter() - start)
