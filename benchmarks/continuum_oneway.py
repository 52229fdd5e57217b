"""Cost of the one-way coupled model (velocity prescribed from DEM) on the default scene.

    python benchmarks/continuum_oneway.py [DEM_PROFILES]   # default: results/r1.5-lnb-f0.50-small/dem/profiles.csv

The scene is workflow/scenes/default/r1.5-lnb-f0.50-small.yaml (r = 1.5 LNB, 14 d, 100 cells,
t = 0..200) with continuum.prescribed_velocity = DEM_PROFILES (run `make run` first for it).
Side by side in one run, best of three: the model's velocity in time as it is now (window
means honoured exactly, smoothed to the data's own window noise: continuum/prescribed.py)
against the former rule (window means placed at the window's end and interpolated linearly
in t), and the two-way model on the same scene. Prints solving wall and CPU time, steps,
rejected steps and the final ycom_L; writes results/benchmarks/continuum_oneway.csv.
"""
from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import sys
import time
from datetime import date
from pathlib import Path
import platform

import numpy as np
import pandas as pd
import yaml

from continuum import prescribed, solve

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "workflow" / "scenes" / "default" / "r1.5-lnb-f0.50-small.yaml"
DEFAULT_DEM = ROOT / "results" / "r1.5-lnb-f0.50-small" / "dem" / "profiles.csv"
OUT = ROOT / "results" / "benchmarks"


class LinearAtWindowEnds(prescribed.PrescribedVelocity):
    """The former rule, for comparison: each window mean at its window's end, linear in t."""

    def __init__(self, times, heights, velocities):
        super().__init__(times, heights, velocities)
        self._means = np.array([np.interp(self.grid, y, v) for y, v in zip(heights, velocities)])

    def profile(self, t):
        i = int(np.clip(np.searchsorted(self.times, t), 1, len(self.times) - 1))
        w = float(np.clip((t - self.times[i - 1]) / (self.times[i] - self.times[i - 1]), 0.0, 1.0))
        return (1 - w) * self._means[i - 1] + w * self._means[i]


def run(scene, runs=3):
    best = None
    for _ in range(runs):
        start = time.perf_counter()
        sol = solve(scene, warn=lambda message: None)
        wall = time.perf_counter() - start
        if best is None or sol.record["wall_s"] < best[1].record["wall_s"]:
            best = (wall, sol)
    return best[1]


def main():
    dem = Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_DEM
    if not dem.is_file():
        sys.exit(f"{dem}: no DEM profiles; run `make run` (the default pipeline) first")
    base = yaml.safe_load(SCENE.read_text())
    base.pop("dem", None)
    one_way = dict(base, continuum=dict(base.get("continuum") or {}, prescribed_velocity=str(dem)))
    print(f"== one-way model, {SCENE.relative_to(ROOT)} with DEM velocity from {dem} "
          f"({date.today()}, {platform.node()})")
    rows, load = [], os.getloadavg()[0]  # the load before the run: a busy machine shows here
    original = prescribed.PrescribedVelocity
    for label, cls, scene in (("one-way, v(t) now (exact window means, noise-level smoothing)", original, one_way),
                              ("one-way, former rule (linear in t at window ends)", LinearAtWindowEnds, one_way),
                              ("two-way (momentum solved)", original, base)):
        from continuum import solver
        solver.PrescribedVelocity = cls
        try:
            sol = run(scene)
        finally:
            solver.PrescribedVelocity = original
        r = sol.record
        rows.append(dict(what=label, wall_s=r["wall_s"], cpu_s=r["cpu_s"], steps=r["solver"]["steps"],
                         rejected=r["solver"]["rejected_steps"], ycom_L_end=float(sol.timeseries["ycom_L"][-1]),
                         date=str(date.today()), machine=platform.node(), load_average_1min=load))
        print(f"  {label:64s} solve wall {r['wall_s']:6.2f} s  cpu {r['cpu_s']:6.2f} s  steps {r['solver']['steps']:5d}  "
              f"rejected {r['solver']['rejected_steps']:4d}  ycom_L(end) {rows[-1]['ycom_L_end']:.4f}")
        if "prescribed_smoothing" in r and cls is original:
            print(f"    smoothing: {r['prescribed_smoothing']}")
    OUT.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(rows).to_csv(OUT / "continuum_oneway.csv", index=False, float_format="%.4g")


if __name__ == "__main__":
    main()
