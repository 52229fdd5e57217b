"""The what-if sweep at scale: 1000 scenes of the model on all cores, with the table and maps.

    python benchmarks/continuum_sweep.py [--cores N] [--scenes-per-axis ...]

Grid (1000 scenes, 200 cells, t = 0..6000, outputs every 50, rtol 1e-4, default scheme and
averaging): size ratio 1.5, 1.75, 2, 2.5, 3 x f_L^T 0.1, 0.3, 0.5, 0.7, 0.9 x angle 21, 23,
25, 27, 29 deg x arrangement lnb, mixed x layer height 12, 24 d x drag c at the calibrated
set's value (continuum/closure_sets/calibrated.yaml) and at 3 (the Stokes placeholder); the
other closures are the calibrated set's. Runs continuum.sweep.run_sweep into results/benchmarks/sweep_1000/
(summary.csv, maps/, sweep.json) and prints: the wall time of the whole sweep, the sum of
the scenes' own wall times, their ratio (the parallel speed-up), and, beforehand, the cost of
one scene alone in this process (the reference case at the sweep's settings, best of three).
Writes results/benchmarks/continuum_sweep.csv. The machine may be shared: compare the ratio.
"""
from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import json
import platform
import resource
import time
from datetime import date
from pathlib import Path

import pandas as pd

from continuum import solve
from continuum.parameters import closure_set
from continuum.sweep import run_sweep

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results" / "benchmarks"
BASE = dict(size_ratio=1.5, f_large=0.5, angle_deg=25.0, layer_height=24.0, initial="lnb", t_end=6000.0,
            output_every=50.0, continuum={"cells": 200, "rtol": 1e-4})
AXES = {"size_ratio": [1.5, 1.75, 2.0, 2.5, 3.0], "f_large": [0.1, 0.3, 0.5, 0.7, 0.9],
        "angle_deg": [21.0, 23.0, 25.0, 27.0, 29.0], "initial": ["lnb", "mixed"], "layer_height": [12.0, 24.0],
        "params.c": [round(closure_set("calibrated").values["c"], 3), 3.0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cores", type=int, default=os.cpu_count())
    args = parser.parse_args()
    print(f"== sweep of 1000 scenes on {args.cores} cores ({date.today()}, {platform.node()})")
    single, load = [], os.getloadavg()[0]  # the load before the run: a busy machine shows here
    for _ in range(3):
        wall0, cpu0 = time.perf_counter(), time.process_time()
        solve(dict(BASE, name="single"), warn=lambda message: None)
        single.append((time.perf_counter() - wall0, time.process_time() - cpu0))
    wall1, cpu1 = min(single)
    print(f"  one scene alone (reference case at the sweep's settings): wall {wall1:.3f} s, cpu {cpu1:.3f} s")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    record = run_sweep({"name": "sweep1000", "base": BASE, "axes": AXES}, OUT / "sweep_1000", cores=args.cores)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    print(f"  {record['scenes']} scenes: wall {record['wall_s']:.1f} s; scenes' own wall {record['scene_wall_s_sum']:.1f} s "
          f"({record['scene_wall_s_mean']:.3f} s each); parallel ratio {record['parallel_ratio']:.2f}; "
          f"worker CPU {cpu:.1f} s ({cpu / record['scenes']:.3f} s each); statuses {record['statuses']}")
    OUT.mkdir(parents=True, exist_ok=True)
    pd.DataFrame([dict(scenes=record["scenes"], cores=record["cores"], wall_s=record["wall_s"],
                       scene_wall_s_sum=record["scene_wall_s_sum"], scene_wall_s_mean=record["scene_wall_s_mean"],
                       parallel_ratio=record["parallel_ratio"], worker_cpu_s=cpu, single_scene_wall_s=wall1,
                       single_scene_cpu_s=cpu1, date=str(date.today()), machine=platform.node(),
                       load_average_1min=load, statuses=json.dumps(record["statuses"], sort_keys=True),
                       c_values=" ".join(f"{c:g}" for c in AXES["params.c"]))]).to_csv(
        OUT / "continuum_sweep.csv", index=False, float_format="%.4g")


if __name__ == "__main__":
    main()
