"""Stability suite of the continuum solver on stiff and extreme cases.

    python benchmarks/stability.py [--reduced] [--only CASE ...]

For each case of benchmarks/stability_scenes.yaml (the reference case with changes) it
solves the scene at N cells and at 2N cells and records: completed or the failure reason,
status (steady / transient / at_rest / no_steady_state / stopped / failed), relative conservation error of the large
solid volume, min and max f_L over all steps, NaN check of every output, steps, rejected
steps, Jacobian evaluations, wall time (N), the date, machine and load average before the
run, and the N-vs-2N differences
  diff_f     max over output times of the RMS over cells of |f_N - R f_2N|, R the
             conservative restriction (mean of each pair of 2N cells = one N cell in the
             mass coordinate, exact for the initial cell averages),
  diff_ycom  max over output times of |ycom_L(N) - ycom_L(2N)|, in d,
  diff_vavg  max over output times of |v_avg(N) - v_avg(2N)| / max |v_avg(2N)|.
Writes results/benchmarks/stability.csv. --reduced (used by the tests) runs small grids
and short horizons.
"""
from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import copy
import platform
import sys
from datetime import date
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from continuum import solve  # noqa: E402

SCENES = Path(__file__).with_name("stability_scenes.yaml")
OUT = ROOT / "results" / "benchmarks" / "stability.csv"
REDUCED_CELLS = 24
REDUCED_T_END = 300.0


def load_cases(reduced: bool = False) -> list[tuple[str, str, dict]]:
    """(case, description, scene dict) for every case of the suite."""
    spec = yaml.safe_load(SCENES.read_text())
    cases = []
    for entry in spec["cases"]:
        entry = dict(entry)
        name, what = entry.pop("case"), entry.pop("what")
        scene = copy.deepcopy(spec["base"])
        numerics = entry.pop("continuum", {})
        scene.update(entry)
        scene["continuum"] = {**scene["continuum"], **numerics}
        scene["name"] = "stab-" + name.replace("/", "_div")
        if reduced:
            long_horizon = scene["t_end"] > spec["base"]["t_end"]
            scene["t_end"] = 10 * REDUCED_T_END if long_horizon else REDUCED_T_END
            scene["output_every"] = scene["t_end"] / 6
            scene["continuum"]["cells"] = REDUCED_CELLS
        cases.append((name, what, scene))
    return cases


def run_case(name: str, what: str, scene: dict) -> dict:
    messages: list[str] = []
    coarse = solve(scene, warn=messages.append)
    fine_scene = copy.deepcopy(scene)
    fine_scene["continuum"]["cells"] = 2 * scene["continuum"]["cells"]
    fine = solve(fine_scene, warn=lambda m: None)
    rec = coarse.record
    finite = all(np.all(np.isfinite(v)) for v in list(coarse.profiles.values()) + list(coarse.timeseries.values()))
    row = dict(case=name, what=what, status=rec["status"], completed=rec["completed"],
               message=rec["message"] if rec["status"] not in ("steady", "transient") else "", cells=rec["cells"],
               t_end=scene["t_end"], t_reached=rec["t_reached"], wall_s=rec["wall_s"],
               wall_s_2N=fine.record["wall_s"], status_2N=fine.record["status"],
               t_reached_2N=fine.record["t_reached"],
               message_2N=fine.record["message"] if fine.record["status"] == "failed" else "",
               steps=rec["solver"]["steps"],
               rejected=rec["solver"]["rejected_steps"], jacobians=rec["solver"]["jacobian_evaluations"],
               conservation_error=rec["conservation"]["relative_error"],
               f_min=rec["bounds"]["f_min"], f_max=rec["bounds"]["f_max"],
               # the excess over 1 in its own column: %.4g rounds f_max itself to 1
               f_max_minus_1=None if rec["bounds"]["f_max"] is None else rec["bounds"]["f_max"] - 1.0,
               finite=finite,
               warnings=len(messages))
    k = min(len(coarse.times), len(fine.times))
    f_2n = fine.profiles["f_L"][:k]
    restricted = f_2n.reshape(k, -1, 2).mean(axis=2)
    row["diff_f"] = float(np.sqrt(np.mean((coarse.profiles["f_L"][:k] - restricted) ** 2, axis=1)).max())
    ycom_n, ycom_2n = coarse.timeseries["ycom_L"][:k], fine.timeseries["ycom_L"][:k]
    row["diff_ycom"] = float(np.nanmax(np.abs(ycom_n - ycom_2n))) if np.isfinite(ycom_2n).any() else 0.0
    v_scale = np.abs(fine.timeseries["v_avg"][:k]).max()
    row["diff_vavg"] = float(np.abs(coarse.timeseries["v_avg"][:k] - fine.timeseries["v_avg"][:k]).max()
                             / v_scale) if v_scale > 0 else 0.0
    return row


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reduced", action="store_true", help="small grids, short horizons (as the tests)")
    parser.add_argument("--only", nargs="*", help="run only these cases (their rows replace those in --out)")
    parser.add_argument("--out", type=Path, default=OUT, help=f"CSV to write (default {OUT.relative_to(ROOT)})")
    args = parser.parse_args(argv)
    load = os.getloadavg()[0]  # before the run: a busy machine shows here
    rows = []
    for name, what, scene in load_cases(args.reduced):
        if args.only and name not in args.only:
            continue
        row = run_case(name, what, scene)
        rows.append(row)
        print(f"{name:10s} {row['status']:16s} wall {row['wall_s']:7.2f} s  steps {row['steps']:5d}  "
              f"cons {row['conservation_error']:.1e}  f in [{row['f_min']}, {row['f_max']}]  "
              f"dN/2N f {row['diff_f']:.1e} ycom {row['diff_ycom']:.1e} v {row['diff_vavg']:.1e}", flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    table = pd.DataFrame(rows).assign(date=str(date.today()), machine=platform.node(), load_average_1min=load)
    if args.only and args.out.exists():  # replace only the rerun cases, keep the order of the suite
        old = pd.read_csv(args.out)
        table = pd.concat([old[~old["case"].isin(table["case"])], table])
        order = [name for name, _, _ in load_cases()]
        table = table.set_index("case").loc[[c for c in order if c in set(table["case"])]].reset_index()
    table.to_csv(args.out, index=False, float_format="%.4g")


if __name__ == "__main__":
    main()
