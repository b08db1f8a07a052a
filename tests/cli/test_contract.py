"""Issue 13: each example of the issue, and each class, is one line on stderr and exit 2 (or the
documented code), with nothing left behind. In-process (``main(argv)``) unless the case needs
a fresh interpreter."""

from __future__ import annotations

import errno
import re

import pytest

from zmpwalk.cli import main as cli_main
from zmpwalk.cli.main import main
from zmpwalk.learn.checkpoint import save_checkpoint
from zmpwalk.learn.evaluators import FAKE

PLAN = ["plan", "--step-length", "0.1", "--step-period", "0.4", "--duration", "3"]
WALK = ["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.6",
        "--duration", "4"]
LEARN = ["learn", "--robot", "nao-v5", "--step-length", "0.1", "--step-period", "0.4",
         "--iterations", "1", "--popsize", "2", "--workers", "1", "--evaluator", FAKE]
TRANS = ["transition", "--robot", "nao-v5", "--from", "0.06,0.6", "--to", "0.1,0.6", "--at", "4",
         "--trials", "1"]


@pytest.fixture()
def here(arena):
    return arena


def one_line(capsys, rc, code=2, pattern=""):
    out, err = capsys.readouterr()
    assert rc == code, err
    assert out == ""
    assert err.count("\n") == 1 and "Traceback" not in err, err
    prefix = "zmpwalk: internal error: " if code == 3 else "zmpwalk: error: "
    assert err.startswith(prefix), err
    assert re.search(pattern, err), err
    return err


def left(tmp_path):
    return sorted(p.name for p in tmp_path.iterdir() if p.name not in ("D", "F", "P")) + \
        sorted(p.name for p in (tmp_path / "D").iterdir())


@pytest.mark.parametrize("flag, value, pattern", [
    ("--out", "D", r"argument --out: 'D' is a folder; expected a file path"),
    ("--out", "", r"argument --out: '' is empty; expected a file path"),
    ("--out", "F/x.csv", r"'F' is a file, not a folder"),
    ("--out", "/proc/zmpwalk-x/x.csv", r"cannot create a file in '/proc'.*expected a writable folder"),
    ("--out", "P", r"argument --out: 'P' is a named pipe; expected a regular file or a new path"),
    ("--plot", "D", r"argument --plot: 'D' is a folder"),
    ("--plot", "o.csv", r"--out and --plot both name 'o.csv'; expected different files"),
])
def test_plan_output_paths_before_any_work(here, capsys, flag, value, pattern):
    argv = [*PLAN, "--out", "o.csv", flag, value] if flag == "--plot" else [*PLAN, flag, value]
    one_line(capsys, main(argv), 2, pattern)
    assert left(here) == [] and not (here / "P").is_file()


def test_plan_failed_plot_leaves_no_csv(here, capsys, monkeypatch):
    from zmpwalk.viz import plan_plot

    def full(fig, path, dpi):
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    monkeypatch.setattr(plan_plot, "save_png", full)
    err = one_line(capsys, main([*PLAN, "--out", "o.csv", "--plot", "o.png"]), 2,
                   r"'o.png': No space left on device; expected free space on its disk")
    assert "tmp" not in err  # the target is named, not the temp file
    assert left(here) == []


def test_disk_full_while_writing_names_the_target(here, capsys, monkeypatch):
    import numpy as np

    def full(*a, **k):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(np, "savetxt", full)
    one_line(capsys, main([*PLAN, "--out", "o.csv"]), 2, r"'o.csv': No space left on device")
    assert left(here) == []


def test_unbounded_height_is_refused(here, capsys):
    one_line(capsys, main([*PLAN, "--out", "o.csv", "--height", "1e308,0,0,0,0"]), 2,
             r"C = 1e\+308 m is out of range; expected 0 < C <= 1$")
    one_line(capsys, main([*PLAN, "--out", "o.csv", "--height", "0.26,0,0.6,0,0"]), 2,
             r"b2 = 0.6 m is out of range; expected -0.5 <= b2 <= 0.5$")
    assert left(here) == []


