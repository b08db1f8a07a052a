"""The reproduction on top of the library: learning, baselines, generalisation, report, video.

:func:`reproduce` runs the paper's experiment for one robot (``zmpwalk reproduce``),
:func:`learn_scenario` one scenario (``zmpwalk learn``). This package imports ``learn``,
``generalize`` and ``report``; none of them imports it (``tests/test_layers.py`` checks that the
subpackages' imports form no cycle).

>>> from zmpwalk.learn import CmaConfig, Scenario, make_executor
>>> from zmpwalk.pipeline import learn_scenario, reproduce
>>> # reproduce("nao-v5", "out", CmaConfig(), make_executor(2))
"""

from zmpwalk.pipeline.reproduce import QUICK_CONFIG, learn_scenario, reproduce

__all__ = ["QUICK_CONFIG", "learn_scenario", "reproduce"]
