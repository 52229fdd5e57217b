"""Where a binned layer ends: the free-surface rule and the layer height, defined once.

Free surface: going up from the densest bin, the first bin whose solids fraction phi falls
below half the bulk value (the median of the bins denser than half the peak). DEM binning
drops the bins above it; the comparison measures the layer height from what is left.
"""
from __future__ import annotations

import numpy as np

SURFACE_FRACTION = 0.5  # a bin belongs to the layer while phi >= this fraction of the bulk phi


def free_surface_index(phi: np.ndarray) -> int:
    """Index of the first bin above the free surface (phi < half its bulk value)."""
    phi = np.asarray(phi, dtype=float)
    if not np.any(phi > 0):
        return 0
    bulk = float(np.median(phi[phi > SURFACE_FRACTION * phi.max()]))
    peak = int(np.argmax(phi))
    above = np.flatnonzero(phi[peak:] < SURFACE_FRACTION * bulk)
    return peak + int(above[0]) if above.size else len(phi)


def layer_height(t, y, phi) -> float:
    """Layer height of binned profiles (columns t, y, phi; bins above the surface already
    dropped or NaN): the top of the highest bin with phi data, averaged over time."""
    t, y, phi = (np.asarray(a, dtype=float) for a in (t, y, phi))
    keep = np.isfinite(phi)
    t, y = t[keep], y[keep]
    times, index = np.unique(t, return_inverse=True)
    tops = np.full(len(times), -np.inf)
    np.maximum.at(tops, index, y)
    bin_width = float(np.median(np.diff(np.unique(y)))) if len(np.unique(y)) > 1 else 0.0
    return float(tops.mean() + 0.5 * bin_width)