def test_negative_first_height_term_gets_a_hint(here, capsys):
    one_line(capsys, main([*PLAN, "--out", "o.csv", "--height", "-0.1,0,0,0,0"]), 2,
             r"argument --height: expected one argument; a value that starts with '-' must be "
             r"joined to its flag: --height=-0.1,0,0,0,0$")


@pytest.mark.parametrize("extra, pattern", [
    (["--trials", "1000000"], r"trials = 1000000 is out of range; expected 1 <= trials <= 1000"),
    (["--threads", "100000"], r"threads = 100000 is out of range; expected 1 <= threads <= 256"),
    (["--seed=-1"], r"seed = -1 is out of range; expected 0 <= seed <= 2147483647"),
    (["--table", "P"], r"argument --table: 'P' is a named pipe; expected a regular file"),
    (["--plot", "D"], r"argument --plot: 'D' is a folder"),
])
def test_transition_ranges_and_paths(here, capsys, extra, pattern):
    one_line(capsys, main([*TRANS, *extra]), 2, pattern)
    assert left(here) == []


def test_walk_json_with_a_bad_plot_fails_before_simulating(here, capsys, monkeypatch):
    import zmpwalk.sim.episode as episode

    def never(*a, **k):
        raise AssertionError("simulated despite a bad --plot")

    monkeypatch.setattr(episode, "run_episode", never)
    one_line(capsys, main([*WALK, "--json", "--plot", "D"]), 2, r"argument --plot: 'D' is a folder")
    one_line(capsys, main([*WALK, "--json", "--video", "F/v.mp4"]), 2, r"'F' is a file")


def test_unknown_mujoco_gl_is_one_line(here, capsys, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "bogus")
    one_line(capsys, main(WALK), 2, r"MUJOCO_GL = 'bogus' is not a rendering back-end; expected "
                                    r"one of egl, osmesa, glfw, glx")
    # plan never renders: it still works
    assert main([*PLAN, "--out", "o.csv"]) == 0


def test_learn_without_a_start_is_bad_input(here, capsys):
    one_line(capsys, main([*LEARN[:4], "0.3", "--step-period", "0.2", *LEARN[7:], "--out", "L"]), 2,
             r"cannot learn nao-v5 at 0.3 m / 0.2 s: no fixed-height start: .*out of reach")
    assert left(here) == []


def test_learn_resume_with_nothing_to_resume(here, capsys):
    one_line(capsys, main([*LEARN, "--out", "L", "--resume"]), 2,
             r"--resume: nothing to resume: no checkpoint at 'L/checkpoint.pkl'; expected the "
             r"--out of an earlier run \(drop --resume to start afresh\)")
    one_line(capsys, main(["reproduce", "--quick", "--out", "R", "--workers", "1", "--evaluator",
                           FAKE, "--resume"]), 2, r"nothing to resume")
    assert left(here) == []


@pytest.mark.parametrize("content", [
    bytes(range(256)) * 3,                          # bytes that are no pickle
    b"\x80\x05" + bytes(range(200)),                # a pickle header, then garbage
    b"\x80\x05K\x01.",                              # another program's pickle (an int)
], ids=["bytes", "pickle-header-then-garbage", "foreign-pickle"])
def test_learn_resume_from_a_foreign_file(here, capsys, content):
    (here / "L").mkdir()
    (here / "L" / "checkpoint.pkl").write_bytes(content)
    one_line(capsys, main([*LEARN, "--out", "L", "--resume"]), 2,
             r"'L/checkpoint.pkl' is not a checkpoint of this run \(")
    assert sorted(p.name for p in (here / "L").iterdir()) == ["checkpoint.pkl"]


def test_learn_resume_from_a_corrupt_checkpoint(here, capsys):
    (here / "L").mkdir()
    save_checkpoint(here / "L" / "checkpoint.pkl", {"some": "state"})
    data = bytearray((here / "L" / "checkpoint.pkl").read_bytes())
    data[-3] ^= 0x40  # one bit flipped in the pickle
    (here / "L" / "checkpoint.pkl").write_bytes(bytes(data))
    one_line(capsys, main([*LEARN, "--out", "L", "--resume"]), 2,
             r"not a checkpoint of this run \(corrupt: its checksum does not match")


