"""Regression models from a walking speed ``(step length [m], step period [s])`` to Fourier terms.

Every model maps ``X (N, 2)`` speeds to ``Y (N, 5)`` targets, fitted on a handful of learned grid
speeds (8 or 9 per robot). Inputs are first scaled to grid units (:func:`grid_units`: 0.04 m of
step length and 0.2 s of period = 1, centred on (0.10 m, 0.6 s)), so every model sees the same
well-conditioned coordinates whatever the data.

* ``constant``: the mean of the targets (a reference: does speed matter at all?);
* ``linear``: ``y = w0 + w1 l + w2 t`` per output, least squares (the paper's suggestion);
* ``bilinear``: adds ``l t``; ``quadratic``: adds ``l t, l^2, t^2`` (ridge ``RIDGE`` on those
  three second-order weights, since 7 points and 6 weights nearly interpolate; linear data are
  still fitted exactly);
* ``gp``: the linear fit plus a Gaussian process on its residuals, squared-exponential kernel
  ``k(x, x') = s^2 exp(-|x - x'|^2 / (2 l^2))`` with noise ``n^2 = r s^2``; the length scale
  ``l`` and noise ratio ``r`` (shared by the outputs) maximise the summed log marginal likelihood
  over a grid, ``s^2`` per output in closed form (profiled). It reduces to ``linear`` when the
  residuals look like noise.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cho_factor, cho_solve

from zmpwalk.errors import InvalidParameter
from zmpwalk.validate import check_choice

#: Centre and scale of the grid units [m], [s].
GRID_CENTRE = (0.10, 0.6)
GRID_SCALE = (0.04, 0.2)
#: Ridge weight of the quadratic model's second-order terms [-] (grid units, per point).
RIDGE = 1e-2
#: Grids of the GP's length scale [grid units] and noise ratio r = n^2 / s^2 [-].
GP_LENGTHS = tuple(float(v) for v in np.geomspace(0.5, 8.0, 13))
GP_NOISE_RATIOS = tuple(float(v) for v in np.geomspace(1e-4, 10.0, 11))
MODEL_KINDS = ("constant", "linear", "bilinear", "quadratic", "gp")


def grid_units(X) -> np.ndarray:
    """Speeds ``(N, 2)`` [m, s] in grid units ``((L - 0.10) / 0.04, (T - 0.6) / 0.2)``."""
    X = np.atleast_2d(np.asarray(X, float))
    return (X - np.asarray(GRID_CENTRE)) / np.asarray(GRID_SCALE)


def _features(kind: str, U: np.ndarray) -> np.ndarray:
    l, t = U[:, 0], U[:, 1]
    cols = {"constant": [np.ones_like(l)],
            "linear": [np.ones_like(l), l, t],
            "bilinear": [np.ones_like(l), l, t, l * t],
            "quadratic": [np.ones_like(l), l, t, l * t, l * l, t * t]}[kind]
    return np.column_stack(cols)


def _lstsq(F: np.ndarray, Y: np.ndarray, ridge: float) -> np.ndarray:
    reg = np.eye(F.shape[1]) * ridge * len(F)
    reg[:3, :3] = 0.0  # the constant and linear weights are not shrunk
    return np.linalg.solve(F.T @ F + reg + 1e-12 * np.eye(F.shape[1]), F.T @ Y)


@dataclass
class SpeedModel:
    """One fitted model of ``kind`` (see the module docstring); ``fit`` then ``predict``.

    Attributes:
        kind: one of :data:`MODEL_KINDS`.
        info: fitted hyperparameters (GP: ``length``, ``noise_ratio``, ``log_ml``).
    """

    kind: str
    info: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        check_choice("model", self.kind, MODEL_KINDS)
        self._W: np.ndarray | None = None

    def fit(self, X, Y) -> SpeedModel:
        """Fit speeds ``X (N, 2)`` [m, s] to targets ``Y (N, D)``; returns self.

        Raises:
            InvalidParameter: fewer points than the model has weights, or non-finite data.
        """
        X, Y = np.atleast_2d(np.asarray(X, float)), np.asarray(Y, float)
        Y = Y.reshape(len(X), -1)
        if not (np.isfinite(X).all() and np.isfinite(Y).all()):
            raise InvalidParameter("model data are not finite")
        U = grid_units(X)
        base = "linear" if self.kind == "gp" else self.kind
        F = _features(base, U)
        if len(X) < F.shape[1]:
            raise InvalidParameter(
                f"{len(X)} speeds cannot fit the {self.kind} model; expected at least {F.shape[1]}")
        self._W = _lstsq(F, Y, RIDGE if self.kind == "quadratic" else 0.0)
        self._U, self._base = U, base
        if self.kind == "gp":
            self._fit_gp(U, Y - F @ self._W)
        return self

    def _fit_gp(self, U: np.ndarray, R: np.ndarray) -> None:
        d2 = ((U[:, None, :] - U[None, :, :]) ** 2).sum(-1)
        n = len(U)
        best = None
        for length in GP_LENGTHS:
            K0 = np.exp(-0.5 * d2 / length**2)
            for r in GP_NOISE_RATIOS:
                c = cho_factor(K0 + r * np.eye(n), lower=True)
                logdet = 2.0 * np.log(np.diag(c[0])).sum()
                quad = np.einsum("nd,nd->d", R, cho_solve(c, R))  # r^T K0^-1 r per output
                s2 = np.maximum(quad / n, 1e-30)
                log_ml = float(np.sum(-0.5 * n * np.log(s2) - 0.5 * logdet - 0.5 * n))
                if best is None or log_ml > best[0]:
                    best = (log_ml, length, r, cho_solve(c, R))
        log_ml, length, r, alpha = best
        self._gp = (length, alpha)
        self.info = {"length": length, "noise_ratio": r, "log_ml": log_ml}

    def predict(self, X) -> np.ndarray:
        """Targets ``(N, D)`` at speeds ``X (N, 2)`` [m, s]."""
        if self._W is None:
            raise InvalidParameter(f"the {self.kind} model is not fitted; call fit() first")
        U = grid_units(X)
        Y = _features(self._base, U) @ self._W
        if self.kind == "gp":
            length, alpha = self._gp
            d2 = ((U[:, None, :] - self._U[None, :, :]) ** 2).sum(-1)
            Y = Y + np.exp(-0.5 * d2 / length**2) @ alpha
        return Y


def fit_model(kind: str, X, Y) -> SpeedModel:
    """A :class:`SpeedModel` of ``kind`` fitted to speeds ``X (N, 2)`` and targets ``Y (N, D)``."""
    return SpeedModel(kind).fit(X, Y)
