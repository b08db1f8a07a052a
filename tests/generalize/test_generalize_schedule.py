"""Speed schedules: exact parse errors, room for every command, refusal outside the region."""

import pytest
from gen_helpers import fake_doc, fake_rule

import zmpwalk.generalize.height_model as hm
from zmpwalk.errors import InvalidParameter
from zmpwalk.generalize import OutsideSupport, fit_height_model, from_results
from zmpwalk.schedule import Command, format_schedule, parse_schedule, plan_schedule


def test_parse_and_format_round_trip():
    cmds = parse_schedule(" 0:0.06,0.6;4: 0.10 ,0.7 ; 8:0.12,0.8;")
    assert cmds == (Command(0.0, 0.06, 0.6), Command(4.0, 0.10, 0.7), Command(8.0, 0.12, 0.8))
    assert format_schedule(cmds) == "0:0.06,0.6; 4:0.1,0.7; 8:0.12,0.8"
    assert parse_schedule(format_schedule(cmds)) == cmds


@pytest.mark.parametrize("text,message", [
    ("", "schedule '' is empty; expected entries T:L,P (time [s]: step length [m], step period "
         "[s]) separated by ';'"),
    ("0:0.06,0.6; 4:0.1", "schedule entry 2 '4:0.1' is not T:L,P (time [s]: step length [m], "
                          "step period [s])"),
    ("0:0.06,0.6;;4:0.1,0.6", "schedule entry 2 '' is not T:L,P"),
    ("0-0.06,0.6", "schedule entry 1 '0-0.06,0.6' is not T:L,P"),
    ("0:0.06,0.6; 4:0.1,x", "schedule entry 2 '4:0.1,x': 'x' is not a number"),
    ("0:0.06,nan", "schedule entry 1 '0:0.06,nan': 'nan' is not finite"),
    ("1:0.06,0.6", "schedule entry 1 '1:0.06,0.6' starts at 1 s; expected the first command at 0 s"),
    ("0:0.06,0.6; 4:0.1,0.6; 4:0.12,0.8",
     "schedule entry 3 '4:0.12,0.8' at 4 s does not come after entry 2 at 4 s; expected strictly "
     "increasing times"),
    ("0:0.06,0.6; 5:0.1,0.6; 4:0.12,0.8", "schedule entry 3 '4:0.12,0.8' at 4 s does not come "
                                          "after entry 2 at 5 s"),
    ("0:0.4,0.6", "schedule entry 1 '0:0.4,0.6': step length 0.4 m is out of range; expected "
                  "0 <= L <= 0.3 m"),
    ("0:0.06,0.1", "schedule entry 1 '0:0.06,0.1': step period 0.1 s is out of range; expected "
                   "0.2 <= P <= 2 s"),
])
def test_malformed_schedules_name_the_entry(text, message):
    with pytest.raises(InvalidParameter) as info:
        parse_schedule(text)
    assert str(info.value).startswith(message), str(info.value)


def test_every_command_needs_two_steps():
    with pytest.raises(InvalidParameter) as info:
        plan_schedule("nao-v5", parse_schedule("0:0.06,0.6; 4:0.1,0.6; 4.5:0.12,0.8"), 12,
                      heights="fixed")
    assert str(info.value) == (
        "the command at 4 s (0.1 m, 0.6 s) gets 1 step before the command at 4.5 s; expected at "
        "least 2 (space the commands further apart or walk longer)")
    with pytest.raises(InvalidParameter, match=r"^the command at 8 s \(0\.12 m, 0\.8 s\) gets 0 "
                       r"steps before the walk stops \(duration 9 s\)"):
        plan_schedule("nao-v5", parse_schedule("0:0.06,0.6; 8:0.12,0.8"), 9, heights="fixed")
    with pytest.raises(InvalidParameter, match=r"^the command at 12 s is not before the end of the "
                       r"walk at 10 s"):
        plan_schedule("nao-v5", parse_schedule("0:0.06,0.6; 12:0.12,0.8"), 10, heights="fixed")


def test_a_speed_outside_the_region_is_refused(monkeypatch):
    monkeypatch.setattr(hm, "rule_height", fake_rule)
    model = fit_height_model(from_results(fake_doc()), "linear")
    with pytest.raises(OutsideSupport, match=r"^speed \(0\.14 m, 0\.4 s\) is outside the region"):
        plan_schedule("nao-v5", parse_schedule("0:0.06,0.6; 4:0.14,0.4"), 10, model=model)
