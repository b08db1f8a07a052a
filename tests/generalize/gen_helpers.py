"""Fake results documents and a fast stand-in for the fixed-height rule."""

import numpy as np

WALKABLE = [(L, T) for L in (0.06, 0.10, 0.14) for T in (0.4, 0.6, 0.8) if (L, T) != (0.14, 0.4)]


def fake_rule(robot, L, T):
    """A smooth stand-in for zmpwalk.walking.fixed_height [m]."""
    return 0.27 - 0.3 * (L - 0.06) - 0.005 * (T - 0.4)


def fake_doc(robot="nao-v5", offset=lambda L, T: 0.001 + 0.02 * (L - 0.1)):
    scen = []
    for L in (0.06, 0.10, 0.14, 0.18):
        for T in (0.4, 0.6, 0.8):
            if L == 0.18:
                scen.append({"step_length_m": L, "step_period_s": T, "status": "failed",
                             "message": "no start: out of reach"})
                continue
            C = fake_rule(robot, L, T) + offset(L, T)
            scen.append({"step_length_m": L, "step_period_s": T, "status": "ok",
                         "params": {"C": C, "b1": 0.0, "b2": -0.003 - 0.01 * (L - 0.1),
                                    "a1": 0.0, "a2": 0.001 * T},
                         "sum_tau2_learned": 1e4 * (1 + L), "sum_tau2_rule": 1.1e4 * (1 + L),
                         "fallen_learned": (L, T) == (0.14, 0.4)})
    return {"robot": robot, "config": {"popsize": 8, "iterations": 30, "seed": 1, "sigma0": 0.2,
                                       "cost": "tau2"},
            "quick": False, "wall_time_s": 400.0, "scenarios": scen}


def truth(L, T):
    """(C, b1, b2, a1, a2) of fake_doc's default offset at any speed [m]."""
    return np.array([fake_rule("", L, T) + 0.001 + 0.02 * (L - 0.1), 0, -0.003 - 0.01 * (L - 0.1),
                     0, 0.001 * T])
