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
    assert rep["touch_average"] is True  # the feedback's default (issue 12)
    assert rep["pushes"] == [{"t_s": 2.5, "force_N": [30.0, 0.0, 0.0], "duration_s": 0.05,
                              "impulse_Ns": pytest.approx(1.5)}]
    assert rep["fallen"] is False and rep["time_to_fall_s"] == pytest.approx(4.0)
    assert 0.0 <= rep["cop_in_support_ss"] <= 1.0


def test_touch_average_off_reads_the_last_physics_step(capsys):
    docs = {}
    for value in ("on", "off"):
        assert main([*WALK, "--json", "--feedback", "on", "--touch-average", value]) == 0
        docs[value] = json.loads(capsys.readouterr().out)
    assert docs["on"]["touch_average"] is True and docs["off"]["touch_average"] is False
    assert docs["on"]["status"] == docs["off"]["status"] == "ok"
    assert docs["on"]["sum_tau2"] != docs["off"]["sum_tau2"]  # the controller saw other readings
    assert main([*WALK, "--json", "--feedback", "off"]) == 0
    assert "touch_average" not in json.loads(capsys.readouterr().out)  # open loop: no such key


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


def test_schedule_takes_disturbances(capsys):
    """A schedule is pushed and its model varied like a constant-speed walk (open loop here)."""
    rc = main(["walk", "--robot", "nao-v5", "--schedule", "0:0.06,0.6; 2:0.08,0.6", "--duration", "6",
               "--height", "fixed", "--push", "2.5:20,0,0:0.05", "--mass-scale", "1.05", "--json"])
    rep = json.loads(capsys.readouterr().out)
    assert rc == 0 and rep["status"] == "ok" and rep["feedback"] is False
    assert rep["mass_scale"] == 1.05 and rep["friction"] is None
    assert rep["pushes"] == [{"t_s": 2.5, "force_N": [20.0, 0.0, 0.0], "duration_s": 0.05,
                              "impulse_Ns": pytest.approx(1.0)}]
    rc = main(["walk", "--robot", "nao-v5", "--schedule", "0:0.06,0.6; 2:0.08,0.6", "--duration", "6",
               "--height", "fixed", "--push", "7:20,0,0:0.05"])
    out, err = capsys.readouterr()
    assert rc == 2 and out == "" and err == ("zmpwalk: error: push time = 7 s is out of range; expected "
                                             "0 <= T < 6 s (the walk's duration)\n")


# --- issue 11: schedules with the feedback, foot roll and per-command gaits --------------------

SCHEDULE = ["walk", "--robot", "nao-v5", "--schedule", "0:0.06,0.6; 2:0.10,0.6", "--duration", "6",
            "--height", "fixed"]


def test_schedule_with_feedback_and_a_segment_gait(capsys):
    rc = main([*SCHEDULE, "--json", "--feedback", "on", "--segment-param", "2:swing_height=0.01",
               "--segment-param", "2:double_support_ratio=0.05", "--height-rise", "step"])
    rep = json.loads(capsys.readouterr().out)
    assert rc == 0 and rep["status"] == "ok" and rep["fallen"] is False
    assert rep["feedback"] is True and rep["capture_step"] is True and rep["height_rise"] == "step"
    assert rep["touch_average"] is True and rep["integrator"] == "euler" and rep["substeps"] == 8
    assert rep["gait_options"] == {"foot_roll": None, "motor_safe": True, "gait_params": {},
                                   "segments": [{"t_s": 2.0, "params": {"double_support_ratio": 0.05,
                                                                        "swing_height": 0.01}}]}
    seg = rep["segments"]
    assert [s["step_length_m"] for s in seg] == [0.06, 0.10]
    assert max(s["peak_target_speed_ratio"] for s in seg) == rep["peak_target_speed_ratio"]
    assert all(s["peak_target_speed_joint"] for s in seg)


@pytest.mark.parametrize("extra, message", [
    (["--segment-param", "2:swing_height"], r"argument --segment-param: '2:swing_height' is not "
     r"T:NAME=VALUE\[,NAME=VALUE\.\.\.\], e\.g\. 9:foot_roll=1,toe_off_angle=0\.25"),
    (["--segment-param", "2:zmp_offset_x=0.01"], r"argument --segment-param: '2:zmp_offset_x=0\.01': "
     r"segment parameter zmp_offset_x at 2 s is shared by the whole walk; expected one of foot_roll, .*"),
    (["--segment-param", "3:swing_height=0.01"], r"segment options at 3 s name no command; "
     r"expected a command time of the schedule \(0, 2 s\)"),
    (["--capture-step", "off"], r"--capture-step off is part of the balance feedback; expected "
     r"--feedback on with it"),
    (["--feedback", "on", "--touch-average", "off"], r"--touch-average applies to constant-speed "
     r"walks; expected no --touch-average with --schedule"),
])
def test_schedule_option_errors_exit_2(capsys, extra, message):
    rc = main([*SCHEDULE, *extra])
    out, err = capsys.readouterr()
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and re.fullmatch(r"zmpwalk: error: (" + message + ")\n", err), err


def test_segment_options_need_a_schedule(capsys):
    rc = main([*WALK, "--height-rise", "step"])
    err = capsys.readouterr().err
    assert rc == 2 and err == ("zmpwalk: error: --segment-param and --height-rise are options of a "
                               "--schedule; expected --schedule with them (or --gait-param for a "
                               "constant-speed walk)\n")
