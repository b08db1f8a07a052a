"""The baseline height search (sim.baseline_height): highest walking height at or below the rule."""

from __future__ import annotations

import pytest

from zmpwalk.sim import baseline_height as bh
from zmpwalk.sim.episode import EpisodeSpec
from zmpwalk.walking import fixed_height


@pytest.fixture
def fake_walks(monkeypatch):
    """Replace the simulation by a rule: a walk stays up iff its height is at most ``limit``."""
    calls: list[list[float]] = []
    state = {"limit": 0.0}

    def stays_up(specs, nthread):
        calls.append([s.height[0] for s in specs])
        return [s.height[0] <= state["limit"] + 1e-12 for s in specs]

    monkeypatch.setattr(bh, "_stays_up", stays_up)
    bh._search.cache_clear()
    yield state, calls
    bh._search.cache_clear()


def test_rule_height_kept_when_it_walks(fake_walks):
    state, calls = fake_walks
    spec = EpisodeSpec("nao-rcss3d", 0.10, 0.4)
    rule = fixed_height("nao-rcss3d", 0.10, 0.4)
    state["limit"] = rule
    b = bh.baseline_height(spec)
    assert b.height == rule == b.rule_height and b.walks
    assert len(calls) == 1 and len(calls[0]) == bh.BATCH


@pytest.mark.parametrize("below_mm", [1, 2, 7, 9])
def test_highest_walking_step_below_the_rule(fake_walks, below_mm):
    """Walks only from ``below_mm`` under the rule: the answer is the first 2 mm step at or below
    that, exactly as a one-by-one scan from the top; batches stop at the first success."""
    state, calls = fake_walks
    spec = EpisodeSpec("nao-rcss3d", 0.10, 0.4)
    rule = fixed_height("nao-rcss3d", 0.10, 0.4)
    state["limit"] = rule - below_mm * 1e-3
    b = bh.baseline_height(spec)
    k = -(-below_mm // 2)  # ceil(below / 2 mm)
    assert b.height == pytest.approx(rule - k * bh.STEP, abs=1e-12) and b.walks
    first = [h for h, w in b.probes if w][0]
    assert first == b.height and all(not w for h, w in b.probes if h > b.height)
    assert len(calls) == k // bh.BATCH + 1


def test_no_walking_height_returns_the_rule_marked(fake_walks):
    state, calls = fake_walks
    state["limit"] = 0.0
    b = bh.baseline_height(EpisodeSpec("nao-v5", 0.06, 0.6))
    assert not b.walks and b.height == b.rule_height
    assert len(b.probes) == round(bh.DEPTH / bh.STEP) + 1
    assert min(h for h, _ in b.probes) == pytest.approx(b.rule_height - bh.DEPTH)


def test_cached_and_height_of_the_spec_ignored(fake_walks):
    state, calls = fake_walks
    state["limit"] = 1.0
    a = bh.baseline_height(EpisodeSpec("nao-v5", 0.10, 0.6))
    b = bh.baseline_height(EpisodeSpec("nao-v5", 0.10, 0.6, height=(0.2, 0, 0, 0, 0)))
    assert a is b and len(calls) == 1


def test_real_search_is_consistent_with_its_probes():
    """In simulation (4 s walk, one rollout of 4 heights at most per batch): the answer walked,
    every higher probe fell, and the top probe is the rule."""
    bh._search.cache_clear()
    b = bh.baseline_height(EpisodeSpec("nao-v5", 0.10, 0.6, duration=4.0))
    assert b.probes[0][0] == b.rule_height
    if b.walks:
        assert (b.height, True) in b.probes
        assert all(not w for h, w in b.probes if h > b.height)
    assert b.as_dict()["height_m"] == b.height
