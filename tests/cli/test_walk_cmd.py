"""``zmpwalk walk``: JSON terms by name, plot and video files, one-line errors with exit code 2."""

import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest

from zmpwalk.cli.main import main
from zmpwalk.generalize import load_model
from zmpwalk.jsonsafe import json_safe

#: Key names the issue fixes for ``--json`` (plus the runner's other terms).
ISSUE_KEYS = {"sum_tau2", "joule_energy_J", "mech_work_J", "cot", "distance_m", "fallen",
              "time_to_fall_s", "zmp_rms_error_m", "tracking_rms_rad"}
WALK = ["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.4",
        "--duration", "3"]


def _strict_json(text: str) -> dict:
    def reject(name):
        raise AssertionError(f"non-standard JSON constant {name}")

    return json.loads(text, parse_constant=reject)


def test_walk_json_plot_video(tmp_path, capsys):
    png, mp4 = tmp_path / "figs" / "walk.png", tmp_path / "vid" / "deep" / "walk.mp4"
    rc = main([*WALK, "--json", "--plot", str(png), "--video", str(mp4), "--video-size", "160x120"])
    out = capsys.readouterr().out
    assert rc == 0
    rep = _strict_json(out)
    assert ISSUE_KEYS <= rep.keys()
    assert rep["status"] == "ok" and rep["message"] == ""
    assert rep["height_rule"] == "fixed" and len(rep["height_m"]) == 5
    assert 0.2 < rep["height_m"][0] < 0.3 and rep["height_m"][1:] == [0.0] * 4
    b = rep["baseline_height"]  # the simulated search: the chosen height walked, none above it
    assert b["height_m"] == rep["height_m"][0] and b["probes"][0]["height_m"] == b["rule_height_m"]
    assert all(not p["stays_up"] for p in b["probes"] if p["height_m"] > b["height_m"])
    assert rep["multibody"] is True and rep["multibody_zmp_max_error_m"] < 5e-4
    assert isinstance(rep["fallen"], bool)
    for key in ISSUE_KEYS - {"fallen", "cot"}:
        assert isinstance(rep[key], float) and math.isfinite(rep[key]), key
    assert rep["files"] == {"plot": str(png), "video": str(mp4)}
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 50_000
    assert mp4.stat().st_size > 1_000
    names = sorted(p.name for p in tmp_path.rglob("*"))
    assert names == ["deep", "figs", "vid", "walk.mp4", "walk.png"]  # no temporary files left


def test_walk_table_with_given_height(capsys):
    rc = main([*WALK, "--height", "0.25,0,0.002,0,0"])
    out = capsys.readouterr().out
    assert rc == 0
    assert out.startswith("nao-v5: step 0.06 m every 0.4 s for 3 s, height C,b1,b2,a1,a2 = "
                          "0.2500, 0.0000, 0.0020, 0.0000, 0.0000 m (given)\nstatus: ok\n")
    assert re.search(r"^  sum_tau2 +[0-9.e+]+ N\^2 m\^2$", out, re.M)
    assert re.search(r"^  fallen +(True|False)$", out, re.M)
    assert re.search(r"^  friction +the model's$", out, re.M)  # not set: the model's own, not a NaN


def test_term_lines_name_a_missing_value():
    from zmpwalk.cli.walk_cmd import _term_lines

    lines = _term_lines({"cot": None, "friction": None, "files": {}}, ["cot", "friction"])
    assert lines == ["  cot                       inf/undefined", "  friction                    the model's"]


def test_json_safe_makes_non_finite_null():
    rep = json_safe({"cot": float("inf"), "a": np.float64(1.5), "n": [np.nan, np.int64(3)],
                     "ok": np.bool_(True)})
    assert json.dumps(rep, allow_nan=False) == '{"cot": null, "a": 1.5, "n": [null, 3], "ok": true}'


def test_simulation_failure_exits_1_after_printing(monkeypatch, capsys):
    import zmpwalk.sim.episode as episode

    def failing(spec, *, record=True):
        return episode.EpisodeResult(spec, "simulation_error", "non-finite simulation state at t = 1.000 s")

    monkeypatch.setattr(episode, "run_episode", failing)
    rc = main([*WALK, "--height", "0.25,0,0,0,0", "--json", "--feedback", "off"])
    out, err = capsys.readouterr()
    assert rc == 1
    assert _strict_json(out)["status"] == "simulation_error"
    assert err == "zmpwalk: error: simulation failed: non-finite simulation state at t = 1.000 s\n"


BASE = ["walk", "--robot", "nao-v5", "--step-length", "0.1", "--step-period", "0.4", "--duration", "3"]


