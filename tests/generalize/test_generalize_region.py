"""Region of support: convex hull of the learned speeds, exact refusal message."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.generalize.region import OutsideSupport, SupportRegion

#: The walkable grid of both robots in the full reproduction: no 0.18 m, no (0.14 m, 0.4 s).
WALKABLE = [(L, T) for L in (0.06, 0.10, 0.14) for T in (0.4, 0.6, 0.8) if (L, T) != (0.14, 0.4)]


def test_hull_corners_and_membership():
    r = SupportRegion.from_speeds(WALKABLE, "nao-v5")
    assert [tuple(v) for v in r.vertices] == [(0.06, 0.4), (0.1, 0.4), (0.14, 0.6), (0.14, 0.8),
                                               (0.06, 0.8)]
    assert all(r.contains(*s) for s in WALKABLE)
    for s in [(0.08, 0.5), (0.07, 0.65), (0.09, 0.75), (0.12, 0.7), (0.12, 0.8), (0.12, 0.5)]:
        assert r.contains(*s), s  # (0.12, 0.5) lies on the hull's edge
    for s in [(0.14, 0.4), (0.12, 0.45), (0.18, 0.6), (0.05, 0.6), (0.10, 0.85), (0.10, 0.35)]:
        assert not r.contains(*s), s
    assert r.distance(0.10, 0.6) < 0 < r.distance(0.14, 0.4)


def test_outside_message_names_speed_and_region():
    r = SupportRegion.from_speeds(WALKABLE, "nao-v5")
    with pytest.raises(OutsideSupport) as info:
        r.check(0.14, 0.4)
    assert str(info.value) == (
        "speed (0.14 m, 0.4 s) is outside the region the nao-v5 learned heights support; "
        "expected a speed inside the convex hull of the learned speeds (0.06 m, 0.4 s), "
        "(0.1 m, 0.4 s), (0.14 m, 0.6 s), (0.14 m, 0.8 s), (0.06 m, 0.8 s) (step length "
        "0.06..0.14 m, period 0.4..0.8 s)")
    assert info.value.speed == (0.14, 0.4)
    assert isinstance(info.value, InvalidParameter)


def test_degenerate_sets_support_only_their_speeds():
    r = SupportRegion.from_speeds([(0.06, 0.6), (0.10, 0.6)])
    assert r.contains(0.06, 0.6) and not r.contains(0.08, 0.6)
    with pytest.raises(InvalidParameter, match="no learned speeds"):
        SupportRegion.from_speeds(np.zeros((0, 2)))


def test_heldout_speeds_cover_the_newly_walkable_part_inside_both_shipped_regions():
    # Issue 11: the held-out table covers speeds in the part the swing presets opened. Every
    # held-out speed must lie inside both shipped regions (else reproduce --heldout skips it),
    # and at least three outside the 15-cell part walkable before (hull of WALKABLE, or > 0.14 m).
    from zmpwalk.generalize import load_model
    from zmpwalk.generalize.heldout import HELDOUT_SPEEDS

    old = SupportRegion.from_speeds(WALKABLE, "nao-v5")
    for robot in ("nao-v5", "nao-rcss3d"):
        region = load_model(robot).region
        assert all(region.contains(*s) for s in HELDOUT_SPEEDS), robot
    new = [s for s in HELDOUT_SPEEDS if not old.contains(*s)]
    assert new == [(0.12, 0.45), (0.15, 0.5), (0.16, 0.7)]
