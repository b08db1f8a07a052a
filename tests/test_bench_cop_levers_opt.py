"""benchmarks/bench_cop_levers.py --opt: MjOption fields by name, with exact messages for bad ones."""

import argparse
import importlib.util
import sys
from pathlib import Path

import mujoco
import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


@pytest.fixture(scope="module")
def levers():
    sys.path.insert(0, str(BENCH))  # it imports bench_zmp_tracking's mode parser at run time
    try:
        spec = importlib.util.spec_from_file_location("bench_cop_levers", BENCH / "bench_cop_levers.py")
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        yield mod
    finally:
        sys.path.remove(str(BENCH))


def test_opt_values_take_the_field_type(levers):
    assert levers._parse_opt("cone=elliptic") == ("cone", mujoco.mjtCone.mjCONE_ELLIPTIC)
    assert levers._parse_opt("cone=pyramidal") == ("cone", mujoco.mjtCone.mjCONE_PYRAMIDAL)
    name, value = levers._parse_opt("impratio=10")
    assert (name, value, type(value)) == ("impratio", 10.0, float)
    name, value = levers._parse_opt("noslip_iterations=5")
    assert (name, value, type(value)) == ("noslip_iterations", 5, int)


@pytest.mark.parametrize("text, message", [
    ("foo=1", "--opt 'foo=1': expected NAME=VALUE with NAME a field of mujoco.MjOption "
              "(e.g. cone=elliptic, impratio=10)"),
    ("impratio", "--opt 'impratio': expected NAME=VALUE with NAME a field of mujoco.MjOption "
                 "(e.g. cone=elliptic, impratio=10)"),
    ("cone=round", "--opt cone=round: expected pyramidal or elliptic"),
    ("impratio=high", "--opt 'impratio=high': 'high' is not a number"),
    ("noslip_iterations=2.5", "--opt 'noslip_iterations=2.5': noslip_iterations takes a whole number"),
])
def test_bad_opt_names_the_value(levers, text, message):
    with pytest.raises(argparse.ArgumentTypeError) as exc:
        levers._parse_opt(text)
    assert str(exc.value) == message
