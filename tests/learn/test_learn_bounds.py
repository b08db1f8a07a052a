"""ParamSpace: the map to the unit cube, the start, and the feasibility argument for the box."""

import math

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import FourierHeight
from zmpwalk.learn.bounds import AMPLITUDE_MAX, ParamSpace, fixed_height_in_reach, space_for
from zmpwalk.learn.grid import STEP_PERIODS
from zmpwalk.walking import fixed_height


def test_round_trip_and_corners():
    sp = ParamSpace(rule_height=0.26)
    u = np.random.default_rng(0).random((50, 5))
    np.testing.assert_allclose(sp.to_unit(sp.to_params(u)), u, atol=1e-12)
    np.testing.assert_allclose(sp.to_params(np.zeros(5)), [0.22, -0.015, -0.015, -0.015, -0.015])
    np.testing.assert_allclose(sp.to_params(np.ones(5)), [0.265, 0.015, 0.015, 0.015, 0.015])
    assert sp.contains(sp.to_params(u))
    assert not sp.contains([0.266, 0, 0, 0, 0])


def test_start_is_the_fixed_height_rule():
    sp = space_for("nao-v5", 0.14, 0.6)
    rule = fixed_height("nao-v5", 0.14, 0.6, 10.0)
    np.testing.assert_allclose(sp.x0, [rule, 0, 0, 0, 0])
    assert sp.below in (0.002 * k for k in range(1, 21)) and sp.above == 0.005
    np.testing.assert_allclose(sp.u0, [sp.below / (sp.below + 0.005), 0.5, 0.5, 0.5, 0.5])
    assert sp.unit_distance(sp.u0) == 0.0
    assert sp.unit_distance(np.where(sp.u0 > 0.5, 0.0, 1.0)) <= 1.0


def test_box_never_asks_for_free_fall_on_the_grid():
    """Every corner of the amplitude box keeps g + zdd > 0 at the fastest period (the docstring's bound)."""
    t = np.linspace(0.0, 2 * min(STEP_PERIODS), 2001)
    a = AMPLITUDE_MAX
    worst = np.inf
    for signs in np.array(np.meshgrid(*[[-1, 1]] * 4)).T.reshape(-1, 4):
        h = FourierHeight(0.25, *(a * signs), period=min(STEP_PERIODS))
        worst = min(worst, float(np.min(9.81 + h.acc(t))))
    assert worst > 0.0
    # ... and the docstring's limit g L^2 / (5 sqrt(2) pi^2) = 22.5 mm is tight: 5 % above it,
    # coinciding peaks of the two harmonics ask for free fall
    limit = 9.81 * 0.4**2 / (5 * np.sqrt(2) * np.pi**2)
    assert 0.0224 < limit < 0.0226
    worst = min(float(np.min(9.81 + FourierHeight(0.25, *(1.05 * limit * s), period=0.4).acc(t)))
                for s in np.array(np.meshgrid(*[[-1, 1]] * 4)).T.reshape(-1, 4))
    assert worst < 0.0


@pytest.mark.parametrize("kw, msg", [
    ({"rule_height": -0.1}, "rule_height = -0.1 m is out of range"),
    ({"rule_height": 0.26, "amplitude_max": 0.5}, "amplitude_max = 0.5 m is out of range"),
])
def test_invalid_boxes(kw, msg):
    with pytest.raises(InvalidParameter, match=msg):
        ParamSpace(**kw)


def test_bad_shape():
    with pytest.raises(InvalidParameter, match=r"u has shape \(4,\); expected \(\.\.\., 5\)"):
        ParamSpace(0.26).to_params(np.zeros(4))


def test_reach_scan_stops_at_the_first_fixed_height_out_of_reach():
    sp = space_for("nao-v5", 0.10, 0.4)
    assert fixed_height_in_reach("nao-v5", 0.10, 0.4, sp.rule_height - sp.below)
    if sp.below < 0.04:
        assert not fixed_height_in_reach("nao-v5", 0.10, 0.4, sp.rule_height - sp.below - 0.002)
    # over the top: 1 cm above the knee margin's own height (the default motor-safe rule sits
    # lower, under the knee speed limit, where higher walks are still in reach)
    knee_rule = fixed_height("nao-v5", 0.10, 0.4, speed_limit_fraction=math.inf)
    assert sp.rule_height <= knee_rule
    assert not fixed_height_in_reach("nao-v5", 0.10, 0.4, knee_rule + 0.01)
