"""``zmpwalk walk --feedback/--push/--mass-scale/--friction``: JSON fields and exact exit-2 messages."""

import json
import re

import pytest

from zmpwalk.cli.main import main

WALK = ["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.6",
        "--duration", "4"]


def test_pushed_walk_with_feedback_reports_the_push(capsys):
    rc = main([*WALK, "--json", "--feedback", "on", "--push", "2.5:30,0,0:0.05", "--mass-scale", "1.1",
               "--friction", "0.5"])
    rep = json.loads(capsys.readouterr().out)
    assert rc == 0 and rep["status"] == "ok"
    assert rep["feedback"] is True and rep["mass_scale"] == 1.1 and rep["friction"] == 0.5
    assert rep["capture_step"] is True and rep["capture_steps"] >= 0 and rep["max_step_offset_m"] >= 0.0
    assert rep["pushes"] == [{"t_s": 2.5, "force_N": [30.0, 0.0, 0.0], "duration_s": 0.05,
                              "impulse_Ns": pytest.approx(1.5)}]
    assert rep["fallen"] is False and rep["time_to_fall_s"] == pytest.approx(4.0)
    assert 0.0 <= rep["cop_in_support_ss"] <= 1.0


def test_feedback_off_table_lists_the_push(capsys):
    rc = main([*WALK, "--feedback", "off", "--push", "2.5:0,-20,0:0.05"])
    out = capsys.readouterr().out
    assert rc == 0
    assert re.search(r"^  push from 2\.5 s for 0\.05 s: force 0, -20, 0 N \(1 N s\)$", out, re.M)
    assert re.search(r"^  feedback +False$", out, re.M)


@pytest.mark.parametrize("extra, message", [
    (["--push", "2:30,0:0.05"], r"argument --push: push '2:30,0:0\.05' is not T:FX,FY,FZ:D \(time \[s\], "
     r"force \[N\], duration \[s\]\), e\.g\. '2\.0:30,0,0:0\.05'"),
    (["--push", "1:900,0,0:0.05"], r"argument --push: push FX = 900 N is out of range; expected -500 <= FX <= 500"),
    (["--push", "4:30,0,0:0.05"], r"push time = 4 s is out of range; expected 0 <= T < 4 s \(the walk's duration\)"),
    (["--mass-scale", "3"], r"mass scale = 3 is out of range; expected 0\.5 <= K <= 2"),
    (["--mass-scale", "nan"], r"argument --mass-scale: 'nan' is not finite"),
    (["--friction", "0"], r"friction = 0 is out of range; expected 0\.05 <= MU <= 2"),
    (["--feedback", "off", "--capture-step", "on"],
     r"--capture-step on is part of the balance feedback; expected --feedback on with it"),
    (["--feedback", "maybe"], r"argument --feedback: invalid choice: 'maybe' \(choose from 'on', 'off'\)"),
])
def test_bad_values_exit_2_with_one_line(capsys, extra, message):
    rc = main([*WALK, *extra])
    out, err = capsys.readouterr()
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and re.fullmatch(r"zmpwalk: error: " + message + "\n", err), err


def test_schedule_takes_no_disturbance(capsys):
    rc = main(["walk", "--robot", "nao-v5", "--schedule", "0:0.06,0.6", "--push", "1:1,0,0:0.1"])
    out, err = capsys.readouterr()
    assert rc == 2 and err == ("zmpwalk: error: --schedule walks open loop and undisturbed; expected "
                               "no --feedback on, --push, --mass-scale or --friction with it\n")
