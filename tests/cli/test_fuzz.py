"""CLI fuzz: a seeded corpus of malformed command lines, each one line on stderr and exit 2.

The corpus is built from the parser itself (every flag of every subcommand, by its argument
type), so flags added later are fuzzed too: each case is a valid base command of its subcommand
with one or more flags given a malformed value, a required flag dropped, or junk added. Every case
runs in-process (``main(argv)``, captured stdout/stderr) in a temp folder holding a folder ``D``,
a file ``F`` and a named pipe ``P`` (never a real device node), and must:

* exit with code 2, print nothing on stdout and exactly one line ``zmpwalk: error: ...`` on
  stderr, no traceback;
* leave the temp folder as it was (no output file left behind, the FIFO still a FIFO);
* touch nothing outside it (the modification times of the folders around it, of the repository
  and of the package data are unchanged; a probe or a write there would change them);
* answer within :data:`CASE_LIMIT_S` (a value accepted by mistake would start a simulation).

A few cases run as subprocesses (the console entry point, an unknown ``MUJOCO_GL``).

Cost: ~900 cases at 7-30 ms each (parser build, the checks, two folder snapshots), 6-25 s
depending on the machine's load; in-process so that the corpus can be this large.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import io
import os
import random
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest

import zmpwalk
from zmpwalk.cli import common
from zmpwalk.cli.main import build_parser, main
from zmpwalk.learn.evaluators import FAKE

SEED = 13
N_SOUPS = 25  #: random multi-mutation cases per subcommand, on top of the single-flag ones
CASE_LIMIT_S = 30

#: A valid command per subcommand (all fast to refuse; learn/reproduce on the fake evaluator).
BASES = {
    "plan": ["plan", "--step-length", "0.1", "--step-period", "0.4", "--duration", "3",
             "--out", "o.csv"],
    "walk": ["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.6",
             "--duration", "4"],
    "learn": ["learn", "--robot", "nao-v5", "--step-length", "0.1", "--step-period", "0.4",
              "--out", "L", "--iterations", "1", "--popsize", "2", "--workers", "1",
              "--evaluator", FAKE],
    "reproduce": ["reproduce", "--quick", "--out", "R", "--workers", "1", "--evaluator", FAKE],
    "transition": ["transition", "--robot", "nao-v5", "--from", "0.06,0.6", "--to", "0.1,0.6",
                   "--at", "4", "--trials", "1"],
    "robot info": ["robot", "info"],
    # league: every fuzzed value is refused before a connection or a server starts
    # (`league setup` installs a venv and keeps the --bogus-only treatment)
    "agent": ["agent", "--step-length", "0.1", "--step-period", "0.6", "--duration", "4"],
    "league server": ["league", "server"],
}

FLOATS = ["nan", "inf", "-inf", "1e308", "-1e308", "abc", "", "1,2", "0.1.2", "1e999", " "]
HEIGHTS = ["1e308,0,0,0,0", "0.26,1e308,0,0,0", "nan,0,0,0,0", "0.26,0,0,0", "0.26,0,0,0,0,0",
           "a,b,c,d,e", ",,,,", "", "2,0,0,0,0", "0.26,0.6,0,0,0", "0.26,0,-1e308,0,0"]
WALK_HEIGHTS = [*HEIGHTS, "0.26", "learnt", "fixed,0"]
INTS = ["-1", "1.5", "abc", "", "99999999999", "1e3", "0x10", " ", "nan"]
OUT_FILES = ["", "D", "F/x.png", "P", "/proc/zmpwalk-fuzz/x.png", "a\x00b.png", "x" * 300 + ".png",
             "D/", " "]
OUT_DIRS = ["", "F", "P", "F/sub", "/proc/zmpwalk-fuzz/out", "y" * 300]
IN_FILES = ["missing.json", "D", "P", "", "F"]
SPEEDS = ["0.5,0.4", "0.1", "0.1,0.1", "nan,0.6", "a,b", "", "0.1,0.6,1", "1e308,0.6", "0.1,-1e308"]
SCHEDULES = ["", "0:0.06", "1:0.06,0.6", "0:0.06,0.6; 0:0.1,0.6", "0:0.4,0.6", "x",
             "0:0.06,0.6;;", "0:nan,0.6", "0:0.06,0.6; 1e308:0.1,0.6"]
SIZES = ["100x100", "0x0", "640", "axb", "-8x8", "1288x720", "640x480x3", "", "640x1e308"]
SCHEDULERS = ["foo", "tcp://", "tcp://host", "tcp://h:0", "tcp://h:99999", "http://h:80", ""]
PUSHES = ["", "x", "3:30,0,0", "3:1e308,0,0:0.05", "3:30,0,0:-1", "3:nan,0,0:0.05",
          "3:30,0,0:20", "3:30,0:0.05", "3:600,0,0:0.05"]
CHOICES = ["nao", "", "NAO-V5", "nao-v6", "x" * 50]
#: Argument types without a pool of their own: numeric garbage any range-checked flag refuses.
OTHER = ["nan", "inf", "1e308", "-1e308", "abc"]


def pool(action: argparse.Action) -> list[str] | None:
    """Malformed values for ``action`` (None: not fuzzed, e.g. a plain hidden string)."""
    t = action.type
    name = getattr(t, "__qualname__", getattr(t, "__name__", ""))
    if action.choices is not None and not isinstance(action, argparse._SubParsersAction):
        return CHOICES
    if t is common.finite_float:
        return FLOATS
    if name.startswith("float_list"):
        return HEIGHTS
    if name.startswith("int_in"):
        return INTS
    if t is common.output_file:
        return OUT_FILES
    if name.startswith("output_dir"):
        return OUT_DIRS
    if t is common.input_file:
        return IN_FILES
    if t is common.scheduler_url:
        return SCHEDULERS
    short = getattr(t, "__name__", "")
    if short == "height_arg":
        return WALK_HEIGHTS
    if short == "speed":
        return SPEEDS
    if short == "schedule_arg":
        return SCHEDULES
    if short == "size_arg":
        return SIZES
    if short == "push_arg":
        return PUSHES
    if t is None or action.help == argparse.SUPPRESS:
        return None
    return OTHER


def subcommands() -> dict[str, argparse.ArgumentParser]:
    """``{"plan": parser, "robot info": parser, ...}`` of the leaf subcommands."""
    out = {}

    def walk(prefix: str, parser: argparse.ArgumentParser) -> None:
        subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
        if not subs:
            out[prefix.strip()] = parser
            return
        for name, p in subs[0].choices.items():
            walk(f"{prefix} {name}", p)

    walk("", build_parser())
    return out


def _value_flags(parser) -> list[tuple[str, argparse.Action, list[str]]]:
    flags = []
    for a in parser._actions:
        if not a.option_strings or a.nargs == 0 or isinstance(a, argparse._HelpAction):
            continue
        values = pool(a)
        if values is not None:
            flags.append((a.option_strings[-1], a, values))
    return flags


def _with(base: list[str], flag: str, value: str, joined: bool) -> list[str]:
    """``base`` with ``flag`` set to ``value`` (replacing it if present)."""
    argv = list(base)
    if flag in argv:
        i = argv.index(flag)
        del argv[i:i + 2]
    return [*argv, f"{flag}={value}"] if joined else [*argv, flag, value]


def corpus() -> list[list[str]]:
    rng = random.Random(SEED)
    cases: list[list[str]] = [[], ["no-such-command"], ["--version=2"], ["robot"], ["walk"]]
    leaves = subcommands()
    for name, parser in leaves.items():
        base = BASES.get(name)
        if base is None:  # a subcommand added after this corpus: only what cannot run
            warnings.warn(f"the subcommand {name!r} has no base command in tests/cli/test_fuzz.py "
                          "BASES: only '--bogus' is fuzzed", stacklevel=2)
            cases += [[*name.split(), "--bogus"], [*name.split(), "--bogus=1", "x"]]
            continue
        flags = _value_flags(parser)
        for flag, _action, values in flags:
            for v in values:
                cases.append(_with(base, flag, v, joined=True))
                if v and not v.startswith("-") and "\x00" not in v:
                    cases.append(_with(base, flag, v, joined=False))
            cases.append([*[a for a in base if a != flag], flag])  # flag without its value
        for a in parser._actions:  # each required flag dropped in turn
            if a.required and a.option_strings:
                f = a.option_strings[-1]
                i = base.index(f)
                cases.append(base[:i] + base[i + 2:])
        for a in parser._actions:  # a switch given a value
            if a.option_strings and a.nargs == 0 and not isinstance(a, argparse._HelpAction):
                cases.append([*base, f"{a.option_strings[-1]}=1"])
        cases += [[*base, "--bogus"], [*base, "stray"], [*base, "--height", "-0.1,0,0,0,0"]]
        for _ in range(N_SOUPS):  # 1-3 malformed flags given at once, sometimes junk
            argv = list(base)
            for flag, _action, values in rng.sample(flags, min(len(flags), rng.randint(1, 3))):
                argv = _with(argv, flag, rng.choice(values), joined=True)
            if rng.random() < 0.3:
                argv.append(rng.choice(["--bogus", "x", "--", "-", "--=", "-0.5"]))
            cases.append(argv)
    cases.append([*BASES["learn"], "--resume"])  # nothing to resume
    cases.append([*BASES["reproduce"], "--resume"])
    return cases


class CaseTimeout(BaseException):
    """Escapes the CLI's boundary (not an Exception): a case ran too long."""


