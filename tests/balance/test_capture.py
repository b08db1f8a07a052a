"""Law 6 on a batch (zmpwalk.balance.capture): skipping the episodes where the step law cannot
act gives bit for bit the numbers of evaluating it on every episode every period."""

import numpy as np
import pytest

from zmpwalk.balance import (
    BalanceController,
    BalanceGains,
    Sensors,
    foot_geometry,
)
from zmpwalk.balance import stepping as st


def _tilted(ref, i, rolls, rng):
    """Sensors of len(rolls) episodes near the plan at sample i, the torso rolled by ``rolls``
    [rad] (a push towards the swing side moves the DCM estimate beyond the stance sole), the
    load on the planned stance foot (the swing foot unloaded, so its offset may move)."""
    b = len(rolls)
    c, s = np.cos(rolls), np.sin(rolls)
    R = np.zeros((b, 3, 3))
    R[:, 0, 0] = 1.0
    R[:, 1, 1], R[:, 1, 2], R[:, 2, 1], R[:, 2, 2] = c, -s, s, c
    touch = np.zeros((b, 2, 4))
    sup = ref.support[i]
    touch[:, 0 if sup != 2 else 1] = rng.uniform(10.0, 14.0, (b, 4))
    if sup == 0:
        touch[:, 1] = rng.uniform(10.0, 14.0, (b, 4))
    q = ref.q[i] + rng.normal(0.0, 1e-3, (b, ref.q.shape[1]))
    return Sensors(R=R, gyro=rng.normal(0.0, 0.1, (b, 3)), q=q, touch=touch)


@pytest.mark.parametrize("gains, idle", [
    (BalanceGains(), True), (BalanceGains(step=st.StepGains(replan=False)), True),
    (BalanceGains(step=st.StepGains(deadband_y=0.0)), False)])  # no deadband: all may move
def test_skipping_the_idle_episodes_changes_no_bit(stepping_walk, gains, idle):
    """Six episodes, three of them pushed (torso rolled) at different times: every output,
    offset, re-planned CoM shift and landing count equals that of a stepper that runs the full
    law on every episode (``live`` forced on: the law's arithmetic on all rows, zeros added)."""
    robot, _, ref = stepping_walk
    geo = foot_geometry(robot)
    quick = BalanceController([ref] * 6, geo, gains, 0.005)
    full = BalanceController([ref] * 6, geo, gains, 0.005)
    full.stepper.live[:] = True
    rng_a, rng_b = np.random.default_rng(5), np.random.default_rng(5)
    first = int(np.flatnonzero(ref.support == 1)[0]) - 30
    rolls = np.zeros(6)
    for i in range(first, first + 260):
        if i == first + 40:
            rolls[1] = 0.15
        if i == first + 130:
            rolls[[3, 4]] = (-0.12, -0.15)
        active = np.array([0, 1, 2, 3, 4, 5]) if i < first + 200 else np.array([0, 2, 3, 5])
        a = quick.step(i, active, _tilted(ref, i, rolls[active], rng_a))
        b = full.step(i, active, _tilted(ref, i, rolls[active], rng_b))
        assert np.array_equal(a, b), i
    for k in ("off", "dcom", "adjusted", "max_offset"):
        assert np.array_equal(getattr(quick.stepper, k), getattr(full.stepper, k)), k
    assert quick.stepper.max_offset[[1, 3, 4]].min() > 0.005  # the law acted on the pushed ones
    if idle:
        assert not quick.stepper.live[[0, 2, 5]].any()  # and never on the others