def test_learn_out_is_a_file_or_holds_a_folder_named_results(here, capsys):
    one_line(capsys, main([*LEARN, "--out", "F"]), 2, r"argument --out: 'F' is a file; expected a folder")
    (here / "L" / "results.json").mkdir(parents=True)
    one_line(capsys, main([*LEARN, "--out", "L"]), 2, r"results.json' is a folder")


def test_a_bug_is_one_line_exit_3_and_a_traceback_with_debug(here, capsys, monkeypatch):
    def bug(args):
        raise KeyError("oops")

    monkeypatch.setattr(cli_main, "build_parser", _parser_with(None, bug))
    one_line(capsys, main([*PLAN, "--out", "o.csv"]), 3,
             r"internal error: KeyError: 'oops' \(a bug in zmpwalk; --debug shows the traceback\)")
    with pytest.raises(KeyError):
        main([*PLAN, "--out", "o.csv", "--debug"])
    with pytest.raises(KeyError):
        main(["--debug", *PLAN, "--out", "o.csv"])


def _parser_with(module, func):
    real = cli_main.build_parser

    def build():
        parser = real()
        sub = next(a for a in parser._actions if a.dest == "command")
        sub.choices["plan"].set_defaults(func=func)
        return parser

    return build


def test_simulation_failure_is_exit_1(here, capsys, monkeypatch):
    from zmpwalk.errors import SimulationError

    def fails(args):
        raise SimulationError("non-finite state at t = 1 s")

    monkeypatch.setattr(cli_main, "build_parser", _parser_with(None, fails))
    err = one_line(capsys, main([*PLAN, "--out", "o.csv"]), 1, r"simulation failed: non-finite")
    assert err == "zmpwalk: error: simulation failed: non-finite state at t = 1 s\n"


def test_permission_error_is_exit_2(here, capsys, monkeypatch):
    def denied(args):
        raise PermissionError(errno.EACCES, "Permission denied", "/some/where")

    monkeypatch.setattr(cli_main, "build_parser", _parser_with(None, denied))
    one_line(capsys, main([*PLAN, "--out", "o.csv"]), 2,
             r"'/some/where': Permission denied; expected a path you may write$")


def test_quiet_anywhere_and_restored(here, capsys):
    from zmpwalk import progress

    assert main([*PLAN, "--quiet", "--out", "o.csv"]) == 0
    assert progress.QUIET is False  # main restores it
    assert capsys.readouterr().err == ""


def test_walk_plot_and_video_are_both_or_neither(here, capsys, monkeypatch):
    from types import SimpleNamespace

    import zmpwalk.sim.episode as episode
    import zmpwalk.sim.render as render
    import zmpwalk.sim.video as video
    import zmpwalk.viz.walk_plot as walk_plot

    fake = SimpleNamespace(status="ok", message="", terms={"sum_tau2": 1.0, "fallen": False},
                           record=object())
    monkeypatch.setattr(episode, "run_episode", lambda spec, record=False: fake)
    monkeypatch.setattr(render, "check_render_backend", lambda: None)

    def video_ok(path, record, robot, size):
        open(path, "wb").write(b"mp4")

    def plot_fails(path, result):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(video, "write_episode_video", video_ok)
    monkeypatch.setattr(walk_plot, "save_walk_plot", plot_fails)
    one_line(capsys, main([*WALK, "--json", "--plot", "w.png", "--video", "w.mp4"]), 2,
             r"'w.png': No space left on device")
    assert left(here) == []  # the finished video was not left behind

    def plot_ok(path, result):
        open(path, "wb").write(b"png")

    monkeypatch.setattr(walk_plot, "save_walk_plot", plot_ok)
    assert main([*WALK, "--json", "--plot", "w.png", "--video", "w.mp4"]) == 0
    out = capsys.readouterr().out
    assert '"files": {"plot": "w.png", "video": "w.mp4"}' in out
    assert left(here) == ["w.mp4", "w.png"]
