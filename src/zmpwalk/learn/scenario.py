"""One scenario's whole experiment as an ask/tell state machine of batches.

Phases (each one batch of trials, so many scenarios can share one executor batch in lockstep):

1. ``start``: the fixed-height start ``x0`` (sets the penalty scale S) and the rest of round 1
   of the best-fixed-height search (:mod:`~zmpwalk.learn.baselines`);
2. ``cma``: CMA-ES iterations; the first also carries round 2 of the fixed-height search;
3. ``final``: the learned gait re-evaluated (a fresh 10 s episode that must not fall) and the
   fixed-height walk at the learned offset C (the paper's baseline);
4. ``done``: :meth:`ScenarioRun.result` gives the record written to ``results.json``.

With ``config.score_walks`` = K > 1 every trial of every phase is asked as K walks (the nominal
one and K - 1 perturbed, :mod:`~zmpwalk.learn.score_walks`), all in the phase's one batch, and
told back merged into one result per trial, so the phases and costs above are unchanged.

The object pickles whole (pycma's state and the random state included): the driver checkpoints it
after every ``tell``.
"""

from __future__ import annotations

import math

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn import baselines
from zmpwalk.learn.bounds import PARAM_NAMES, ParamSpace, space_for
from zmpwalk.learn.cmaes import CmaConfig, CmaSearch
from zmpwalk.learn.grid import Scenario
from zmpwalk.learn.objective import COST_TERM, scale_of, trial_cost
from zmpwalk.learn.score_walks import SEED_OFFSET, aggregate, expand, perturbations

#: Terms kept in each record (``score_walks``/``sum_tau2_walks`` only with K > 1 scoring walks).
RECORD_TERMS = ("sum_tau2", "joule_energy_J", "fallen", "time_to_fall_s", "distance_m",
                "commanded_distance_m", "cot", "score_walks", "sum_tau2_walks")


def make_record(result: dict, outcome: str | None = None) -> dict:
    """A compact record of one episode result (status, outcome and the terms we report)."""
    terms = result.get("terms") or {}
    rec = {"status": result.get("status")}
    if outcome is not None:
        rec["outcome"] = outcome
    if result.get("status") != "ok":
        rec["message"] = str(result.get("message", ""))[:200]
    for k in RECORD_TERMS:
        if k in terms:
            rec[k] = terms[k]
    return rec


def _reduction(learned, baseline) -> float | None:
    try:
        a, b = float(learned), float(baseline)
    except (TypeError, ValueError):
        return None
    if not (math.isfinite(a) and math.isfinite(b)) or b <= 0:
        return None
    return 1.0 - a / b


