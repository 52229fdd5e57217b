"""Output windows: each output is the mean of the solution over (t - 2, t], like DEM's fix ave/chunk.

    mean_k[q] = 1/(t_k - lo_k) integral_{lo_k}^{t_k} q(s) ds,   lo_k = max(0, t_k - 2)

for every output quantity q (the profiles of the state and the derived fields, and the time
series). The integrator's solution is a polynomial on each step (its BDF interpolant, degree
<= 5), so the integral is taken exactly for the state by 3-point Gauss-Legendre quadrature on
each piece of the window between step boundaries (exact to degree 5); the derived fields
(phi, tau, I, y, ...) are smooth functions of the state there and get the same 6th-order rule.
At t = 0, and for every output when averaging is off, the window is the instant t_k itself.
The old rule (the mean of 20 snapshots t - 1.9, ..., t) is a first-order Riemann sum of the
same integral; a test checks both against each other.

``WindowMeans.add(a, b, interpolant)`` takes one step (a, b]; ``means()`` returns the outputs
whose window was covered in full (a run stopped or failed mid-window drops that output).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

WINDOW = 2.0       # time units, as DEM's fix ave/chunk windows and the paper
GAUSS_NODES, GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(3)
FLUSH_NODES = 2048  # nodes buffered before the derived fields are evaluated in one batch


class WindowMeans:
    """Weighted sums of ``evaluate(times, states) -> {name: (k, ...) array}`` per output window."""

    def __init__(self, times: np.ndarray, average: bool, evaluate: Callable[[np.ndarray, np.ndarray], dict]):
        self.hi = np.asarray(times, dtype=float)
        self.lo = np.maximum(self.hi - WINDOW, 0.0) if average else self.hi.copy()
        self.evaluate = evaluate
        self.sums: dict[str, np.ndarray] = {}
        self.covered = np.zeros(len(self.hi))
        self._buffer: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        self._buffered = 0

    def start(self, t0: float, state0: np.ndarray) -> None:
        """The outputs at the initial time (their window is the instant t0)."""
        owners = np.flatnonzero(self.hi <= t0)
        if owners.size:
            self._push(np.full(owners.size, t0), np.ones(owners.size), owners,
                       np.repeat(state0[None], owners.size, axis=0))

    def add(self, a: float, b: float, interpolant: Callable[[np.ndarray], np.ndarray]) -> None:
        """One accepted step from a to b, with the solution interpolant(times) -> (k, n) on it."""
        first, last = np.searchsorted(self.hi, a, side="right"), np.searchsorted(self.lo, b, side="right")
        if last <= first:
            return
        owners = np.arange(first, last)
        lo, hi = self.lo[owners], self.hi[owners]
        instant = lo == hi
        points = owners[instant & (hi > a) & (hi <= b)]
        spans = owners[~instant]
        start, stop = np.maximum(self.lo[spans], a), np.minimum(self.hi[spans], b)
        keep = stop > start
        spans, start, stop = spans[keep], start[keep], stop[keep]
        half = 0.5 * (stop - start)
        nodes = (0.5 * (start + stop))[:, None] + half[:, None] * GAUSS_NODES
        times = np.concatenate([self.hi[points], nodes.ravel()])
        weights = np.concatenate([np.ones(points.size),
                                  (half[:, None] * GAUSS_WEIGHTS / (self.hi[spans] - self.lo[spans])[:, None]).ravel()])
        owner = np.concatenate([points, np.repeat(spans, 3)])
        order = np.argsort(owner, kind="stable")
        self._push(times[order], weights[order], owner[order], interpolant(times[order]))

    def _push(self, times, weights, owner, states):
        self._buffer.append((times, weights, owner, states))
        self._buffered += times.size
        if self._buffered >= FLUSH_NODES:
            self.flush()

    def flush(self) -> None:
        if not self._buffer:
            return
        times, weights, owner, states = (np.concatenate(parts) for parts in zip(*self._buffer))
        self._buffer, self._buffered = [], 0
        order = np.argsort(owner, kind="stable")
        times, weights, owner, states = times[order], weights[order], owner[order], states[order]
        starts = np.flatnonzero(np.r_[True, owner[1:] != owner[:-1]])
        targets = owner[starts]
        for name, value in self.evaluate(times, states).items():
            weighted = value * weights.reshape((-1,) + (1,) * (value.ndim - 1))
            if name not in self.sums:
                self.sums[name] = np.zeros((len(self.hi),) + value.shape[1:])
            self.sums[name][targets] += np.add.reduceat(weighted, starts, axis=0)
        self.covered[targets] += np.add.reduceat(weights, starts)

    def means(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(mask of the outputs whose window is complete, {name: their means})."""
        self.flush()
        done = self.covered > 1.0 - 1e-9
        return done, {name: value[done] for name, value in self.sums.items()}
