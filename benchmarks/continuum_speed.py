"""Speed and accuracy of the continuum solver against scipy's BDF, and error against run time.

    python benchmarks/continuum_speed.py [--quick]

1. Side by side on the reference case (r = 1.5, f_L^T = 0.5, LNB, 25 deg, 24 d, 200 cells,
   t = 0..6000, outputs every 2, no snapshot averaging) and the same semi-discretisation
   (continuum.model): our banded BDF against scipy.integrate.solve_ivp(method="BDF") with
   (a) the banded sparsity pattern (jac_sparsity) and (b) plain, dense finite-difference
   Jacobian; all at rtol 1e-6, atol 1e-7, timed as the best of three. Error: against our
   solver at rtol 1e-10 on the same grid. Prints the ratios; writes
   results/benchmarks/continuum_speed_baseline.csv.
2. Error against run time: cells 25 ... 1600 and rtol 1e-3 ... 1e-7 against a converged
   reference (3200 cells, rtol 1e-9). Norms, over the output times t = 0, 100, ..., 6000:
     err_f  max_t RMS over the normalised mass coordinate m/M of |f_L - f_L,ref|
            (cell-centre values interpolated linearly onto the reference centres),
     err_v  the same for v_x, divided by max |v_x,ref|,
     err_ycom  max_t |ycom_L - ycom_L,ref| in d.
   Writes results/benchmarks/continuum_error_vs_runtime.csv and .png.
Single-threaded BLAS is forced (one core), and timings are wall-clock on whatever machine
runs this: compare ratios from one run, not numbers across machines.
"""
from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.sparse as sp
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from continuum.integrator import BandedBDF  # noqa: E402
from continuum.parameters import parameters_for  # noqa: E402
from chute_core.scene import load_scene  # noqa: E402
from continuum.solver import build_model, numerics_for, output_times  # noqa: E402

OUT = ROOT / "results" / "benchmarks"
REFERENCE_CASE = dict(name="reference-r1.5-lnb-f0.50", size_ratio=1.5, f_large=0.5, angle_deg=25.0,
                      layer_height=24.0, initial="lnb", t_end=6000.0, output_every=2.0)
ATOL = 1e-7
ERROR_EVERY = 100.0  # output times at which errors are measured


def make_model(cells: int):
    scene = load_scene(dict(REFERENCE_CASE, continuum={"cells": cells, "average": False}))
    params = parameters_for(scene)
    numerics, options = numerics_for(scene)
    model, state0 = build_model(scene, params, numerics, options)
    return scene, model, state0


def kept_times(scene):
    times = output_times(scene)
    keep = np.isclose(np.mod(times, ERROR_EVERY), 0.0)
    return times, keep


def run_ours(cells: int, rtol: float):
    """(wall s, kept states (k, n), statistics) for our solver on the reference case."""
    scene, model, state0 = make_model(cells)
    times, keep = kept_times(scene)
    kept_index = np.cumsum(keep) - 1
    states = np.zeros((keep.sum(), model.size))

    def collect(ts, ys, first):
        sel = keep[first:first + len(ts)]
        states[kept_index[first:first + len(ts)][sel]] = ys[sel]
    integrator = BandedBDF(model.rhs, model.jacobian, model.bandwidth, rtol, ATOL, first_step=1e-3)
    start = time.perf_counter()
    integrator.run(0.0, state0, scene.t_end, times, collect)
    return time.perf_counter() - start, states, integrator.stats, model


def run_scipy(cells: int, rtol: float, banded: bool):
    scene, model, state0 = make_model(cells)
    times, keep = kept_times(scene)
    sparsity = None
    if banded:
        bw, n = model.bandwidth, model.size
        sparsity = sp.diags([np.ones(n - abs(k)) for k in range(-bw, bw + 1)], list(range(-bw, bw + 1)))
    start = time.perf_counter()
    sol = solve_ivp(model.rhs, (0.0, scene.t_end), state0, method="BDF", t_eval=times, rtol=rtol,
                    atol=ATOL, jac_sparsity=sparsity)
    return time.perf_counter() - start, sol.y.T[keep], sol, model


def best_of(runs: int, fn):
    results = [fn() for _ in range(runs)]
    return min(r[0] for r in results), results[0]


def errors(model, states, ref_model, ref_states):
    """(err_f, err_v, err_ycom) of states against the reference, norms of the module docstring."""
    n, n_ref = model.grid.cells, ref_model.grid.cells
    zeta, zeta_ref = (np.arange(n) + 0.5) / n, (np.arange(n_ref) + 0.5) / n_ref
    parts, ref_parts = model.split(states), ref_model.split(ref_states)
    err_f = err_v = err_y = 0.0
    v_scale = np.abs(ref_parts["v"]).max()
    for k in range(len(states)):
        f = np.interp(zeta_ref, zeta, parts["f"][k])
        v = np.interp(zeta_ref, zeta, parts["v"][k])
        err_f = max(err_f, float(np.sqrt(np.mean((f - ref_parts["f"][k]) ** 2))))
        err_v = max(err_v, float(np.sqrt(np.mean((v - ref_parts["v"][k]) ** 2))) / v_scale)
        err_y = max(err_y, abs(ycom_large(model, parts["v"][k], parts["f"][k])
                               - ycom_large(ref_model, ref_parts["v"][k], ref_parts["f"][k])))
    return err_f, err_v, err_y


