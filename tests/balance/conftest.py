"""The planned walk the balance test modules build their references on (planned once per robot),
and its reference with the capture-point stepping (shared by the stepping and capture tests)."""

import pytest

from zmpwalk.balance import balance_reference
from zmpwalk.robot import get_robot
from zmpwalk.walking import WalkSpec, prepare_walk


@pytest.fixture(scope="session", params=["nao-v5", "nao-rcss3d"])
def planned_walk(request):
    """``(robot, prepared walk)`` of a 4 s walk at 0.06 m / 0.6 s."""
    return get_robot(request.param), prepare_walk(WalkSpec(request.param, 0.06, 0.6, duration=4.0))


@pytest.fixture(scope="module")
def stepping_walk(planned_walk):
    """``(robot, prepared walk, balance reference with stepping=True)`` of :func:`planned_walk`."""
    robot, w = planned_walk
    return robot, w, balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso, stepping=True)
