"""Regression models over speed: exact recovery of their own function class, GP limits, errors."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.generalize.models import MODEL_KINDS, SpeedModel, fit_model, grid_units

GRID = np.array([(L, T) for L in (0.06, 0.10, 0.14) for T in (0.4, 0.6, 0.8)])
OFF = np.array([(0.08, 0.5), (0.07, 0.65), (0.12, 0.75)])


def _lin(X):
    u = grid_units(X)
    return np.column_stack([0.25 + 0.01 * u[:, 0] - 0.004 * u[:, 1], -0.003 + 0.001 * u[:, 1]])


def test_grid_units_centre_and_scale():
    np.testing.assert_allclose(grid_units([[0.10, 0.6], [0.14, 0.8]]), [[0, 0], [1, 1]], atol=1e-12)


@pytest.mark.parametrize("kind", ["linear", "bilinear", "quadratic", "gp"])
def test_linear_data_are_recovered_off_the_grid(kind):
    # tol: 1e-9 m for least squares; the quadratic's ridge shrinks only the (zero) curvature
    # terms, the GP's residuals are zero
    m = fit_model(kind, GRID, _lin(GRID))
    np.testing.assert_allclose(m.predict(OFF), _lin(OFF), atol=1e-9 if kind != "quadratic" else 2e-5)


def test_bilinear_recovers_a_twist_linear_cannot():
    u = grid_units(GRID)
    Y = (u[:, 0] * u[:, 1])[:, None] * 1e-3
    uo = grid_units(OFF)
    truth = (uo[:, 0] * uo[:, 1])[:, None] * 1e-3
    np.testing.assert_allclose(fit_model("bilinear", GRID, Y).predict(OFF), truth, atol=1e-12)
    assert np.abs(fit_model("linear", GRID, Y).predict(OFF) - truth).max() > 1e-4


def test_gp_interpolates_a_smooth_bump_better_than_linear():
    dense = np.array([(L, T) for L in np.linspace(0.06, 0.14, 5) for T in np.linspace(0.4, 0.8, 5)])

    def f(X):
        u = grid_units(X)
        return np.exp(-(u ** 2).sum(1))[:, None] * 1e-3

    gp, lin = fit_model("gp", dense, f(dense)), fit_model("linear", dense, f(dense))
    err_gp = np.abs(gp.predict(OFF) - f(OFF)).max()
    err_lin = np.abs(lin.predict(OFF) - f(OFF)).max()
    assert err_gp < 0.2 * err_lin
    assert set(gp.info) == {"length", "noise_ratio", "log_ml"}


def test_constant_is_the_mean():
    Y = _lin(GRID)
    np.testing.assert_allclose(fit_model("constant", GRID, Y).predict(OFF), np.tile(Y.mean(0), (3, 1)))


def test_errors_name_the_problem():
    with pytest.raises(InvalidParameter, match=r"2 speeds cannot fit the bilinear model; expected at least 4"):
        fit_model("bilinear", GRID[:2], _lin(GRID[:2]))
    with pytest.raises(InvalidParameter, match=r"the linear model is not fitted; call fit\(\) first"):
        SpeedModel("linear").predict(OFF)
    with pytest.raises(InvalidParameter, match="model"):
        SpeedModel("cubic")
    with pytest.raises(InvalidParameter, match="not finite"):
        fit_model("linear", GRID, np.full((9, 1), np.nan))
    assert MODEL_KINDS == ("constant", "linear", "bilinear", "quadratic", "gp")