@pytest.mark.parametrize(
    "args,pattern",
    [
        (["walk", "--robot", "nao-v6", "--step-length", "0.1", "--step-period", "0.4"],
         r"argument --robot: invalid choice: 'nao-v6' \(choose from 'nao-v5', 'nao-rcss3d'\)$"),
        (["walk", "--robot", "nao-v5", "--step-length", "nan", "--step-period", "0.4"],
         r"argument --step-length: 'nan' is not finite$"),
        (["walk", "--robot", "nao-v5", "--step-length", "0.1", "--step-period", "5"],
         r"step_period = 5 s is out of range; expected 0\.2 <= step_period <= 2$"),
        ([*BASE, "--height=-0.1,0,0,0,0"],
         r"cannot plan nao-v5 at 0\.1 m / 0\.4 s: C = -0\.1 m is infeasible; "
         r"expected a CoM height C > 0$"),
        ([*BASE, "--height", "0.26,0,0.05,0,0"],
         r"cannot plan nao-v5 at 0\.1 m / 0\.4 s: g \+ zdd = -[0-9.]+ m/s\^2 at t = [0-9.]+ s "
         r"is infeasible \(the CoM would fall faster than gravity\); expected g \+ zdd > 0$"),
        ([*BASE, "--height", "nan,0,0,0,0"], r"argument --height: 'nan' is not finite$"),
        ([*BASE, "--height", "0.26"],
         r"argument --height: '0\.26' is neither 'fixed', 'rule', 'learned' nor 5 comma-separated values "
         r"C,b1,b2,a1,a2$"),
        (["walk", "--robot", "nao-v5", "--step-length", "0.3", "--step-period", "0.4"],
         r"cannot plan nao-v5 at 0\.3 m / 0\.4 s: .*out of reach.*$"),
        ([*BASE, "--video", "v.mp4", "--video-size", "100x100"],
         r"argument --video-size: video size = 100x100 px is invalid; expected multiples of 8 within 16\.\.1280 x "
         r"16\.\.720 \(the offscreen buffer\)$"),
    ],
    ids=["robot", "nan", "period", "negative-C", "g+zdd", "nan-height", "height-format",
         "unreachable", "video-size"],
)
def test_bad_input_exits_2_with_one_line(tmp_path, monkeypatch, capsys, args, pattern):
    monkeypatch.chdir(tmp_path)
    rc = main([*args, "--plot", "w.png"])
    out, err = capsys.readouterr()
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and re.match(r"zmpwalk: error: " + pattern, err.rstrip("\n")), err
    assert list(tmp_path.iterdir()) == []


def test_unreachable_step_from_console_has_no_traceback():
    proc = subprocess.run(
        [sys.executable, "-m", "zmpwalk.cli.main", *BASE[:3], "--step-length", "0.3",
         "--step-period", "0.4"], capture_output=True, text=True,
    )
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith("zmpwalk: error: cannot plan nao-v5 at 0.3 m / 0.4 s: ")
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr


def test_help_says_how_to_pass_a_negative_height(capsys):
    with pytest.raises(SystemExit):
        main(["walk", "--help"])
    assert "--height=..." in " ".join(capsys.readouterr().out.split())


# --- issue 7: --height learned and --schedule -------------------------------------------------

# The region is the shipped table's (it changes when the tables are regenerated); the speed
# outside it is a 0.18 m step, which neither robot's table holds.
V5_REGION = re.escape(load_model("nao-v5").region.describe())
SCHED = ["walk", "--robot", "nao-v5", "--schedule"]


def test_walk_with_learned_height(capsys):
    from zmpwalk.generalize import load_model

    rc = main(["walk", "--robot", "nao-v5", "--step-length", "0.08", "--step-period", "0.7",
               "--duration", "4", "--height", "learned", "--json"])
    rep = _strict_json(capsys.readouterr().out)
    assert rc == 0 and rep["status"] == "ok" and rep["height_rule"] == "learned"
    model = load_model("nao-v5")
    assert rep["height_model"] == model.spec
    np.testing.assert_allclose(rep["height_m"], model.predict(0.08, 0.7, duration=4.0), atol=1e-12)


