"""``zmpwalk robot info`` smoke tests."""

from __future__ import annotations

import json

import pytest

from zmpwalk.cli.main import main


@pytest.mark.parametrize(("name", "mass", "n_act"), [("nao-v5", 5.30535, 23), ("nao-rcss3d", 4.6071, 22)])
def test_robot_info_json(capsys, name, mass, n_act):
    assert main(["robot", "info", "--robot", name, "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["name"] == name
    assert info["mjcf"].endswith(name.replace("-", "_") + ".xml")
    assert info["total_mass_kg"] == pytest.approx(mass, abs=1e-9)
    assert info["n_actuators"] == n_act
    assert "LKneePitch" in info["joint_names"]
    assert 0.25 < info["standing_com_height_m"] < 0.30


def test_robot_info_text(capsys):
    assert main(["robot", "info", "--robot", "nao-v5"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("name: nao-v5\nmjcf: ")
    assert "total_mass_kg: 5.30535\n" in out and "n_actuators: 23\n" in out


def test_robot_info_bad_robot_is_one_line_exit_2(capsys):
    assert main(["robot", "info", "--robot", "nao-v6"]) == 2
    err = capsys.readouterr().err
    assert err == (
        "zmpwalk: error: argument --robot: invalid choice: 'nao-v6' (choose from 'nao-v5', 'nao-rcss3d')\n"
    )
