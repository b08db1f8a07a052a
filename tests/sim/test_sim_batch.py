"""Walks are planned and stepped SIM_BATCH at a time (memory: a 10 s walk holds ~27 MB of
physics-rate histories and servo input), with the same results as in one batch."""

import numpy as np
import pytest

from zmpwalk.sim import episode
from zmpwalk.sim.episode import run_episodes
from zmpwalk.walking import WalkSpec, fixed_height


def _specs():
    C = fixed_height("nao-v5", 0.06, 0.4, 3.0)
    # five distinct walks, one asked twice (planned once), one out of reach (never stepped)
    specs = [WalkSpec("nao-v5", 0.06, 0.4, (C - 1e-4 * k, 0.0, 0.0, 0.0, 0.0), 3.0) for k in range(5)]
    return [*specs, specs[1], WalkSpec("nao-v5", 0.06, 0.4, (0.40, 0.0, 0.0, 0.0, 0.0), 3.0)]


def _calls(monkeypatch):
    sizes = []
    real_rollout, real_batch = episode.rollout.rollout, episode.stepper.run_batch

    def rollout(m, d, init, u, *a, **k):
        sizes.append(len(init))
        return real_rollout(m, d, init, u, *a, **k)

    def run_batch(m, init, *a, **k):
        sizes.append(len(init))
        return real_batch(m, init, *a, **k)

    monkeypatch.setattr(episode.rollout, "rollout", rollout)
    monkeypatch.setattr(episode.stepper, "run_batch", run_batch)
    return sizes


@pytest.mark.parametrize("early_exit_s", [None, 1.0])
def test_batches_of_sim_batch_walks_give_the_results_of_one_batch(monkeypatch, early_exit_s):
    specs = _specs()
    sizes = _calls(monkeypatch)
    one = run_episodes(specs, early_exit_s=early_exit_s)  # 6 walks stepped < SIM_BATCH = 16
    assert sizes == [6]
    sizes.clear()
    monkeypatch.setattr(episode, "SIM_BATCH", 2)
    split = run_episodes(specs, early_exit_s=early_exit_s)
    # distinct walks prepared 2 at a time: {0, 1 (twice)} -> 2 + 1 episodes, {2, 3}, {4, out of reach}
    assert sizes == [2, 1, 2, 1]
    assert [r.status for r in split] == ["ok"] * 6 + ["unreachable"]
    for a, b in zip(one, split, strict=True):  # exactly equal: every episode from its own state
        assert (a.status, a.message) == (b.status, b.message)
        assert a.terms == b.terms
    assert split[1].terms == split[5].terms


def test_simulate_splits_its_batch(monkeypatch):
    prepared = [episode.prepare(s) for s in _specs()[:5]]
    whole = episode.simulate(prepared)
    sizes = _calls(monkeypatch)
    monkeypatch.setattr(episode, "SIM_BATCH", 3)
    parts = episode.simulate(prepared)
    assert sizes == [3, 2]
    assert [r.terms for r in parts] == [r.terms for r in whole]
    assert np.isfinite([r.terms["sum_tau2"] for r in parts]).all()