def test_scheduled_walk_json_plot_video(tmp_path, monkeypatch, capsys):
    import zmpwalk.sim.video as video

    rendered = []

    def fake_video(path, record, robot, *, size):  # rendering is tested by test_walk_json_plot_video
        rendered.append((len(record.t), robot, size))
        open(path, "wb").write(b"mp4")

    monkeypatch.setattr(video, "write_episode_video", fake_video)
    png, mp4 = tmp_path / "s.png", tmp_path / "s.mp4"
    rc = main([*SCHED, "0:0.06,0.6; 2.5:0.08,0.6; 5:0.1,0.7", "--duration", "9", "--json",
               "--plot", str(png), "--video", str(mp4), "--video-size", "160x120"])
    rep = _strict_json(capsys.readouterr().out)
    assert rc == 0 and rep["status"] == "ok" and rep["fallen"] is False
    assert rep["schedule"] == "0:0.06,0.6; 2.5:0.08,0.6; 5:0.1,0.7"
    assert rep["height_rule"] == "learned" and rep["guard_lowered_m"] >= 0.0
    assert [c["t_s"] for c in rep["commands"]] == [0.0, 2.5, 5.0]
    assert all(c["steps"] >= 2 for c in rep["commands"])
    firsts = [c["first_step_s"] for c in rep["commands"]]
    assert firsts[1] >= 2.5 and firsts[2] >= 5.0
    # the segments split the episode's own sum_tau2 (tol: float summation order)
    assert sum(s["sum_tau2"] for s in rep["segments"]) == pytest.approx(rep["sum_tau2"], rel=1e-9)
    assert rep["files"] == {"plot": str(png), "video": str(mp4)}
    assert png.stat().st_size > 50_000 and mp4.read_bytes() == b"mp4"
    assert len(rendered) == 1 and rendered[0][1:] == ("nao-v5", (160, 120)) and rendered[0][0] > 1000


@pytest.mark.parametrize(
    "args,pattern",
    [
        (["walk", "--robot", "nao-v5", "--step-length", "0.20", "--step-period", "0.6",
          "--height", "learned"],
         r"speed \(0\.2 m, 0\.6 s\) is outside the region the nao-v5 learned heights support; "
         r"expected a speed inside " + V5_REGION + "$"),
        ([*SCHED, "0:0.06,0.6; 4:0.1"],
         r"argument --schedule: schedule entry 2 '4:0\.1' is not T:L,P \(time \[s\]: step length "
         r"\[m\], step period \[s\]\)$"),
        ([*SCHED, "0:0.06,0.6; 4:0.1,0.6; 3:0.12,0.8"],
         r"argument --schedule: schedule entry 3 '3:0\.12,0\.8' at 3 s does not come after entry "
         r"2 at 4 s; expected strictly increasing times$"),
        ([*SCHED, "2:0.06,0.6"],
         r"argument --schedule: schedule entry 1 '2:0\.06,0\.6' starts at 2 s; expected the first "
         r"command at 0 s$"),
        ([*SCHED, "0:0.06,0.6; 4:0.10,0.3"],
         r"speed \(0\.1 m, 0\.3 s\) is outside the region the nao-v5 learned heights support; "
         r"expected a speed inside " + V5_REGION + "$"),
        ([*SCHED, "0:0.06,0.6; 4:0.1,0.6; 4.5:0.12,0.8"],
         r"the command at 4 s \(0\.1 m, 0\.6 s\) gets 1 step before the command at 4\.5 s; "
         r"expected at least 2 \(space the commands further apart or walk longer\)$"),
        ([*SCHED, "0:0.06,0.6", "--step-length", "0.1"],
         r"--schedule replaces --step-length and --step-period; expected one or the other$"),
        ([*SCHED, "0:0.06,0.6", "--height", "0.25,0,0,0,0"],
         r"--schedule takes --height learned or fixed; expected no Fourier coefficients "
         r"\(each speed has its own\)$"),
        (["walk", "--robot", "nao-v5", "--step-period", "0.4"],
         r"the following arguments are required: --step-length \(or --schedule\)$"),
    ],
    ids=["learned-outside", "schedule-syntax", "schedule-order", "schedule-start",
         "schedule-outside", "schedule-too-close", "schedule-and-speed", "schedule-coefficients",
         "no-speed"],
)
def test_learned_and_schedule_errors_exit_2(tmp_path, monkeypatch, capsys, args, pattern):
    monkeypatch.chdir(tmp_path)
    rc = main([*args, "--plot", "w.png"])
    out, err = capsys.readouterr()
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and re.match(r"zmpwalk: error: " + pattern, err.rstrip("\n")), err
    assert list(tmp_path.iterdir()) == []


def test_rule_height_and_multibody_off(capsys):
    """``--height rule`` walks at the reach rule itself (no search), ``--multibody off`` plans the
    plain pendulum walk."""
    from zmpwalk.walking import fixed_height

    rc = main(["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.6",
               "--duration", "4", "--height", "rule", "--multibody", "off", "--json"])
    rep = _strict_json(capsys.readouterr().out)
    assert rc == 0 and rep["height_rule"] == "rule" and "baseline_height" not in rep
    assert rep["height_m"][0] == fixed_height("nao-v5", 0.06, 0.6, 4.0)
    assert rep["multibody"] is False and "multibody_zmp_max_error_m" not in rep


