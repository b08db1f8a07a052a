"""The speed-change experiment: abrupt, latched and CPG changes of the CoM height (paper Figs.
10-11), with seeded perturbed trials in MuJoCo.

Quick use::

    from zmpwalk.transition import TransitionSpec, run_transition
    res = run_transition(TransitionSpec("nao-v5", (0.06, 0.8), (0.10, 0.6), at=4.0, trials=3))
    res.doc["methods"]["cpg"]["falls"], res.doc["methods"]["abrupt"]["peak_zdd"]

CLI: ``zmpwalk transition --robot R --from L1,T1 --to L2,T2 --at S --trials N [--json]``.
"""

from zmpwalk.transition.experiment import (
    METHODS,
    TransitionResult,
    TransitionSpec,
    TrialPlan,
    change_range,
    check_change_time,
    plan_trial,
    run_transition,
)
from zmpwalk.transition.heights import DEFAULT_B2, default_height, load_table, speed_height
from zmpwalk.transition.metrics import switch_metrics
from zmpwalk.transition.perturb import Perturbation, draw, perturbed_model
from zmpwalk.transition.sources import (
    Faded,
    FloorGuard,
    SwitchedFourier,
    command_change,
    cpg_source,
    faded,
    fourier_floor,
)

__all__ = [
    "DEFAULT_B2",
    "METHODS",
    "Faded",
    "FloorGuard",
    "Perturbation",
    "SwitchedFourier",
    "TransitionResult",
    "TransitionSpec",
    "TrialPlan",
    "change_range",
    "check_change_time",
    "command_change",
    "cpg_source",
    "default_height",
    "draw",
    "faded",
    "fourier_floor",
    "load_table",
    "perturbed_model",
    "plan_trial",
    "run_transition",
    "speed_height",
    "switch_metrics",
]
