"""Prescribed velocity field v_x(t, y) for the one-way coupled mode (no momentum equation).

Read from a profiles.csv (columns t, y, v_x; e.g. DEM output, or a continuum run), linearly
interpolated in y at each stored time and linearly in t between stored times; held flat
beyond the first and last time and beyond the lowest and highest y.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from chute_core.scene import Scene, SceneError


class PrescribedVelocity:
    def __init__(self, times: np.ndarray, heights: list[np.ndarray], velocities: list[np.ndarray]):
        self.times, self.heights, self.velocities = times, heights, velocities

    @classmethod
    def from_csv(cls, path, scene: Scene) -> "PrescribedVelocity":
        path = Path(str(path))
        if not path.is_absolute() and scene.source is not None and not path.exists():
            path = scene.source.parent / path
        field = "continuum.prescribed_velocity"
        if not path.is_file():
            raise SceneError(f"scene '{scene.name}': field '{field}' = {str(path)!r}: no such file")
        table = pd.read_csv(path)
        if not {"t", "y", "v_x"} <= set(table.columns):
            raise SceneError(f"scene '{scene.name}': field '{field}' = {str(path)!r} needs columns t, y, v_x")
        table = table.dropna(subset=["t", "y", "v_x"]).sort_values(["t", "y"])
        if table.empty:
            raise SceneError(f"scene '{scene.name}': field '{field}' = {str(path)!r} has no rows")
        groups = [(t, g) for t, g in table.groupby("t", sort=True)]
        return cls(np.array([t for t, _ in groups]), [g["y"].to_numpy() for _, g in groups],
                   [g["v_x"].to_numpy() for _, g in groups])

    def __call__(self, t: float, y: np.ndarray) -> np.ndarray:
        i = int(np.searchsorted(self.times, t))
        if i == 0 or i == len(self.times):
            j = min(i, len(self.times) - 1)
            return np.interp(y, self.heights[j], self.velocities[j])
        t0, t1 = self.times[i - 1], self.times[i]
        w = (t - t0) / (t1 - t0)
        return ((1 - w) * np.interp(y, self.heights[i - 1], self.velocities[i - 1])
                + w * np.interp(y, self.heights[i], self.velocities[i]))
