"""wait_until_arrived on the simulated ARMAR-IIIb: after a fast move the position servos lag
their command (what left the hand 30 mm off the clown's grasp); waiting until every joint is
within ARRIVAL_TOLERANCE puts the hand where the model says; a joint that cannot arrive
(commanded past its limit) ends the wait once the arm stops, and one that never stops at the
timeout."""

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
import matgrasp.sim  # noqa: E402,F401  the project's own module: imported plainly, never skipped
pytest.importorskip("pinocchio")

from matgrasp.execution.servo import (ARRIVAL_TOLERANCE, CHAIN, HAND_FRAME, chain_q, move_chain,
                                      wait_until_arrived)
from matgrasp.robot import load_robot
from matgrasp.robot.driver import JointState
from matgrasp.sim.armar import SimulatedArmar


@pytest.fixture(scope="module")
def arm():
    robot = load_robot()
    sim = SimulatedArmar()
    sim.wait(0.5)
    yield robot.chain(CHAIN), sim
    sim.close()


def hand_distance(chain, qa, qb) -> float:
    return float(np.linalg.norm(chain.fk(qa, HAND_FRAME)[:3, 3] - chain.fk(qb, HAND_FRAME)[:3, 3]))


def test_fast_move_lags_and_the_wait_arrives(arm):
    chain, sim = arm
    q = chain_q(sim, chain)
    q[0] += 0.25                       # hip_yaw and the first shoulder joint: 14 deg in 0.42 s,
    q[1] += 0.20                       # the approach's largest waypoint step
    move_chain(sim, chain, q, joint_speed=0.6, min_time=0.375, settle=0.0)
    lag = float(np.max(np.abs(chain_q(sim, chain) - q)))
    assert lag > 3 * ARRIVAL_TOLERANCE                         # the servos are behind at the end
    t0 = sim.time()
    left = wait_until_arrived(sim, chain, q, timeout=1.5)
    assert left <= ARRIVAL_TOLERANCE
    assert sim.time() - t0 < 1.5                               # it arrived, not timed out
    # 1 mrad per joint over the arm's ~0.9 m of links: under 2 mm at the hand
    assert hand_distance(chain, chain_q(sim, chain), q) < 0.002


def test_a_joint_that_cannot_arrive_ends_the_wait_when_the_arm_stops(arm):
    chain, sim = arm
    q = chain_q(sim, chain)
    k = len(q) - 1
    q[k] = chain.upper_limits[k] + 0.2                         # past the wrist's limit
    move_chain(sim, chain, q, joint_speed=0.6, min_time=0.4, settle=0.0)
    t0 = sim.time()
    left = wait_until_arrived(sim, chain, q, timeout=1.5, step=0.05)
    assert left > 0.1                                          # still ~0.2 rad short
    assert sim.time() - t0 < 0.5                               # stalled on the limit: no 1.5 s wait


class MovingForever:
    """A driver whose joints never arrive and never stop (0.5 rad/s): only the timeout ends."""

    def __init__(self, names):
        self.names, self.t = tuple(names), 0.0

    def joint_state(self):
        n = len(self.names)
        return JointState(self.names, np.full(n, 1.0), np.full(n, 0.5), self.t)

    def wait(self, seconds):
        self.t += seconds


def test_the_wait_ends_at_its_timeout(arm):
    chain, _ = arm
    fake = MovingForever(chain.joint_names)
    left = wait_until_arrived(fake, chain, np.zeros(len(chain.joint_names)), timeout=0.5, step=0.05)
    assert left == pytest.approx(1.0)
    assert fake.t == pytest.approx(0.5, abs=0.051)