def _snapshot(root: Path) -> dict[str, tuple]:
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for n in dirnames + filenames:
            p = Path(dirpath) / n
            st = os.lstat(p)
            out[str(p.relative_to(root))] = (st.st_mode, st.st_size, st.st_mtime_ns)
    return out


def _outside(paths: list[Path]) -> dict[str, int]:
    return {str(p): os.stat(p).st_mtime_ns for p in paths if p.exists()}


def run_case(argv: list[str]) -> tuple[int | None, str, str]:
    out, err = io.StringIO(), io.StringIO()

    def alarm(*_):
        raise CaseTimeout()

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(CASE_LIMIT_S)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = main(argv)
    except CaseTimeout:
        rc = None
    except SystemExit as exc:  # argparse --help/--version would exit 0
        rc = exc.code
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    return rc, out.getvalue(), err.getvalue()


def violations_of(rc, out: str, err: str, before, after, outside_before, outside_after) -> list[str]:
    v = []
    if rc != 2:
        v.append(f"exit {rc}" if rc is not None else f"still running after {CASE_LIMIT_S} s")
    if out:
        v.append(f"stdout {out[:80]!r}")
    if err.count("\n") != 1 or not err.endswith("\n") or not err.startswith("zmpwalk: error: "):
        v.append(f"stderr not one 'zmpwalk: error:' line: {err[:200]!r}")
    if "Traceback" in err:
        v.append("traceback")
    if before != after:
        changed = sorted(set(before.items()) ^ set(after.items()))
        v.append(f"temp folder changed: {changed[:4]}")
    if outside_before != outside_after:
        changed = [k for k in outside_before if outside_before[k] != outside_after.get(k)]
        v.append(f"outside the temp folder changed: {changed}")
    return v




