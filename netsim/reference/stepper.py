"""Stepping internals of the reference engine: solvers by name, sample points, a compiled step's dense output."""

from __future__ import annotations

import numpy as np
from scipy.integrate import BDF, DOP853, LSODA, RK23, RK45, Radau

_METHODS = {"RK23": RK23, "RK45": RK45, "DOP853": DOP853, "Radau": Radau, "BDF": BDF, "LSODA": LSODA}
# Hermite sample points inside a step for the DOP853 pre-check, and dense-output sample points
_HERMITE_THETA = np.array([0.25, 0.5, 0.75])
_DENSE_THETA = np.linspace(0.0, 1.0, 9)[1:-1]


class _StepDense:
    """The dense output of one compiled DOP853 step, as scipy's DOP853.dense_output() builds it."""

    def __init__(self, engine, t0, y0, t1, y1, K, mode):
        self.t0, self.y0, self.t1, self.y1 = t0, y0, t1, y1
        self._engine, self._K, self._mode = engine, K, mode

    def dense_output(self):
        from scipy.integrate._ivp.rk import Dop853DenseOutput

        return Dop853DenseOutput(self.t0, self.t1, self.y0, self.coefficients())

    def coefficients(self) -> np.ndarray:
        """F [7, n]: scipy's DOP853 interpolant coefficients of the step (3 extra stages)."""
        from scipy.integrate._ivp import dop853_coefficients as dc

        h = self.t1 - self.t0
        n = self.y0.size
        Kx = np.empty((dc.N_STAGES_EXTENDED, n))
        Kx[: dc.N_STAGES + 1] = self._K
        for s, (a, _c) in enumerate(zip(dc.A[dc.N_STAGES + 1 :], dc.C[dc.N_STAGES + 1 :]), start=dc.N_STAGES + 1):
            dy = Kx[:s].T @ a[:s] * h
            Kx[s] = self._engine._rhs_compiled(self.y0 + dy, self._mode)
        self._engine.dyn.evaluations += 3
        F = np.empty((dc.INTERPOLATOR_POWER, n))
        f_old, f_new = Kx[0], Kx[dc.N_STAGES]
        dy = self.y1 - self.y0
        F[0] = dy
        F[1] = h * f_old - dy
        F[2] = 2 * dy - h * (f_new + f_old)
        F[3:] = h * (dc.D @ Kx)
        return F


def _initial_step(fun, t0, y0, f0, mode, rtol, atol):
    """scipy's select_initial_step (Hairer's algorithm), as DOP853 calls it."""
    scale = atol + np.abs(y0) * rtol
    d0 = np.sqrt(np.mean((y0 / scale) ** 2))
    d1 = np.sqrt(np.mean((f0 / scale) ** 2))
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    f1 = fun(y0 + h0 * f0, mode)
    d2 = np.sqrt(np.mean(((f1 - f0) / scale) ** 2)) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1 / 8)  # scipy uses the error-estimator order, 7
    return min(100 * h0, h1)
