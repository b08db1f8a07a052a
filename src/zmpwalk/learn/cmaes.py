"""CMA-ES over the normalised height parameters: pycma's ask/tell with an isolated random state.

By default pycma samples from NumPy's *global* random state (its ``seed`` option just seeds it),
and pickling an optimiser silently swaps that for a private copy (``np.random.randn`` is a bound
method of the global ``RandomState``), so a resumed run would not match an uninterrupted one.
So that a run is a pure function of its seed, whatever else the process does (other scenarios
stepped in lockstep, an in-process evaluator, a resume in a new process), :class:`CmaSearch`
gives pycma its own ``RandomState(seed)`` through the ``randn`` option (it pickles with the
optimiser), and for any stray use of the global state in pycma also swaps in a private copy of
that around every pycma call (part of the checkpoint too). Bounds are the unit cube, handled by pycma's default
``BoundTransform`` (``ask`` returns points inside the box, smoothly folded).

The budget is fixed, as in the paper: ``iterations`` generations of ``popsize`` candidates, pycma's
own termination criteria are not consulted.
"""

from __future__ import annotations

import contextlib
from dataclasses import asdict, dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn.bounds import ParamSpace
from zmpwalk.learn.objective import COSTS
from zmpwalk.limits import ITERATIONS, LEARN_FEEDBACK, POPSIZE, SCORE_WALKS, SEED
from zmpwalk.validate import check_choice, check_int, check_range

#: :attr:`CmaConfig.feedback` values.
FEEDBACK_MODES = LEARN_FEEDBACK


@dataclass(frozen=True)
class CmaConfig:
    """Settings of one learning run.

    Attributes:
        popsize: candidates per iteration (the paper: 8).
        iterations: generations (the paper: 30, i.e. 240 trials).
        seed: seed of the optimiser's random numbers, an integer >= 0.
        sigma0: initial step size in normalised units (0.2 = a fifth of each range: 1 cm of C,
            6 mm of an amplitude with the default box).
        cost: "tau2" (sum of squared torques, the paper's) or "joule".
        fixed_budget: episodes of the best-fixed-height search (two rounds of half each).
        score_walks: walks that score each trial, K (1..16): the nominal walk and K - 1 seeded
            perturbed ones, averaged (:mod:`zmpwalk.learn.score_walks`); 1 = the nominal walk
            alone (and then absent from :meth:`as_dict`, so documents of K = 1 stay those of
            earlier versions).
        feedback: which scenarios walk with the balance feedback (:mod:`zmpwalk.balance`):
            ``"auto"`` (default) those whose open-loop fixed-height scan finds no height that
            stays up, or whose open-loop start does not walk all
            :data:`~zmpwalk.learn.baselines.ROBUST_WALKS` perturbed walks
            (:func:`~zmpwalk.learn.baselines.start_robustness`; the rest walk open loop, as
            before), ``"on"`` all, ``"off"`` none (a
            scenario without an open-loop start then fails). A scenario learned with the
            feedback walks every trial, baseline and re-evaluation with it
            (:attr:`zmpwalk.learn.grid.Scenario.feedback`). Absent from :meth:`as_dict` when
            ``"auto"``.
    """

    popsize: int = 8
    iterations: int = 30
    seed: int = 1
    sigma0: float = 0.2
    cost: str = "tau2"
    fixed_budget: int = 12
    score_walks: int = 1
    feedback: str = "auto"

    def __post_init__(self) -> None:
        for name, (lo, hi) in (("popsize", POPSIZE), ("iterations", ITERATIONS), ("seed", SEED),
                               ("fixed_budget", (2, 1000)), ("score_walks", SCORE_WALKS)):
            object.__setattr__(self, name, check_int(name, getattr(self, name), lo, hi))
        check_range("sigma0", self.sigma0, 0.0, 1.0, lo_open=True)
        check_choice("cost", self.cost, COSTS)
        check_choice("feedback", self.feedback, FEEDBACK_MODES)

    @property
    def trials(self) -> int:
        """CMA-ES trials: ``popsize * iterations``."""
        return self.popsize * self.iterations

    def as_dict(self) -> dict:
        out = asdict(self)
        if out["score_walks"] == 1:
            del out["score_walks"]
        if out["feedback"] == "auto":
            del out["feedback"]
        return out


