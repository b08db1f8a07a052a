"""The planned walk both balance test modules build their references on (planned once per robot)."""

import pytest

from zmpwalk.robot import get_robot
from zmpwalk.walking import WalkSpec, prepare_walk


@pytest.fixture(scope="session", params=["nao-v5", "nao-rcss3d"])
def planned_walk(request):
    """``(robot, prepared walk)`` of a 4 s walk at 0.06 m / 0.6 s."""
    return get_robot(request.param), prepare_walk(WalkSpec(request.param, 0.06, 0.6, duration=4.0))
