"""Shared validation messages: exact texts, since every module relies on them."""

import math

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.validate import check_array_finite, check_choice, check_finite, check_range


def test_check_range_message_names_value_and_range():
    with pytest.raises(InvalidParameter) as exc:
        check_range("step_period", 3.0, 0.2, 2.0, "s")
    assert str(exc.value) == "step_period = 3 s is out of range; expected 0.2 <= step_period <= 2"


def test_open_bounds_and_nan():
    with pytest.raises(InvalidParameter, match=r"^z = 0 m is out of range; expected 0 < z$"):
        check_range("z", 0.0, 0.0, None, "m", lo_open=True)
    with pytest.raises(InvalidParameter, match=r"^x = nan m is not finite$"):
        check_finite("x", math.nan, "m")
    assert check_range("x", 1.0, 0.0, 2.0) == 1.0


def test_choice_and_array():
    with pytest.raises(InvalidParameter, match=r"^robot = 'x' is not a valid choice; expected one of 'a', 'b'$"):
        check_choice("robot", "x", ("a", "b"))
    with pytest.raises(InvalidParameter, match=r"^q\[1, 0\] = inf is not finite$"):
        check_array_finite("q", np.array([[0.0], [np.inf]]))