@contextlib.contextmanager
def _numpy_state(holder):
    """Run the block with ``holder.rng_state`` as NumPy's global state; store it back after."""
    saved = np.random.get_state()  # noqa: NPY002
    try:
        if holder.rng_state is None:
            np.random.seed(holder.config.seed)  # noqa: NPY002
        else:
            np.random.set_state(holder.rng_state)  # noqa: NPY002
        yield
    finally:
        holder.rng_state = np.random.get_state()  # noqa: NPY002
        np.random.set_state(saved)  # noqa: NPY002


class CmaSearch:
    """pycma ask/tell over ``space``'s unit cube, with a per-iteration log.

    ``ask()`` returns the pending candidates ``(popsize, 5)`` [m] (the same ones until ``tell``);
    ``tell(costs, records)`` hands back their finite costs and appends one log entry:
    ``iteration, candidates (popsize, 5) [m], costs, records (per-candidate measurements),
    best (iteration's lowest cost), median, best_so_far, sigma (before the update)``.
    """

    def __init__(self, space: ParamSpace, config: CmaConfig) -> None:
        import cma

        self.space = space
        self.config = config
        self.rng_state = None
        self.iteration = 0
        self.log: list[dict] = []
        self._pending: list[np.ndarray] | None = None
        self.random = np.random.RandomState(config.seed)
        opts = {
            "popsize": config.popsize, "seed": float("nan"), "randn": self.random.randn,
            "bounds": [[0.0] * 5, [1.0] * 5],
            "verbose": -9, "verb_disp": 0, "verb_log": 0, "verb_filenameprefix": "",
        }
        with _numpy_state(self):
            self.es = cma.CMAEvolutionStrategy(space.u0.tolist(), config.sigma0, opts)

    @property
    def done(self) -> bool:
        return self.iteration >= self.config.iterations

    def ask(self) -> np.ndarray:
        if self.done:
            raise InvalidParameter(f"the search has run its {self.config.iterations} iterations")
        if self._pending is None:
            with _numpy_state(self):
                self._pending = [np.asarray(u, float) for u in self.es.ask()]
        return self.space.to_params(np.array(self._pending))

    def tell(self, costs, records: list[dict] | None = None) -> None:
        if self._pending is None:
            raise InvalidParameter("tell() without a pending ask()")
        costs = [float(c) for c in costs]
        if len(costs) != len(self._pending) or not np.all(np.isfinite(costs)):
            raise InvalidParameter(
                f"tell() got {len(costs)} costs for {len(self._pending)} candidates; expected "
                "one finite cost each"
            )
        sigma = float(self.es.sigma)
        with _numpy_state(self):
            self.es.tell(self._pending, costs)
        prev = self.log[-1]["best_so_far"] if self.log else np.inf
        self.log.append({
            "iteration": self.iteration + 1,
            "candidates": self.space.to_params(np.array(self._pending)).tolist(),
            "costs": costs,
            "records": records or [{} for _ in costs],
            "best": min(costs),
            "median": float(np.median(costs)),
            "best_so_far": min(prev, min(costs)),
            "sigma": sigma,
        })
        self._pending = None
        self.iteration += 1

    def best(self) -> tuple[np.ndarray, float, dict]:
        """``(params (5,) [m], cost, record)`` of the lowest-cost candidate evaluated so far."""
        if not self.log:
            raise InvalidParameter("no candidate has been evaluated yet")
        flat = [(c, i, k) for i, e in enumerate(self.log) for k, c in enumerate(e["costs"])]
        c, i, k = min(flat)
        e = self.log[i]
        return np.array(e["candidates"][k]), c, e["records"][k]
