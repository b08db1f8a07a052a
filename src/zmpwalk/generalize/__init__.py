"""Generalising the learned gaits to any supported speed (the paper's future work).

* :mod:`~zmpwalk.generalize.table`: the learned tables (from ``results.json``, package data);
* :mod:`~zmpwalk.generalize.models`: regressions speed -> Fourier terms (constant, linear,
  bilinear, quadratic, Gaussian process);
* :mod:`~zmpwalk.generalize.region`: the region of support (convex hull of the learned speeds);
* :mod:`~zmpwalk.generalize.height_model`: :class:`HeightModel`, rule-relative offset, reach guard;
* :mod:`~zmpwalk.generalize.crossval`: leave-one-out on the energy of the resulting walks;
* :mod:`~zmpwalk.generalize.heldout`: off-grid speeds against CMA-ES run there;
* :mod:`~zmpwalk.generalize.report`: tables for the reproduction report, package-data writer.

>>> from zmpwalk.generalize import load_model
>>> # load_model("nao-v5").predict(0.08, 0.7) -> array([C, b1, b2, a1, a2]) [m]
"""

from zmpwalk.generalize.height_model import (
    DEFAULT_SPEC,
    MODEL_SPECS,
    HeightModel,
    fit_height_model,
    load_model,
    plannable,
    reach_guard,
    rule_height,
)
from zmpwalk.generalize.models import MODEL_KINDS, SpeedModel, fit_model, grid_units
from zmpwalk.generalize.region import OutsideSupport, SupportRegion
from zmpwalk.generalize.table import (
    LearnedTable,
    from_results,
    load_shipped,
    read_results,
    write_table,
)

__all__ = [
    "DEFAULT_SPEC",
    "MODEL_KINDS",
    "MODEL_SPECS",
    "HeightModel",
    "LearnedTable",
    "OutsideSupport",
    "SpeedModel",
    "SupportRegion",
    "fit_height_model",
    "fit_model",
    "from_results",
    "grid_units",
    "load_model",
    "load_shipped",
    "plannable",
    "read_results",
    "reach_guard",
    "rule_height",
    "write_table",
]
