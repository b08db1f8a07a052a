"""One league walk end to end: connect, drive the walk, measure (the ``zmpwalk agent`` core)."""

from __future__ import annotations

from dataclasses import dataclass

from zmpwalk.errors import ZmpWalkError
from zmpwalk.league.agent import AgentConfig, AgentRecord, run_agent
from zmpwalk.league.client import Connection
from zmpwalk.league.export import LEAGUE_ROBOT, SOURCE_ROBOT
from zmpwalk.league.measure import walk_terms
from zmpwalk.league.sexp import ProtocolError
from zmpwalk.league.walk_targets import WalkTargets

#: League robot name -> our model it was exported from.
LEAGUE_ROBOTS = {LEAGUE_ROBOT: SOURCE_ROBOT}


class RobotNotInstalled(ZmpWalkError):
    """The server closed the connection at once after the init message."""


@dataclass(frozen=True)
class LeagueWalk:
    """A walk driven in the league server: its targets, the record, the measured terms and,
    with the feed-forward on, the terms of the same walk in our own simulator."""

    walk: WalkTargets
    record: AgentRecord
    terms: dict
    sim_terms: dict | None = None


def league_walk(host: str, port: int, walk: WalkTargets, league_robot: str = LEAGUE_ROBOT,
                cfg: AgentConfig | None = None, *, timeout: float = 10.0,
                connect_wait: float = 0.0) -> LeagueWalk:
    """Drive ``walk`` in the server at ``host:port`` and measure it.

    Raises:
        ServerUnreachable: nothing listens there. RobotNotInstalled: the server dropped the
        agent before its first perception. ProtocolError: anything else off-protocol.
    """
    cfg = AgentConfig() if cfg is None else cfg
    robot = LEAGUE_ROBOTS[league_robot]
    ff, sim_terms = None, None
    with Connection(host, port, timeout=timeout, connect_wait=connect_wait) as conn:
        if cfg.feedforward:  # after connecting (fail fast), before the init (the server waits)
            from zmpwalk.league.feedforward import simulated_torques

            t, tau, sim_terms = simulated_torques(walk, robot)
            ff = (t, tau)
        try:
            rec = run_agent(_FirstMessageGuard(conn), walk, robot, league_robot, cfg,
                            ff)
        except _ClosedBeforeFirstPerception:
            raise RobotNotInstalled(
                f"the server at {host}:{port} dropped the agent after (init {league_robot} ...): "
                f"robot {league_robot!r} is not installed there (run `zmpwalk league setup` "
                f"for that server) or player {cfg.player} of team {cfg.team} is taken") from None
    terms = walk_terms(rec, robot, walk.commanded_distance_m, walk.duration)
    return LeagueWalk(walk, rec, terms, sim_terms)


class _ClosedBeforeFirstPerception(Exception):
    pass


class _FirstMessageGuard:
    """A connection wrapper telling a refused init apart from a later protocol error."""

    def __init__(self, conn: Connection) -> None:
        self._conn = conn
        self._first = True

    def send(self, payload: bytes) -> None:
        self._conn.send(payload)

    def receive(self) -> bytes:
        try:
            msg = self._conn.receive()
        except ProtocolError as exc:
            if self._first and "closed the connection" in str(exc):
                raise _ClosedBeforeFirstPerception from None
            raise
        self._first = False
        return msg
