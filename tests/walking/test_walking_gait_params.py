"""walking: opt-in gait parameters of a walk (WalkSpec.gait_params, zmpwalk walk --gait-param).

Empty by default, so every default walk is unchanged; a given parameter replaces the robot's
GaitParams field after the gait and foot-roll presets, in the plan, the fixed-height rule (its
own cached search) and the episode.
"""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.robot import get_robot
from zmpwalk.walking import WalkSpec, fixed_height, robot_gait
from zmpwalk.walking.walk import plan_spec


def test_default_is_empty_and_mappings_are_stored_sorted():
    assert WalkSpec("nao-v5", 0.1, 0.6).gait_params == ()
    s = WalkSpec("nao-v5", 0.1, 0.6, gait_params={"swing_height": 0.01, "double_support_ratio": 0.05})
    assert s.gait_params == (("double_support_ratio", 0.05), ("swing_height", 0.01))
    assert s == WalkSpec("nao-v5", 0.1, 0.6, gait_params=[("swing_height", 0.01),
                                                           ("double_support_ratio", "0.05")])
    hash(s)  # hashable: the baseline height search caches on the spec


@pytest.mark.parametrize("params, msg", [
    ({"step_length": 0.1}, r"gait parameter = 'step_length' is not a valid choice; expected one of "
                           r"'swing_height'"),
    ([("swing_height", 0.01), ("swing_height", 0.02)], "gait parameter swing_height is given twice"),
    ({"swing_height": float("nan")}, r"swing_height = nan is not finite"),
    ({"swing_height": "low"}, r"swing_height = 'low' is not a number"),
    ([("swing_height",)], r"gait_params item \('swing_height',\); expected a \(name, value\) pair"),
])
def test_bad_gait_params_are_named(params, msg):
    with pytest.raises(InvalidParameter, match=msg):
        WalkSpec("nao-v5", 0.1, 0.6, gait_params=params)


def test_a_parameter_reaches_the_plan_and_out_of_range_values_are_refused():
    plan = plan_spec(WalkSpec("nao-v5", 0.1, 0.6, height=(0.26, 0, 0, 0, 0), gait_params={"swing_height": 0.01}))
    base = plan_spec(WalkSpec("nao-v5", 0.1, 0.6, height=(0.26, 0, 0, 0, 0)))
    lift = lambda p: np.max(p.samples().left_pos[:, 2]) - np.min(p.samples().left_pos[:, 2])  # noqa: E731
    assert lift(plan) == pytest.approx(0.01, abs=1e-9) and lift(base) == pytest.approx(0.015, abs=1e-9)
    with pytest.raises(InvalidParameter, match=r"double_support_ratio = 0.01 is out of range"):
        plan_spec(WalkSpec("nao-v5", 0.1, 0.6, height=(0.26, 0, 0, 0, 0),
                           gait_params={"double_support_ratio": 0.01}))


def test_the_rule_searches_the_walk_with_its_parameters():
    robot = get_robot("nao-v5")
    assert robot_gait(robot, 0.14, 0.4, swing_height=0.01).swing_height == 0.01
    low = fixed_height("nao-v5", 0.14, 0.4, gait_params=(("swing_height", 0.01),))
    assert low != fixed_height("nao-v5", 0.14, 0.4)
    # the walk's own rule height: height=None resolves through the same search
    from zmpwalk.walking import height_terms
    assert height_terms(WalkSpec("nao-v5", 0.14, 0.4, gait_params={"swing_height": 0.01}))[0] == low