def test_sim_dt_study_option(capsys):
    from zmpwalk.sim.model import SIM_DT

    assert main([*WALK, "--json"]) == 0
    assert _strict_json(capsys.readouterr().out)["sim_dt_s"] == SIM_DT
    assert main([*WALK, "--json", "--sim-dt", str(SIM_DT / 2)]) == 0
    rep = _strict_json(capsys.readouterr().out)
    assert rep["sim_dt_s"] == SIM_DT / 2 and rep["status"] == "ok"
    assert main([*WALK, "--sim-dt", "0.002"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("zmpwalk: error: sim_dt = 0.002 s does not divide the control period")
    assert err.count("\n") == 1


def test_integrator_study_option(capsys):
    assert main([*WALK, "--json"]) == 0
    default = _strict_json(capsys.readouterr().out)
    assert (default["integrator"], default["sim_dt_s"], default["substeps"]) == ("euler", 0.000625, 8)
    assert main([*WALK, "--json", "--integrator", "euler"]) == 0  # naming the default changes nothing
    assert _strict_json(capsys.readouterr().out)["sum_tau2"] == default["sum_tau2"]
    assert main([*WALK, "--json", "--integrator", "implicitfast", "--sim-dt", "0.00125"]) == 0
    rep = _strict_json(capsys.readouterr().out)  # the previous default
    assert rep["integrator"] == "implicitfast" and rep["sim_dt_s"] == 0.00125 and rep["status"] == "ok"
    assert rep["substeps"] == 4 and rep["sum_tau2"] != default["sum_tau2"]
    assert main([*WALK, "--integrator", "rk4"]) == 2
    assert "invalid choice: 'rk4'" in capsys.readouterr().err
    for value in ("on", "off"):
        assert main([*WALK, "--feedback", "off", "--touch-average", value]) == 2
        assert (f"--touch-average {value} is part of the balance feedback; expected --feedback on "
                "with it") in capsys.readouterr().err


def test_gait_motor_safe_and_foot_roll_options(capsys):
    """The default ``--gait motor-safe`` walks at the speed-keeping rule's height and says so;
    ``--gait quintic`` at the knee-only rule's; foot roll off by default; ``--foot-roll on`` is
    reported."""
    from zmpwalk.walking import fixed_height

    args = ["walk", "--robot", "nao-v5", "--step-length", "0.10", "--step-period", "0.6",
            "--duration", "4", "--height", "rule", "--feedback", "off", "--json"]
    assert main(args) == 0
    safe = _strict_json(capsys.readouterr().out)
    assert safe["gait"] == "motor-safe" and safe["foot_roll"] is False
    assert safe["swing_preset"] == "standard"
    assert safe["height_m"][0] == fixed_height("nao-v5", 0.10, 0.6, 4.0, motor_safe=True)
    assert 0.0 < safe["peak_target_speed_ratio"] <= 1.0  # the rule's speed condition holds
    assert main([*args, "--gait", "motor-safe"]) == 0
    explicit = _strict_json(capsys.readouterr().out)
    assert explicit["gait"] == "motor-safe" and explicit["sum_tau2"] == safe["sum_tau2"]
    assert main([*args, "--gait", "quintic"]) == 0
    rep = _strict_json(capsys.readouterr().out)
    assert rep["gait"] == "quintic" and rep["swing_preset"] is None
    assert rep["height_m"][0] == fixed_height("nao-v5", 0.10, 0.6, 4.0, motor_safe=False)
    assert rep["height_m"][0] != safe["height_m"][0]
    assert main([*args, "--foot-roll", "on"]) == 0
    rolled = _strict_json(capsys.readouterr().out)
    assert rolled["foot_roll"] is True and rolled["swing_preset"] is None


def test_gait_param_option(capsys):
    """``--gait-param NAME=VALUE`` (repeatable) sets the walk's gait parameters, reported under
    ``gait_params``; the default document has no such key; bad input is one line, exit 2."""
    from zmpwalk.walking import fixed_height

    args = ["walk", "--robot", "nao-v5", "--step-length", "0.10", "--step-period", "0.6",
            "--duration", "4", "--height", "rule", "--feedback", "off", "--json"]
    assert main([*args, "--gait-param", "swing_height=0.01", "--gait-param=double_support_ratio=0.05"]) == 0
    rep = _strict_json(capsys.readouterr().out)
    assert rep["gait_params"] == {"double_support_ratio": 0.05, "swing_height": 0.01}
    assert rep["height_m"][0] == fixed_height("nao-v5", 0.10, 0.6, 4.0, gait_params=(
        ("double_support_ratio", 0.05), ("swing_height", 0.01)))
    for bad, needle in ((["--gait-param", "swing_height"], "is not NAME=VALUE"),
                        (["--gait-param", "step_length=0.1"], "'step_length' is not a valid choice"),
                        (["--gait-param", "double_support_ratio=0.01"],
                         "double_support_ratio = 0.01 is out of range")):
        assert main([*args, *bad]) == 2
        err = capsys.readouterr().err
        assert needle in err and err.count("\n") == 1, err