def ycom_large(model, v, f):
    y = model.grid.heights(model.centre_state(v, f).phi)[1]
    return float(np.sum(y * f) / np.sum(f))


def baseline_table():
    print("== reference case, 200 cells, rtol 1e-6: ours vs scipy solve_ivp BDF (same discretisation)")
    _, ref_states, _, ref_model = run_ours(200, 1e-10)
    rows = []
    for label, fn in (("ours: banded BDF", lambda: run_ours(200, 1e-6)),
                      ("scipy BDF, banded jac_sparsity", lambda: run_scipy(200, 1e-6, True)),
                      ("scipy BDF, dense FD Jacobian", lambda: run_scipy(200, 1e-6, False))):
        wall, (_, states, stats, model) = best_of(3 if "dense" not in label else 1, fn)
        err_f, err_v, _ = errors(model, states, ref_model, ref_states)
        steps = stats.steps if hasattr(stats, "steps") else len(stats.t)
        nfev = stats.rhs_evaluations if hasattr(stats, "rhs_evaluations") else stats.nfev
        rows.append(dict(solver=label, cells=200, rtol=1e-6, wall_s=wall, rhs_evaluations=nfev,
                         err_f=err_f, err_v=err_v))
        print(f"  {label:34s} wall {wall:7.3f} s   rhs evals {nfev:6d}   err_f {err_f:.2e}   err_v {err_v:.2e}")
    table = pd.DataFrame(rows)
    table["speedup_vs_this"] = table["wall_s"] / table["wall_s"].iloc[0]
    for _, row in table.iloc[1:].iterrows():
        print(f"  ratio {row['solver']} / ours = {row['speedup_vs_this']:.2f}")
    table.to_csv(OUT / "continuum_speed_baseline.csv", index=False, float_format="%.4g")
    return table


def error_vs_runtime(cells_list, rtols, reference_cells, reference_rtol):
    print(f"== error against run time (reference: {reference_cells} cells, rtol {reference_rtol:g})")
    _, ref_states, _, ref_model = run_ours(reference_cells, reference_rtol)
    rows = []
    for cells in cells_list:
        for rtol in rtols:
            wall, states, stats, model = run_ours(cells, rtol)
            err_f, err_v, err_y = errors(model, states, ref_model, ref_states)
            rows.append(dict(cells=cells, rtol=rtol, wall_s=wall, steps=stats.steps,
                             rhs_evaluations=stats.rhs_evaluations, jacobian_evaluations=stats.jacobian_evaluations,
                             err_f=err_f, err_v=err_v, err_ycom=err_y))
            print(f"  cells {cells:5d} rtol {rtol:7.0e}  wall {wall:7.3f} s  steps {stats.steps:5d}  "
                  f"err_f {err_f:.2e}  err_v {err_v:.2e}  err_ycom {err_y:.2e}")
    table = pd.DataFrame(rows)
    table.to_csv(OUT / "continuum_error_vs_runtime.csv", index=False, float_format="%.4g")
    return table


def figure(table):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for ax, column, label in ((axes[0], "err_f", "error in $f_L$ (RMS, max over t)"),
                              (axes[1], "err_ycom", r"error in $y_{com,L}$ (d, max over t)")):
        for cells, group in table.groupby("cells"):
            ax.loglog(group["wall_s"], group[column], "o-", label=f"{cells} cells")
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8, title="one point per rtol, 1e-3 ... 1e-7", title_fontsize=8)
    fig.suptitle("Continuum solver, reference case (r = 1.5, LNB, 25 deg, 24 d, t = 6000): "
                 "error against a 3200-cell reference")
    fig.savefig(OUT / "continuum_error_vs_runtime.png", dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="cells 25..200 and a 800-cell reference")
    parser.add_argument("--replot", action="store_true", help="only redraw the figure from the CSV")
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if args.replot:
        figure(pd.read_csv(OUT / "continuum_error_vs_runtime.csv"))
        return
    baseline_table()
    if args.quick:
        table = error_vs_runtime([25, 50, 100, 200], [1e-3, 1e-5, 1e-7], 800, 1e-9)
    else:
        table = error_vs_runtime([25, 50, 100, 200, 400, 800, 1600], [1e-3, 1e-4, 1e-5, 1e-6, 1e-7], 3200, 1e-9)
    figure(table)


if __name__ == "__main__":
    main()