class ScenarioRun:
    """The experiment of one :class:`Scenario` (see the module docstring)."""

    def __init__(self, scenario: Scenario, config: CmaConfig, space: ParamSpace | None = None) -> None:
        self.scenario = scenario
        self.config = config
        self.space = space if space is not None else space_for(
            scenario.robot, scenario.step_length, scenario.step_period, scenario.duration)
        self.search = CmaSearch(self.space, config)
        self.phase = "start"
        self.scale: float | None = None
        self.scale_source = ""
        self.failure = ""
        self.fixed: list[tuple[float, float, dict]] = []  # (C [m], cost, record)
        self.final: dict[str, dict] = {}
        self.learned: tuple[np.ndarray, float, dict] | None = None
        self.episodes = 0
        self.baseline_search: dict | None = None  # the start's search (walking_start), if run
        self.wall_time_s = 0.0
        self._pending: list[tuple[str, np.ndarray]] | None = None

    @classmethod
    def failed(cls, scenario: Scenario, config: CmaConfig, message: str) -> ScenarioRun:
        """A run that cannot start (e.g. the walk has no fixed-height rule): done, with ``message``."""
        run = cls(scenario, config, ParamSpace(rule_height=0.25))  # placeholder box, never used
        run.phase, run.failure, run.space_ok = "done", message, False
        return run

    space_ok = True  #: False for a :meth:`failed` run (its box is a placeholder)

    # -- bookkeeping -------------------------------------------------------------------------
    @property
    def done(self) -> bool:
        return self.phase == "done"

    @property
    def walks(self) -> int:
        """K, the walks that score each trial (1 for checkpoints of earlier versions too)."""
        return int(getattr(self.config, "score_walks", 1))

    @property
    def total_episodes(self) -> int:
        """Episodes (walks) of the whole run (for progress bars)."""
        return (self.config.fixed_budget + self.config.trials + 2) * self.walks if self.space_ok else 0

    def same_setup(self, other: ScenarioRun) -> bool:
        return (self.scenario, self.config, self.space) == (other.scenario, other.config, other.space)

    def _cost(self, params: np.ndarray, result: dict):
        u = self.space.to_unit(params)
        return trial_cost(result, self.scale, float(self.space.unit_distance(u)),
                          self.scenario.duration, self.config.cost)

    # -- ask/tell ----------------------------------------------------------------------------
    def ask(self) -> list[tuple]:
        """The trials of the current phase (the same ones until :meth:`tell`)."""
        if self.done:
            return []
        if self._pending is None:
            self._pending = self._next_batch()
        trials = [self.scenario.trial(p) for _, p in self._pending]
        if self.walks == 1:
            return trials
        perts = perturbations(self.walks, self.config.seed)
        return [w for t in trials for w in expand(t, perts)]

    def _next_batch(self) -> list[tuple[str, np.ndarray]]:
        budget = self.config.fixed_budget
        if self.phase == "start":
            grid = baselines.first_round(self.space, budget)[:-1]  # its top is the start itself
            return [("ref", self.space.x0)] + [("fixed", baselines.fixed(c)) for c in grid]
        if self.phase == "cma":
            batch = [("cma", p) for p in self.search.ask()]
            if self.search.iteration == 0:
                best_c = baselines.best_fixed(self.fixed)[0]
                batch += [("fixed", baselines.fixed(c))
                          for c in baselines.second_round(self.space, budget, best_c)]
            return batch
        best = self.search.best()[0]
        return [("learned", best), ("offset", baselines.fixed(best[0]))]

    def tell(self, results: list[dict], wall_time_s: float = 0.0) -> None:
        """Hand back the results of :meth:`ask`'s trials, in order; advances the phase."""
        if self._pending is None:
            raise InvalidParameter("tell() without a pending ask()")
        k = self.walks
        if len(results) != k * len(self._pending):
            raise InvalidParameter(f"tell() got {len(results)} results for {len(self._pending)} trials "
                                   f"of {k} walk(s) each; expected {k * len(self._pending)}")
        pending, self._pending = self._pending, None
        self.episodes += len(results)
        if k > 1:
            results = [aggregate(results[i:i + k]) for i in range(0, len(results), k)]
        self.wall_time_s += float(wall_time_s)
        if self.phase == "start":
            self._tell_start(pending, results)
        elif self.phase == "cma":
            costs, records = [], []
            for (tag, p), res in zip(pending, results, strict=True):
                tc = self._cost(p, res)
                if tag == "cma":
                    costs.append(tc.cost)
                    records.append(make_record(res, tc.outcome))
                else:
                    self.fixed.append((float(p[0]), tc.cost, make_record(res, tc.outcome)))
            self.search.tell(costs, records)
            if self.search.done:
                self.learned = self.search.best()
                self.phase = "final"
        else:
            for (tag, p), res in zip(pending, results, strict=True):
                tc = self._cost(p, res)
                self.final[tag] = make_record(res, tc.outcome) | {"cost": tc.cost}
                if tag == "offset":
                    self.fixed.append((float(p[0]), tc.cost, self.final[tag]))
            self.phase = "done"

    def _tell_start(self, pending, results) -> None:
        term = COST_TERM[self.config.cost]
        ref = results[0]
        try:
            self.scale = scale_of(ref, self.config.cost)
            self.scale_source = "fixed-height start"
        except InvalidParameter as exc:
            walked = [r["terms"][term] for r in results[1:]
                      if r.get("status") == "ok" and not (r.get("terms") or {}).get("fallen", True)
                      and math.isfinite(float((r.get("terms") or {}).get(term, math.nan)))
                      and float(r["terms"][term]) > 0]
            if not walked:
                self.failure = f"no fixed-height walk gave a cost scale: {exc}"
                self.phase = "done"
                return
            self.scale = float(min(walked))
            self.scale_source = "cheapest walking fixed height of round 1 (the start failed)"
        for (_tag, p), res in zip(pending, results, strict=True):
            tc = self._cost(p, res)
            self.fixed.append((float(p[0]), tc.cost, make_record(res, tc.outcome)))
        self.phase = "cma"

    # -- result ------------------------------------------------------------------------------
    def result(self) -> dict:
        """The scenario's record for ``results.json`` (see the README's results schema)."""
        sc = self.scenario
        out = {
            "robot": sc.robot, "step_length_m": sc.step_length, "step_period_s": sc.step_period,
            "duration_s": sc.duration, "cost": self.config.cost,
            "feedback": bool(getattr(sc, "feedback", False)),
            "status": "failed" if self.failure else ("ok" if self.done else "incomplete"),
            "message": self.failure,
            "rule_height_m": self.space.rule_height if self.space_ok else None,
            "baseline_search": getattr(self, "baseline_search", None),  # older checkpoints: none
            "scale": self.scale, "scale_source": self.scale_source,
            "trials": self.search.iteration * self.config.popsize,
            "episodes": self.episodes, "wall_time_s": self.wall_time_s,
            "convergence": self.search.log,
        }
        if not self.done or self.failure:
            return out
        params, cost, rec = self.learned
        learned, offset = self.final["learned"], self.final["offset"]
        c_best, cost_best, best = baselines.best_fixed(self.fixed)
        ref = self.fixed[0][2]
        offset_fell = bool(offset.get("fallen", True)) or offset.get("status") != "ok"
        best_fell = bool(best.get("fallen", True)) or best.get("status") != "ok"

        def vs(a, b, fell):  # a fallen baseline is no walk to compare energies with
            return None if fell else _reduction(a, b)

        out.update({
            "params": dict(zip(PARAM_NAMES, map(float, params), strict=True)),
            "learned_cost": cost,
            "sum_tau2_learned": learned.get("sum_tau2"),
            "sum_tau2_fixed_offset": offset.get("sum_tau2"),
            "sum_tau2_best_fixed": best.get("sum_tau2"),
            "sum_tau2_rule": ref.get("sum_tau2"),
            "best_fixed_height_m": c_best,
            "reduction_vs_offset": vs(learned.get("sum_tau2"), offset.get("sum_tau2"), offset_fell),
            "reduction_vs_best_fixed": vs(learned.get("sum_tau2"), best.get("sum_tau2"), best_fell),
            "reduction_vs_rule": _reduction(learned.get("sum_tau2"), ref.get("sum_tau2")),
            "joule_learned_J": learned.get("joule_energy_J"),
            "joule_fixed_offset_J": offset.get("joule_energy_J"),
            "joule_best_fixed_J": best.get("joule_energy_J"),
            "joule_reduction_vs_offset": vs(learned.get("joule_energy_J"),
                                            offset.get("joule_energy_J"), offset_fell),
            "joule_reduction_vs_best_fixed": vs(learned.get("joule_energy_J"),
                                                best.get("joule_energy_J"), best_fell),
            "fallen_learned": bool(learned.get("fallen", True)) or learned.get("status") != "ok",
            "learned_outcome": learned.get("outcome"),
            "time_to_fall_learned_s": learned.get("time_to_fall_s"),
            "distance_learned_m": learned.get("distance_m"),
            "fallen_fixed_offset": offset_fell,
            "fallen_best_fixed": best_fell,
            "reevaluation": learned,
            "reevaluation_matches_learning": bool(
                learned.get("sum_tau2") == rec.get("sum_tau2") and learned.get("status") == rec.get("status")),
            "fixed_height_search": [{"C": c, "cost": k} | r for c, k, r in self.fixed],
        })
        if self.walks > 1:
            out["score_walks"] = self._score_summary(learned, offset)
        return out

    def _score_summary(self, learned: dict, offset: dict) -> dict:
        """With K > 1: the scoring walks' draws and the learned gait's nominal walk apart."""
        perts = perturbations(self.walks, self.config.seed)
        lw, ow = learned.get("sum_tau2_walks") or [None], offset.get("sum_tau2_walks") or [None]
        return {
            "walks": self.walks, "statistic": "mean over the walks; a fall in any walk is a fall",
            "seed": self.config.seed + SEED_OFFSET,
            "perturbations": [{"torso_mass_ratio": m, "friction": f} for m, f in perts],
            "sum_tau2_learned_nominal": lw[0], "sum_tau2_fixed_offset_nominal": ow[0],
            "reduction_vs_offset_nominal": _reduction(lw[0], ow[0]),
        }
