"""The lift after closing (sequence._lift_q): straight up in the grasp's orientation where the
arm can, else turned by at most LIFT_TILTS about a horizontal axis; every lift it returns puts
the hand the asked height higher, in the same arm configuration."""

import numpy as np
import pytest

pytest.importorskip("pinocchio")

from matgrasp.execution.sequence import (CHAIN, HAND_FRAME, LIFT_TILTS, MAX_APPROACH_JOINT_STEP, _ik_near,
                                         _lift_q)
from matgrasp.execution.servo import STEP_TOLERANCE
from matgrasp.robot import load_robot


def test_lift_turns_the_hand_where_a_joint_limit_blocks_straight_up():
    chain = load_robot().chain(CHAIN)
    q = np.random.default_rng(0).uniform(chain.lower_limits, chain.upper_limits, (300, chain.num_dofs))
    q[:, 5] = chain.upper_limits[5]                 # the forearm roll on its limit (as in the failures)
    straight = tilted = 0
    for qi in q:
        up = chain.fk(qi, HAND_FRAME)
        up[2, 3] += 0.10
        is_straight = _ik_near(chain, up, qi) is not None
        straight += is_straight
        q_lift = _lift_q(chain, qi, 0.10)
        if q_lift is None:
            continue
        tilted += 1
        before, after = chain.fk(qi, HAND_FRAME), chain.fk(q_lift, HAND_FRAME)
        assert np.linalg.norm(after[:3, 3] - before[:3, 3] - [0, 0, 0.10]) < STEP_TOLERANCE[0]
        turn = np.arccos(np.clip((np.trace(before[:3, :3].T @ after[:3, :3]) - 1) / 2, -1, 1))
        assert turn < max(LIFT_TILTS) + STEP_TOLERANCE[1]
        assert chain.within_limits(q_lift)
        if not is_straight:                         # a turned lift stays in the arm's configuration
            assert np.max(np.abs(q_lift - qi)) <= MAX_APPROACH_JOINT_STEP
    # seed 0: 208 of 300 lift straight up, 215 with the turn; the straight ones are all kept
    assert straight >= 180 and tilted >= straight + 5
