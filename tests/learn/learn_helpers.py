"""Shared helpers of the learning tests: a small fake-evaluator setup and result comparison."""

from __future__ import annotations

from zmpwalk.learn import CmaConfig, Scenario, ScenarioRun, space_for
from zmpwalk.learn.evaluators import FAKE

SMALL = CmaConfig(popsize=8, iterations=4, seed=3)
SCENARIO = Scenario("nao-v5", 0.10, 0.4)


def new_run(config: CmaConfig = SMALL, scenario: Scenario = SCENARIO) -> ScenarioRun:
    return ScenarioRun(scenario, config, space_for(scenario.robot, scenario.step_length, scenario.step_period))


def comparable(obj):
    """``obj`` without wall times (the only fields allowed to differ between executors)."""
    if isinstance(obj, dict):
        return {k: comparable(v) for k, v in obj.items()
                if k not in ("wall_time_s", "session_wall_time_s", "executor")}
    if isinstance(obj, list):
        return [comparable(v) for v in obj]
    return obj


__all__ = ["FAKE", "SCENARIO", "SMALL", "comparable", "new_run"]
