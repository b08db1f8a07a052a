"""Integration: install rcsssmj in its own venv, run it headless, walk our agent in it.

The venv persists in the user's cache folder (``zmpwalk.league.venv.default_venv``), so only the
first run pays the install (~20-30 s: pip fetches rcsssmj 0.2.1 and mujoco 3.5.0). The test is
skipped only when pip cannot install the package here (no network or no index); any later
failure (export, compile, server start, walk) fails it. Each 10 s walk takes ~5-10 s of wall
time with the server in sync mode (``--no-realtime``).
"""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from zmpwalk.league import run as league_run
from zmpwalk.league.agent import AgentConfig
from zmpwalk.league.run import RobotNotInstalled, league_walk
from zmpwalk.league.server import _port_open, free_port, start_server, stop_server
from zmpwalk.league.venv import InstallUnavailable, setup
from zmpwalk.league.walk_targets import constant_walk

pytestmark = pytest.mark.timeout(420)


@pytest.fixture(scope="module")
def install():
    try:
        return setup(log=lambda m: None)
    except InstallUnavailable as exc:
        pytest.skip(f"rcsssmj cannot be installed here: {exc}")


@pytest.fixture(scope="module")
def server(install):
    port, mport = free_port(), free_port()
    proc = start_server(install.venv, aport=port, mport=mport)
    yield port
    assert stop_server(proc) == 0  # the server's own clean shutdown on SIGINT


# Two grid speeds of the paper that walk in the league server (measured: docs/league/energy.json),
# at the reach rule's fixed height (there the baseline height that walks in our simulator is the
# rule's, and the rule needs no MuJoCo scan).
@pytest.mark.parametrize("L,T", [(0.06, 0.6), (0.10, 0.6)])
def test_walks_ten_seconds_without_falling(server, L, T):
    walk = constant_walk("nao-rcss3d", L, T, "rule", 10.0)
    lw = league_walk("127.0.0.1", server, walk, cfg=AgentConfig())
    t = lw.terms
    assert not t["fallen"], t
    assert t["cycles"] == 501  # every 20 ms cycle of the 10 s walk was perceived and answered
    # at least 80 % of the commanded travel (the learning's "walked" threshold)
    assert t["distance_m"] >= 0.8 * t["commanded_distance_m"], t
    assert 0.0 < t["sum_tau2"] < 1e6 and t["peak_torque_ratio"] <= 1.0
    assert lw.record.pos[-1, 2] > 0.3  # still standing at the end (torso ~0.36 m)


def test_agent_cli_json_and_plot(server, tmp_path):
    env = {**os.environ}
    png = tmp_path / "league.png"
    out = subprocess.run([sys.executable, "-m", "zmpwalk.cli.main", "agent", "--port", str(server),
                          "--step-length", "0.06", "--step-period", "0.6", "--duration", "4",
                          "--height", "rule", "--json", "--plot", str(png)], capture_output=True, text=True, env=env,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    rep = json.loads(out.stdout)
    for key in ("sum_tau2", "joule_energy_J", "mech_work_J", "cot", "distance_m",
                "commanded_distance_m", "fallen", "time_to_fall_s", "tracking_rms_rad"):
        assert key in rep
    assert rep["status"] == "ok" and rep["height_rule"] == "rule" and rep["duration_s"] == 4.0
    assert rep["files"]["plot"] == str(png) and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_robot_not_installed(server, monkeypatch):
    # connect_wait: once refused on a loaded machine (both cores busy), right after the CLI test's
    # agent left, while the server had its agent port closed between two agents
    monkeypatch.setitem(league_run.LEAGUE_ROBOTS, "no-such-robot", "nao-rcss3d")
    walk = constant_walk("nao-rcss3d", 0.06, 0.6, "rule", 4.0)
    with pytest.raises(RobotNotInstalled, match="no-such-robot"):
        league_walk("127.0.0.1", server, walk, "no-such-robot",
                    AgentConfig(feedforward=False), connect_wait=10.0)


def test_server_command_stops_cleanly_on_sigterm(install, tmp_path):
    port, mport = free_port(), free_port()
    log = open(tmp_path / "server.log", "wb")
    proc = subprocess.Popen([sys.executable, "-m", "zmpwalk.cli.main", "league", "server",
                             "--venv", str(install.venv), "--aport", str(port), "--mport",
                             str(mport)], stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)  # its own group: a failed test kills the server too
    log.close()

    def output() -> str:
        return (tmp_path / "server.log").read_text(errors="replace")[-2000:]

    try:
        deadline = time.monotonic() + 90  # the server imports MuJoCo and compiles its world
        while not _port_open("127.0.0.1", port):
            assert proc.poll() is None, output()
            assert time.monotonic() < deadline, output()
            time.sleep(0.2)
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(60) == 0, output()
        assert not _port_open("127.0.0.1", port)
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # the CLI and its server child, whatever happened
        except ProcessLookupError:
            pass
        proc.wait()


def test_setup_is_idempotent(install):
    xml = install.model_dir / "robot.xml"
    before = xml.stat().st_mtime_ns
    again = setup(install.venv, log=lambda m: None)
    assert again == install and xml.stat().st_mtime_ns == before
    assert again.version == "0.2.1"