def test_fuzz_corpus_gives_one_line_and_exit_2(arena, capsys):
    # Libraries create their caches on first import (numba, matplotlib): not the CLI's doing.
    for module in ("matplotlib.pyplot", "zmpwalk.sim.episode", "zmpwalk.transition.experiment"):
        importlib.import_module(module)

    cases = corpus()
    repo = Path(__file__).resolve().parents[2]
    # (not /tmp/pytest-of-<user>: other pytest sessions on the machine add folders there)
    watch = [arena.parent, repo, repo / "src" / "zmpwalk" / "data",
             Path(zmpwalk.__file__).parent / "data", Path.home(), Path("/proc").resolve()]
    failures, times = [], []
    for argv in cases:
        before, outside_before = _snapshot(arena), _outside(watch)
        t0 = time.perf_counter()
        rc, out, err = run_case(argv)
        times.append((time.perf_counter() - t0, argv))
        v = violations_of(rc, out, err, before, _snapshot(arena), outside_before, _outside(watch))
        if v:
            failures.append(f"{argv!r}: {'; '.join(v)}")
    assert os.path.exists(arena / "P") and not (arena / "P").is_file()  # still a FIFO
    with capsys.disabled():
        print(f"\nCLI fuzz corpus: {len(cases)} inputs, {len(failures)} violations")
        if os.environ.get("ZMPWALK_FUZZ_TIMES"):
            for dt, argv in sorted(times, key=lambda x: x[0], reverse=True)[:25]:
                print(f"{dt:7.3f} s {argv}")
    assert len(cases) >= 500
    assert not failures, f"{len(failures)} of {len(cases)} violate the contract:\n" + "\n".join(failures[:30])


def test_corpus_is_deterministic_and_covers_every_flag():
    a, b = corpus(), corpus()
    assert a == b
    flat = {t.split("=")[0] for case in a for t in case}
    for name, parser in subcommands().items():
        if name not in BASES:
            continue
        for flag, _action, _values in _value_flags(parser):
            assert flag in flat, f"{name} {flag} is not fuzzed"


@pytest.mark.parametrize("argv, env, needle", [
    (["plan", "--step-length", "0.1", "--step-period", "0.4", "--out", "D"], {}, "is a folder"),
    (["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.6"],
     {"MUJOCO_GL": "bogus"}, "MUJOCO_GL = 'bogus' is not a rendering back-end"),
    (["plan", "--step-length", "0.1", "--step-period", "0.4", "--out", "P"], {}, "named pipe"),
])
def test_console_entry_point_subprocess(arena, argv, env, needle):
    proc = subprocess.run([sys.executable, "-m", "zmpwalk.cli.main", *argv], capture_output=True,
                          text=True, timeout=120, env={**os.environ, **env}, cwd=arena)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == "" and proc.stderr.count("\n") == 1 and needle in proc.stderr
    assert "Traceback" not in proc.stderr
    assert sorted(p.name for p in arena.iterdir()) == ["D", "F", "P"]
