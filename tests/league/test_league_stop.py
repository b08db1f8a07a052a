"""run_foreground's stop: a requested stop that the server does not act on is asked again, then
forced, so the CLI never hangs on SIGTERM (and never leaves its server behind).

A stand-in server (a Python child) replaces rcssservermj: it ignores SIGINT entirely, as a server
would that gets the signal while it cannot act on it. No league install needed."""

import os
import signal
import sys
import threading
import time

from zmpwalk.league import server


def _fake_server(tmp_path, monkeypatch, script: str, grace: float) -> threading.Event:
    ready = tmp_path / "ready"
    # the stand-in exits on its own after 20 s, so a run_foreground that waits forever fails the
    # elapsed-time bound below instead of hanging the suite
    code = f"import signal, time, pathlib\n{script}\npathlib.Path({str(ready)!r}).touch()\n" \
           "t0 = time.monotonic()\nwhile time.monotonic() - t0 < 20:\n    time.sleep(0.05)\n"
    monkeypatch.setattr(server, "_installed", lambda venv: tmp_path)
    monkeypatch.setattr(server, "server_command", lambda *a: [sys.executable, "-c", code])
    monkeypatch.setattr(server, "STOP_GRACE_S", grace)
    started = threading.Event()

    def terminate_when_ready():
        while not ready.exists():
            time.sleep(0.02)
        started.set()
        os.kill(os.getpid(), signal.SIGTERM)  # handled by run_foreground's handler

    threading.Thread(target=terminate_when_ready, daemon=True).start()
    return started


def test_a_server_that_ignores_the_stop_is_killed_after_the_grace(tmp_path, monkeypatch):
    started = _fake_server(tmp_path, monkeypatch, "signal.signal(signal.SIGINT, signal.SIG_IGN)", 0.5)
    t0 = time.monotonic()
    code = server.run_foreground(venv=tmp_path)
    elapsed = time.monotonic() - t0
    assert started.is_set()
    assert code == 0  # a requested stop reads as a clean exit
    # one grace for the first SIGINT, one for the second, then SIGKILL; 10 s bounds a loaded machine
    assert 1.0 <= elapsed < 10.0, elapsed


def test_a_server_that_stops_on_sigint_stops_at_once(tmp_path, monkeypatch):
    _fake_server(tmp_path, monkeypatch, "signal.signal(signal.SIGINT, lambda *a: exit(0))", 15.0)
    t0 = time.monotonic()
    assert server.run_foreground(venv=tmp_path) == 0
    assert time.monotonic() - t0 < 10.0  # well inside the 15 s grace: the first SIGINT did it
