"""When a run has reached its steady state: the criterion the DEM archive, the validation table
and the model's status all use.

Two consecutive final windows, each WINDOW_FRACTION of the run (at least MIN_WINDOW time units):
a run is steady when, for each species, the mean ycom over the last window differs from the mean
over the window before it by no more than DRIFT_TOLERANCE of the layer height,

    drift_i = |<ycom_i>_(t_end - W, t_end] - <ycom_i>_(t_end - 2W, t_end - W]| / h <= 0.005.

0.005 h is the seed-to-seed DEM noise of ycom measured on the training scene
(results/validation/dem_noise.csv: 0.0049 h and 0.0059 h). Window means, not a fitted slope:
a thin DEM layer's ycom wanders by about that much over hundreds of time units without a trend,
and a slope fitted over one window reads such a wander as drift.
"""
from __future__ import annotations

import numpy as np

DRIFT_TOLERANCE = 0.005  # of the layer height, between the last two windows
WINDOW_FRACTION = 0.1
MIN_WINDOW = 100.0  # time units
MIN_POINTS = 3  # per window


def final_window(t_end: float) -> float:
    return max(WINDOW_FRACTION * t_end, MIN_WINDOW)


def drift(t, ycom, height: float, window: float) -> float:
    """|mean over the last window - mean over the one before| / height (NaN if too few points)."""
    t, ycom = np.asarray(t, dtype=float), np.asarray(ycom, dtype=float)
    if not t.size:
        return float("nan")
    end = t.max()
    last = np.isfinite(ycom) & (t > end - window)
    before = np.isfinite(ycom) & (t > end - 2.0 * window) & (t <= end - window)
    if last.sum() < MIN_POINTS or before.sum() < MIN_POINTS:
        return float("nan")
    return float(abs(ycom[last].mean() - ycom[before].mean()) / height)


def steady_state(t, ycom_L, ycom_S, height: float) -> dict:
    """{steady, drift_L, drift_S, window, t_end}: steady where the drifts of the species present
    are known and at most DRIFT_TOLERANCE (a monodisperse run has only the one it holds), and the
    run is longer than its two final windows."""
    t = np.asarray(t, dtype=float)
    t_end = float(t.max()) if t.size else float("nan")
    window = final_window(t_end) if t.size else float("nan")
    drifts = {name: drift(t, values, height, window) for name, values in (("L", ycom_L), ("S", ycom_S))}
    known = [value for value in drifts.values() if np.isfinite(value)]
    steady = bool(known) and all(value <= DRIFT_TOLERANCE for value in known) and t_end - t.min() >= 2 * window
    return {"steady": steady, "drift_L": drifts["L"], "drift_S": drifts["S"], "window": window, "t_end": t_end}


def settling_time(t, ycom_L, ycom_S, height: float, tolerance: float = DRIFT_TOLERANCE) -> float:
    """The first output time after which each species' ycom stays within `tolerance` x height of
    its final value: when a run that is steady at its end got there. NaN for an empty run; a
    species absent (all NaN) is left out."""
    t = np.asarray(t, dtype=float)
    if not t.size:
        return float("nan")
    settled = t[0]
    for values in (ycom_L, ycom_S):
        values = np.asarray(values, dtype=float)
        if not np.isfinite(values).any():
            continue
        away = np.flatnonzero(~(np.abs(values - values[-1]) <= tolerance * height))
        if away.size:
            settled = max(settled, t[min(away[-1] + 1, t.size - 1)])
    return float(settled)
