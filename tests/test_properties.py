"""Property-based tests (Hypothesis) of the validators and the CLI's argument parsers.

For any input, a validator returns a value inside its range or raises InvalidParameter with a
one-line message that names the parameter; an argparse type returns a valid value or raises
ArgumentTypeError (one line); nothing else escapes. Seeded (``derandomize``) so CI is stable.
"""

from __future__ import annotations

import argparse
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from zmpwalk.cli import common
from zmpwalk.cli.transition_cmd import speed
from zmpwalk.cli.walk_cmd import height_arg, schedule_arg, size_arg
from zmpwalk.errors import CheckpointError, InvalidParameter, ZmpWalkError
from zmpwalk.gait.height import check_height_terms
from zmpwalk.learn.checkpoint import load_checkpoint, save_checkpoint
from zmpwalk.limits import HEIGHT_AMPLITUDE_MAX, HEIGHT_C_MAX, SEED, TRIALS
from zmpwalk.validate import check_int, check_range, check_video_size

SETTINGS = settings(max_examples=150, derandomize=True, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30))
#: Text that looks like numbers, lists and sizes as often as like garbage.
tokens = st.one_of(
    st.text(max_size=30),
    st.from_regex(r"-?[0-9]{0,4}(\.[0-9]{0,3})?(e[+-]?[0-9]{1,3})?", fullmatch=True),
    st.lists(st.one_of(st.floats().map(repr), st.sampled_from(["nan", "inf", "", " ", "x"])),
             max_size=7).map(",".join),
    st.tuples(st.integers(-2000, 2000), st.integers(-2000, 2000)).map(lambda t: f"{t[0]}x{t[1]}"),
)


def _one_line(exc: BaseException) -> None:
    assert "\n" not in str(exc) and str(exc)


@SETTINGS
@given(numbers, st.floats(-1e6, 1e6), st.floats(0, 1e6))
def test_check_range_accepts_exactly_the_interval(v, lo, width):
    hi = lo + width
    try:
        out = check_range("x", v, lo, hi, "m")
    except InvalidParameter as exc:
        _one_line(exc)
        assert str(exc).startswith("x = ")
        assert not (math.isfinite(float(v)) and lo <= float(v) <= hi)
    else:
        assert lo <= out <= hi and math.isfinite(out)


@SETTINGS
@given(st.one_of(numbers, st.text(max_size=12), st.booleans(), st.none()))
def test_check_int_gives_an_int_in_range_or_a_named_error(v):
    try:
        out = check_int("trials", v, *TRIALS)
    except InvalidParameter as exc:
        _one_line(exc)
        assert str(exc).startswith("trials = ")
    else:
        assert type(out) is int and TRIALS[0] <= out <= TRIALS[1]


@SETTINGS
@given(st.lists(numbers, min_size=0, max_size=7))
def test_height_terms_are_finite_and_bounded(vec):
    try:
        out = check_height_terms(vec)
    except InvalidParameter as exc:
        _one_line(exc)
    else:
        assert len(out) == 5 and all(math.isfinite(x) for x in out)
        assert out[0] <= HEIGHT_C_MAX and all(abs(a) <= HEIGHT_AMPLITUDE_MAX for a in out[1:])


PARSERS = {
    "finite_float": common.finite_float,
    "float_list5": common.float_list(5),
    "int_in_seed": common.int_in("seed", SEED),
    "height_arg": height_arg,
    "size_arg": size_arg,
    "speed": speed,
    "schedule_arg": schedule_arg,
    "scheduler_url": common.scheduler_url,
}


@pytest.mark.parametrize("name", sorted(PARSERS))
def test_parsers_return_valid_values_or_one_line_errors(name):
    parse = PARSERS[name]

    @SETTINGS
    @given(tokens)
    def check(text):
        try:
            v = parse(text)
        except argparse.ArgumentTypeError as exc:
            _one_line(exc)
            return
        if name == "finite_float":
            assert math.isfinite(v)
        elif name == "float_list5":
            assert len(v) == 5 and all(math.isfinite(x) for x in v)
        elif name == "int_in_seed":
            assert SEED[0] <= v <= SEED[1]
        elif name == "size_arg":
            assert check_video_size(v) == v
        elif name == "speed":
            assert 0 <= v[0] <= 0.3 and 0.2 <= v[1] <= 2.0

    check()


@SETTINGS
@given(st.binary(max_size=400))
def test_any_bytes_are_a_checkpoint_or_a_checkpoint_error(tmp_path_factory, data):
    p = tmp_path_factory.mktemp("ck") / "c.pkl"
    p.write_bytes(data)
    try:
        load_checkpoint(p)
    except CheckpointError as exc:
        _one_line(exc)
        assert "is not a checkpoint of this run" in str(exc)


@SETTINGS
@given(st.integers(0, 10**6), st.integers(0, 7))
def test_any_flipped_bit_of_a_checkpoint_is_caught(tmp_path_factory, pos, bit):
    p = tmp_path_factory.mktemp("ck") / "c.pkl"
    save_checkpoint(p, {"iteration": 3, "mean": [0.1, 0.2]})
    data = bytearray(p.read_bytes())
    data[pos % len(data)] ^= 1 << bit
    p.write_bytes(bytes(data))
    with pytest.raises(CheckpointError, match="is not a checkpoint of this run"):
        load_checkpoint(p)


@SETTINGS
@given(st.text(max_size=80))
def test_schedule_parser_never_raises_anything_else(text):
    from zmpwalk.schedule.parse import parse_schedule

    try:
        parse_schedule(text)
    except ZmpWalkError as exc:
        _one_line(exc)
