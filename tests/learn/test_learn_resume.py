"""Checkpoints: atomic files, exact in-process resume, and a SIGKILLed CLI run resumed exactly."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from learn_helpers import comparable, new_run

from zmpwalk.atomic import atomic_write_json
from zmpwalk.errors import InvalidParameter
from zmpwalk.learn import CmaConfig
from zmpwalk.learn.checkpoint import load_checkpoint, save_checkpoint
from zmpwalk.learn.driver import drive, open_run
from zmpwalk.learn.evaluators import FAKE, SLOW_FAKE
from zmpwalk.learn.executors import SerialExecutor


def test_atomic_files_leave_no_temporaries(tmp_path):
    save_checkpoint(tmp_path / "c.pkl", {"a": 1})
    atomic_write_json(tmp_path / "r.json", {"x": float("nan"), "y": [1.5]})
    assert load_checkpoint(tmp_path / "c.pkl") == {"a": 1}
    assert json.loads((tmp_path / "r.json").read_text()) == {"x": None, "y": [1.5]}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.pkl", "r.json"]
    (tmp_path / "bad.pkl").write_bytes(b"not a pickle")
    with pytest.raises(InvalidParameter, match="is not a checkpoint of this run"):
        load_checkpoint(tmp_path / "bad.pkl")


def test_resume_in_process_is_exact(tmp_path):
    ref = new_run()
    drive([ref], SerialExecutor(FAKE))
    ck = tmp_path / "ck.pkl"
    part = new_run()
    drive([part], SerialExecutor(FAKE), [ck], stop_after_rounds=3)
    assert not part.done
    resumed = open_run(new_run(), ck, resume=True)
    assert resumed.search.iteration == 2  # start round + 2 CMA iterations
    drive([resumed], SerialExecutor(FAKE), [ck])
    assert comparable(resumed.result()) == comparable(ref.result())


def test_resume_rejects_another_setup(tmp_path):
    ck = tmp_path / "ck.pkl"
    drive([new_run()], SerialExecutor(FAKE), [ck], stop_after_rounds=1)
    with pytest.raises(InvalidParameter, match="was written for"):
        open_run(new_run(CmaConfig(iterations=4, seed=9)), ck, resume=True)
    assert open_run(new_run(CmaConfig(seed=9)), ck, resume=False).search.iteration == 0


def _learn_cmd(out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "zmpwalk.cli.main", "learn", "--robot", "nao-v5",
            "--step-length", "0.10", "--step-period", "0.4", "--out", str(out),
            "--iterations", "8", "--seed", "4", "--workers", "1", "--quiet",
            "--evaluator", SLOW_FAKE, *extra]


def test_sigkill_mid_run_then_resume_equals_uninterrupted(tmp_path):
    full = tmp_path / "full"
    subprocess.run(_learn_cmd(full), check=True, capture_output=True, timeout=120)
    killed = tmp_path / "killed"
    proc = subprocess.Popen(_learn_cmd(killed), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ck = killed / "checkpoint.pkl"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:  # wait until a few CMA iterations are checkpointed
        if ck.exists() and load_checkpoint(ck).search.iteration >= 3:
            break
        time.sleep(0.02)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    state = load_checkpoint(ck)
    assert 3 <= state.search.iteration < 8, "the kill came too late to test resuming"
    assert not (killed / "results.json").exists()
    subprocess.run(_learn_cmd(killed, "--resume"), check=True, capture_output=True, timeout=120)
    a = json.loads((full / "results.json").read_text())
    b = json.loads((killed / "results.json").read_text())
    assert comparable(a) == comparable(b)
    assert a["scenarios"][0]["trials"] == 64 == b["scenarios"][0]["trials"]
    assert [p for p in killed.iterdir() if p.name.startswith(".")] == []
