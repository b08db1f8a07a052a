"""benchmarks/bench_cop_levers.py: --opt takes MjOption fields by name, with exact messages for bad
ones; its document records the physics the walks ran on."""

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


def test_document_records_the_physics_and_options(levers, monkeypatch):
    """A run on a finer step (ZMPWALK_PHYSICS) says so in its file: without it a convergence
    check's rows could not be told from the project's physics."""
    monkeypatch.setenv("ZMPWALK_PHYSICS", "euler:0.0003125")
    doc = levers.document({"base": {}}, [("cone", mujoco.mjtCone.mjCONE_ELLIPTIC)], 1.0, [], {})
    assert doc["physics"]["sim_dt_s"] == 0.0003125
    assert doc["physics"]["substeps"] == 16
    assert doc["physics"]["source"] == "ZMPWALK_PHYSICS"
    assert doc["model_options"] == {"cone": "elliptic"}
    monkeypatch.delenv("ZMPWALK_PHYSICS")
    assert levers.document({}, [], 1.0, [], {})["physics"]["sim_dt_s"] == 0.000625
