"""Run the league server headless in its venv, in the foreground or as a managed child process.

``rcssservermj`` writes ``console.log`` into its working directory, so it runs in a folder of its
own (``<venv>/run``). ``--no-render`` keeps it headless; ``--no-realtime`` (the default here, which
the server turns into sync mode) steps as soon as every agent has answered, so a 10 s walk takes
as long as the agent and the physics need, not 10 s.
"""

from __future__ import annotations

import signal
import socket
import subprocess
import time
from pathlib import Path

from zmpwalk.errors import ZmpWalkError
from zmpwalk.league.venv import find_install, server_executable

STOP_GRACE_S = 10.0  # seconds a requested stop may take before it is asked again, then forced


class ServerError(ZmpWalkError):
    """The server is not installed or did not start."""


def server_command(venv: Path, host: str, aport: int, mport: int, realtime: bool) -> list[str]:
    cmd = [str(server_executable(venv)), "--host", host, "--aport", str(aport), "--mport",
           str(mport), "--no-render"]
    return cmd + ([] if realtime else ["--no-realtime"])


def _installed(venv) -> Path:
    inst = find_install(venv)
    if inst is None:
        raise ServerError(f"no league server with our robot in {venv or 'the default venv'}; "
                          "run `zmpwalk league setup` first")
    return inst.venv


def _port_open(host: str, port: int) -> bool:
    try:
        with socket.create_connection((host, port), timeout=0.2):
            return True
    except OSError:
        return False


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port free at the moment of asking."""
    with socket.socket() as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def start_server(venv=None, host: str = "127.0.0.1", aport: int = 60000, mport: int = 60001,
                 realtime: bool = False, wait: float = 30.0, log_path: Path | None = None
                 ) -> subprocess.Popen:
    """Start the server as a child process and wait until its agent port accepts connections.

    Caution: the server takes a connection that sends nothing as a silent agent; the probe here
    connects and closes at once, which the server drops again.
    """
    venv = _installed(venv)
    run_dir = venv / "run"
    run_dir.mkdir(exist_ok=True)
    out = open(log_path, "wb") if log_path else subprocess.DEVNULL
    try:
        proc = subprocess.Popen(server_command(venv, host, aport, mport, realtime), cwd=run_dir,
                                stdout=out, stderr=subprocess.STDOUT)
    finally:
        if log_path:
            out.close()  # the child holds its own descriptor
    deadline = time.monotonic() + wait
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise ServerError(f"the league server exited with code {proc.returncode} at start")
        if _port_open(host, aport):
            return proc
        time.sleep(0.2)
    stop_server(proc)
    raise ServerError(f"the league server did not open {host}:{aport} within {wait:g} s")


def stop_server(proc: subprocess.Popen, timeout: float = 10.0) -> int:
    """SIGINT (the server's own clean shutdown), then SIGKILL after ``timeout`` seconds."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return int(proc.returncode)


def run_foreground(venv=None, host: str = "127.0.0.1", aport: int = 60000, mport: int = 60001,
                   realtime: bool = False) -> int:
    """Run the server until it exits; SIGINT and SIGTERM stop it cleanly. Returns its exit code
    (0 after a requested stop)."""
    venv = _installed(venv)
    run_dir = venv / "run"
    run_dir.mkdir(exist_ok=True)
    proc = subprocess.Popen(server_command(venv, host, aport, mport, realtime), cwd=run_dir)
    stopping = False

    def forward(signum, _frame):
        nonlocal stopping
        stopping = True
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)

    old = {s: signal.signal(s, forward) for s in (signal.SIGINT, signal.SIGTERM)}
    stop_asked = None
    try:
        while True:
            try:
                code = proc.wait(timeout=0.5)
                break
            except subprocess.TimeoutExpired:
                if stopping and stop_asked is None:
                    stop_asked = time.monotonic()
                if stop_asked is not None and time.monotonic() - stop_asked > STOP_GRACE_S:
                    # a stop was asked and the server still runs (a SIGINT that arrived while it
                    # could not act on it is lost): ask again, then kill it after the same grace
                    code = stop_server(proc, STOP_GRACE_S)
                    break
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        if proc.poll() is None:
            stop_server(proc)
    return 0 if stopping else int(code)
