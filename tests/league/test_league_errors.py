"""Agent errors against fake servers (no rcsssmj needed): refused init, off-protocol bytes,
nothing listening; each is one line and exit 2 from the CLI."""

import socket
import struct
import threading

import pytest

from zmpwalk.cli.main import main
from zmpwalk.league.agent import AgentConfig
from zmpwalk.league.client import ServerUnreachable
from zmpwalk.league.run import RobotNotInstalled, league_walk
from zmpwalk.league.server import free_port
from zmpwalk.league.sexp import ProtocolError
from zmpwalk.league.walk_targets import constant_walk


def fake_server(reply: bytes | None):
    """Accept an agent, read its init, then send ``reply`` (None: close at once)."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(1)

    def serve():
        for _ in range(3):  # the CLI probes the address first with a connection that sends nothing
            conn, _ = srv.accept()
            with conn:
                head = conn.recv(4, socket.MSG_WAITALL)
                if len(head) < 4:
                    continue
                conn.recv(struct.unpack(">I", head)[0], socket.MSG_WAITALL)
                if reply is not None:
                    conn.sendall(reply)
                    conn.recv(1)  # wait for the agent to hang up
                break
        srv.close()

    threading.Thread(target=serve, daemon=True).start()
    return srv.getsockname()[1]


@pytest.fixture(scope="module")
def walk():
    return constant_walk("nao-rcss3d", 0.06, 0.6, "rule", 4.0)


CFG = AgentConfig(feedforward=False)


def test_refused_init_is_robot_not_installed(walk):
    with pytest.raises(RobotNotInstalled, match="not installed"):
        league_walk("127.0.0.1", fake_server(None), walk, cfg=CFG, timeout=5)


def test_garbage_is_a_protocol_error(walk):
    with pytest.raises(ProtocolError, match="unclosed|expected at most"):
        league_walk("127.0.0.1", fake_server(struct.pack(">I", 6) + b"(time "), walk, cfg=CFG,
                    timeout=5)
    with pytest.raises(ProtocolError, match="expected at most"):
        league_walk("127.0.0.1", fake_server(b"\xff\xff\xff\xff"), walk, cfg=CFG, timeout=5)


def test_perception_without_joints_is_a_protocol_error(walk):
    msg = b"(time (now 1.0))"
    with pytest.raises(ProtocolError, match="perception lacks"):
        league_walk("127.0.0.1", fake_server(struct.pack(">I", len(msg)) + msg), walk, cfg=CFG,
                    timeout=5)


def test_unreachable_server(walk):
    with pytest.raises(ServerUnreachable, match="no league server"):
        league_walk("127.0.0.1", free_port(), walk, cfg=CFG)


def test_cli_errors_are_one_line_exit_2(capsys):
    port = free_port()
    assert main(["agent", "--port", str(port), "--step-length", "0.06", "--step-period", "0.6"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no league server" in err[0]
    assert main(["agent", "--port", str(fake_server(None)), "--step-length", "0.06",
                 "--step-period", "0.6", "--height", "rule", "--feedback", "off"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not installed" in err[0]
    assert main(["agent", "--step-length", "0.5", "--step-period", "0.6"]) == 2
    assert "step_length" in capsys.readouterr().err
