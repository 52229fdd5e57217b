"""Variable-order, variable-step BDF (NDF) integrator for stiff banded systems dy/dt = F(t, y).

The algorithm is that of scipy's ``solve_ivp(method="BDF")`` (Shampine & Reichelt 1997, the
MATLAB ode15s NDF formulas, orders 1 to 5, quasi-constant step size with backward-difference
rescaling), rewritten for this problem:

  * the Newton matrix I - c J is banded and factorised with LAPACK gbtrf/gbtrs (O(n bw^2)),
    where scipy's generic path uses a dense or sparse LU;
  * the Jacobian is the caller's banded one (built from local face fluxes in ``model``), so
    a re-evaluation costs a few residual evaluations instead of a finite-difference sweep;
  * sample times are served from the BDF interpolating polynomial as steps pass them, with
    no per-sample Python work beyond a matrix product.

Error control: RMS norm of the local error estimate scaled by atol + rtol |y| (as scipy).
Newton: simplified (Jacobian frozen until Newton fails to converge, or converges slowly: see
NEWTON_SLOW), at most 7 iterations.
Linear in the state: sums conserved by the right-hand side (the large-species volume)
are conserved by every step, to round-off, because the Jacobian's columns telescope too.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

MAX_ORDER = 5
# scipy uses 4 and a Newton tolerance capped at 0.03. The start from rest, where the
# regularised stress turns from viscous to plastic cell by cell, needs more iterations on
# fine grids (1600 cells: 4 iterations cost 1800 failed Newton solves, 7 cost 480), and
# at loose rtol (1e-3) the 0.03 cap let inexact stages stall the step-size control.
NEWTON_MAXITER = 7
NEWTON_TOL_CAP = 0.003
# scipy keeps a Jacobian until Newton fails. The banded one costs about five residual
# evaluations (one batched call of the face fluxes), so after a step whose Newton needed this
# many iterations on a Jacobian not evaluated within that step it is re-evaluated at the
# accepted state (which still counts as not current: a Newton failure in the next step
# evaluates it again at that step's predictor, as scipy does). Measured on the
# reference case (benchmarks/continuum_speed.py): 4 saves most at 200 cells but costs half as
# much again at 1600 cells, where Newton failures at the stress regularisation dominate; 5
# saves a quarter of the residual evaluations at 200 cells and about breaks even at 1600.
NEWTON_SLOW = 5
MIN_FACTOR, MAX_FACTOR = 0.2, 10.0
KAPPA = np.array([0.0, -0.1850, -1.0 / 9, -0.0823, -0.0415, 0.0])  # NDF coefficients (ode15s)
GAMMA = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, MAX_ORDER + 1))])
ALPHA = (1.0 - KAPPA) * GAMMA
ERROR_CONST = KAPPA * GAMMA + 1.0 / np.arange(1, MAX_ORDER + 2)


class IntegrationError(RuntimeError):
    """The integrator could not continue (step size underflow, non-finite values, step limit)."""


class WallLimitReached(IntegrationError):
    """The wall-clock limit was reached: the run is stopped, not failed."""


@dataclass
class Statistics:
    steps: int = 0
    rejected_steps: int = 0
    rhs_evaluations: int = 0
    jacobian_evaluations: int = 0
    lu_decompositions: int = 0
    newton_iterations: int = 0
    newton_failures: int = 0
    min_step: float = math.inf
    max_step: float = 0.0
    max_order_used: int = 1


def _rescaling(order: int, factor: float) -> np.ndarray:
    """Matrix that rescales backward differences from step h to factor * h."""
    i = np.arange(1, order + 1)[:, None]
    j = np.arange(1, order + 1)
    m = np.zeros((order + 1, order + 1))
    m[1:, 1:] = (i - 1 - factor * j) / i
    m[0] = 1.0
    return np.cumprod(m, axis=0)


def _change_differences(d: np.ndarray, order: int, factor: float) -> None:
    ru = _rescaling(order, factor).dot(_rescaling(order, 1.0))
    d[:order + 1] = ru.T.dot(d[:order + 1])


def _rms(x) -> float:
    return math.sqrt(x.dot(x) / x.size)


class BandedBDF:
    """Integrate dy/dt = rhs(t, y) from t0 to t_end.

    jacobian(t, y) -> (3 bw + 1, n) LAPACK gbtrf storage, A[i, j] at [2 bw + i - j, j].
    ``run`` calls on_samples(times, states (k, n), first_index) for the sorted sample times,
    on_step(t, y) after each accepted step, on_interval(t_old, t, interpolant) with the
    step's interpolating polynomial (interpolant(times) -> states (k, n) on [t_old, t])
    and progress(t) for a progress display.
    """

    def __init__(self, rhs: Callable, jacobian: Callable, bandwidth: int, rtol: float, atol,
                 first_step: float, max_steps: int = 200_000):
        self.rhs, self.jacobian, self.bw = rhs, jacobian, bandwidth
        self.rtol, self.atol, self.first_step, self.max_steps = rtol, atol, first_step, max_steps
        self.newton_tol = max(10 * np.finfo(float).eps / rtol, min(NEWTON_TOL_CAP, rtol ** 0.5))
        self.stats = Statistics()
        from scipy.linalg import lapack  # on first use: keeps `import continuum` light
        self._gbtrf, self._gbtrs = lapack.dgbtrf, lapack.dgbtrs

    def _factor(self, jac, c):
        matrix = -c * jac
        matrix[2 * self.bw] += 1.0
        lu, piv, info = self._gbtrf(matrix, self.bw, self.bw)
        self.stats.lu_decompositions += 1
        if info != 0:
            raise IntegrationError(f"singular Newton matrix (LAPACK dgbtrf info = {info})")
        return lu, piv

    def _solve(self, lu, b):
        return self._gbtrs(lu[0], self.bw, self.bw, b, lu[1])[0]

    def _newton(self, t_new, y_predict, c, psi, lu, scale):
        """Solve y - c F(t_new, y) = y_predict - psi ... in the correction form of scipy."""
        d = np.zeros_like(y_predict)
        y = y_predict.copy()
        norm_old = None
        converged = False
        for k in range(NEWTON_MAXITER):
            f = self.rhs(t_new, y)
            self.stats.rhs_evaluations += 1
            if not math.isfinite(f.sum()):  # a NaN or an infinity anywhere
                break
            dy = self._solve(lu, c * f - psi - d)
            self.stats.newton_iterations += 1
            norm = _rms(dy / scale)
            rate = None if norm_old is None else norm / norm_old
            if rate is not None and (rate >= 1 or rate ** (NEWTON_MAXITER - k) / (1 - rate) * norm > self.newton_tol):
                break
            y += dy
            d += dy
            if norm == 0 or (rate is not None and rate / (1 - rate) * norm < self.newton_tol):
                converged = True
                break
            norm_old = norm
        return converged, k + 1, y, d

    def run(self, t0, y0, t_end, sample_times=(), on_samples=None, on_step=None, progress=None,
            wall_limit: float | None = None, on_interval=None):
        st = self.stats
        samples = np.asarray(sample_times, dtype=float)
        t, y = float(t0), np.array(y0, dtype=float)
        self.t, self.y = t, y
        n = y.size
        f = self.rhs(t, y)
        st.rhs_evaluations += 1
        next_sample = int(np.searchsorted(samples, t, side="right"))
        if on_samples is not None and next_sample:
            on_samples(samples[:next_sample], np.repeat(y[None], next_sample, axis=0), 0)
        h = min(self.first_step, t_end - t)
        diffs = np.zeros((MAX_ORDER + 3, n))
        diffs[0], diffs[1] = y, f * h
        order, equal_steps = 1, 0
        jac = self.jacobian(t, y)
        st.jacobian_evaluations += 1
        jac_current, lu = True, None
        started = time.perf_counter()
        while t < t_end:
            if st.steps + st.rejected_steps >= self.max_steps:
                raise IntegrationError(f"step limit {self.max_steps} reached at t = {t:g}")
            if wall_limit is not None and time.perf_counter() - started > wall_limit:
                raise WallLimitReached(f"wall-clock limit {wall_limit:g} s reached at t = {t:g}")
            accepted = False
            while not accepted:
                if h < 10 * np.spacing(max(abs(t), 1.0)):
                    raise IntegrationError(f"step size underflow (h = {h:.3g}) at t = {t:g}")
                t_new = t + h
                if t_new > t_end or t_end - t_new < 1e-9 * h:
                    _change_differences(diffs, order, (t_end - t) / h)
                    equal_steps, lu = 0, None
                    t_new, h = t_end, t_end - t
                y_predict = diffs[:order + 1].sum(axis=0)
                scale = self.atol + self.rtol * np.abs(y_predict)
                psi = diffs[1:order + 1].T.dot(GAMMA[1:order + 1]) / ALPHA[order]
                c = h / ALPHA[order]
                while True:
                    if lu is None:
                        lu = self._factor(jac, c)
                    converged, iterations, y_new, d = self._newton(t_new, y_predict, c, psi, lu, scale)
                    if converged or jac_current:
                        break
                    jac, jac_current, lu = self.jacobian(t_new, y_predict), True, None
                    st.jacobian_evaluations += 1
                if not converged:
                    st.newton_failures += 1
                    st.rejected_steps += 1
                    h *= 0.5
                    _change_differences(diffs, order, 0.5)
                    equal_steps, lu = 0, None
                    continue
                safety = 0.9 * (2 * NEWTON_MAXITER + 1) / (2 * NEWTON_MAXITER + iterations)
                scale = self.atol + self.rtol * np.abs(y_new)
                error_norm = _rms(ERROR_CONST[order] * d / scale)
                if error_norm > 1:
                    st.rejected_steps += 1
                    factor = max(MIN_FACTOR, safety * error_norm ** (-1 / (order + 1)))
                    h *= factor
                    _change_differences(diffs, order, factor)
                    equal_steps, lu = 0, None
                else:
                    accepted = True
            st.steps += 1
            st.min_step, st.max_step = min(st.min_step, h), max(st.max_step, h)
            equal_steps += 1
            t_old, t, y = t, t_new, y_new
            self.t, self.y = t, y  # last accepted state, kept for a report if a later step fails
            if iterations >= NEWTON_SLOW and not jac_current:
                jac, lu = self.jacobian(t, y), None
                st.jacobian_evaluations += 1
            else:
                jac_current = False
            diffs[order + 2] = d - diffs[order + 1]
            diffs[order + 1] = d
            for i in reversed(range(order + 1)):
                diffs[i] += diffs[i + 1]
            if on_samples is not None:
                stop = int(np.searchsorted(samples, t, side="right")) if t < t_end else len(samples)
                if stop > next_sample:
                    on_samples(samples[next_sample:stop],
                               self._interpolate(samples[next_sample:stop], t, h, order, diffs), next_sample)
                    next_sample = stop
            if on_interval is not None:
                on_interval(t_old, t, lambda times: self._interpolate(times, t, h, order, diffs))
            if on_step is not None:
                on_step(t, y)
            if progress is not None:
                progress(t)
            if equal_steps < order + 1:
                continue
            error_m = _rms(ERROR_CONST[order - 1] * diffs[order] / scale) if order > 1 else math.inf
            error_p = _rms(ERROR_CONST[order + 1] * diffs[order + 2] / scale) if order < MAX_ORDER else math.inf
            with np.errstate(divide="ignore"):
                factors = np.array([error_m, error_norm, error_p]) ** (-1.0 / np.arange(order, order + 3))
            order += int(np.argmax(factors)) - 1
            st.max_order_used = max(st.max_order_used, order)
            factor = min(MAX_FACTOR, safety * float(np.max(factors)))
            h *= factor
            _change_differences(diffs, order, factor)
            equal_steps, lu = 0, None
        return t, y

    @staticmethod
    def _interpolate(times, t, h, order, diffs):
        """BDF interpolating polynomial through the last order + 1 points, at ``times``."""
        shift = t - h * np.arange(order)
        denom = h * (1 + np.arange(order))
        x = (times[None, :] - shift[:, None]) / denom[:, None]
        return (diffs[1:order + 1].T.dot(np.cumprod(x, axis=0)) + diffs[0][:, None]).T
