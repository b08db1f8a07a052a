"""The fixed-height rule checks the walk's own (multi-body corrected) chain (issue 11).

nao-rcss3d at 0.18 m / 0.6 s: the pendulum plan's rule height (240.273 mm) is in reach, but the
corrected walk there leaves LAnklePitch by 1.57e-5 rad, so learning had no start (every lower
fixed height leaves it by more). The corrected chain is in reach only in a window ~0.05 mm wide
above it (the hip pitch limit closes it), which the rule now finds. Since the swing presets
(:mod:`zmpwalk.walking.swing_choice`) that cell walks the "fast" swing by default; the test pins
the standard swing, where the defect was.
"""

import pytest

from zmpwalk.errors import Unreachable
from zmpwalk.robot import get_robot
from zmpwalk.walking import WalkSpec, fixed_height, height_terms
from zmpwalk.walking.chain import plan_and_targets
from zmpwalk.walking.height_rule import FINE_STEP, HEIGHT_TOLERANCE
from zmpwalk.walking.swing_choice import preset_fields

CELL = ("nao-rcss3d", 0.18, 0.6)
PENDULUM_RULE = 0.24027262758161239  #: the rule of the pendulum plan alone (before issue 11)
STANDARD = tuple(sorted(preset_fields(CELL[0], "standard").items()))  #: the swing of the defect


def _corrected(h):
    return plan_and_targets(get_robot(CELL[0]), CELL[1], CELL[2], (h, 0, 0, 0, 0), 10.0, multibody=True,
                            gait_params=STANDARD)


def test_rule_is_in_reach_on_the_corrected_chain():
    pend = fixed_height(*CELL, multibody=False, gait_params=STANDARD)
    assert pend == PENDULUM_RULE
    with pytest.raises(Unreachable, match="LAnklePitch"):
        _corrected(pend)  # the defect: the pendulum rule's height is out of the walk's reach
    h = fixed_height(*CELL, gait_params=STANDARD)
    _corrected(h)  # raises if out of reach
    assert 0 < h - pend <= HEIGHT_TOLERANCE  # within the bisection's tolerance, above it
    assert round((h - pend) / FINE_STEP, 6).is_integer()
    assert height_terms(WalkSpec(*CELL, gait_params=STANDARD))[0] == h  # the walk's: corrected
    assert height_terms(WalkSpec(*CELL, multibody=False, gait_params=STANDARD))[0] == pend


def test_rule_unchanged_where_the_corrected_chain_is_in_reach():
    # nao-v5 0.10 / 0.6 (the default walk): the check passes at the pendulum rule
    assert fixed_height("nao-v5", 0.10, 0.6) == fixed_height("nao-v5", 0.10, 0.6, multibody=False)
