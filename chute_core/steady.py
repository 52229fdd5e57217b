"""When a run has reached its steady state: the criterion the DEM archive, the validation table
and the model's status all use.

A run is steady when, over its final window (the last 20 % of the run, at least 100 time
units), the centre of mass of each species drifts by no more than DRIFT_TOLERANCE of the layer
height: drift_i = |slope of a least-squares line through ycom_i(t)| x window / h. 0.005 h is the
seed-to-seed DEM noise of ycom measured on the training scene (results/validation/dem_noise.csv:
0.0049 h and 0.0059 h), so a drift below it cannot be told from noise over one run.
"""
from __future__ import annotations

import numpy as np

DRIFT_TOLERANCE = 0.005  # of the layer height, over the final window
WINDOW_FRACTION = 0.2
MIN_WINDOW = 100.0  # time units
MIN_POINTS = 5


def final_window(t_end: float) -> float:
    return max(WINDOW_FRACTION * t_end, MIN_WINDOW)


def drift(t, ycom, height: float, window: float) -> float:
    """|slope| x window / height of ycom over the last `window` time units (NaN if too few points)."""
    t, ycom = np.asarray(t, dtype=float), np.asarray(ycom, dtype=float)
    keep = np.isfinite(ycom) & (t >= t.max() - window) if t.size else np.zeros(0, bool)
    if keep.sum() < MIN_POINTS:
        return float("nan")
    slope = np.polyfit(t[keep], ycom[keep], 1)[0]
    return float(abs(slope) * window / height)


def steady_state(t, ycom_L, ycom_S, height: float) -> dict:
    """{steady, drift_L, drift_S, window, t_end}: steady where both species' drifts are known and
    at most DRIFT_TOLERANCE (a monodisperse run has only the one species it holds)."""
    t = np.asarray(t, dtype=float)
    t_end = float(t.max()) if t.size else float("nan")
    window = final_window(t_end) if t.size else float("nan")
    drifts = {name: drift(t, values, height, window) for name, values in (("L", ycom_L), ("S", ycom_S))}
    known = [value for value in drifts.values() if np.isfinite(value)]
    steady = bool(known) and all(value <= DRIFT_TOLERANCE for value in known) and t_end > window
    return {"steady": steady, "drift_L": drifts["L"], "drift_S": drifts["S"], "window": window, "t_end": t_end}
