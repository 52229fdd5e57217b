"""Speed and accuracy of the continuum model: the user's path, a plain solve_ivp baseline,
and error against run time for both segregation schemes.

    python benchmarks/continuum_speed.py [--quick] [--only path|error] [--replot]

1. The user's path, side by side in one run: ``python -m continuum SCENE --out DIR`` as a
   process (Python start-up, imports, solving with the default averaging, all three files
   written) on the reference case (workflow/scenes/default/r1.5-lnb-f0.50-model.yaml: r = 1.5,
   f_L^T = 0.5, LNB, 25 deg, 24 d, 200 cells, t = 0..6000; outputs every 2, as in the issue,
   600 200 profile rows), best of three, wall and CPU seconds of the process; beside it
   ``python -c pass`` and ``python -c "import continuum"`` (start-up and import), and a plain
   scipy.integrate.solve_ivp(method="BDF") with its dense finite-difference Jacobian on the
   same semi-discretisation (default scheme), in-process, no averaging and no files (so the
   ratio understates what a plain solver costs a user), and our banded BDF on the same terms:
   solver against solver, best of three each, wall and CPU over the solve alone. Writes
   results/benchmarks/continuum_speed_baseline.csv.
2. Error against run time: cells 25 ... 1600 at rtol 1e-4 and 1e-6, for the schemes muscl
   (second order, the default) and upwind (first order), against a converged reference
   (3200 cells, muscl, rtol 1e-8). Norms, over the output times t = 0, 100, ..., 6000:
     err_f  max_t RMS over the normalised mass coordinate m/M of |f_L - f_L,ref|
            (cell-centre values interpolated linearly onto the reference centres),
     err_v  the same for v_x, divided by max |v_x,ref|,
     err_ycom  max_t |ycom_L - ycom_L,ref| in d.
   Writes results/benchmarks/continuum_error_vs_runtime.csv and .png.
Single-threaded BLAS is forced (one core), and timings are wall-clock (and CPU) on whatever
machine runs this: compare ratios from one run, not numbers across machines.
"""
from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import platform
import resource
import subprocess
import sys
import tempfile
import time
from datetime import date
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import yaml  # noqa: E402

from continuum.integrator import BandedBDF  # noqa: E402
from continuum.parameters import parameters_for  # noqa: E402
from chute_core.scene import load_scene  # noqa: E402
from continuum.solver import build_model, numerics_for, output_times  # noqa: E402

OUT = ROOT / "results" / "benchmarks"
SCENE_FILE = ROOT / "workflow" / "scenes" / "default" / "r1.5-lnb-f0.50-model.yaml"
REFERENCE_CASE = dict(yaml.safe_load(SCENE_FILE.read_text()), output_every=2.0)
REFERENCE_CASE.pop("continuum", None)
ATOL = 1e-7
ERROR_EVERY = 100.0  # output times at which errors are measured


def make_model(cells: int, scheme: str = "muscl"):
    scene = load_scene(dict(REFERENCE_CASE, continuum={"cells": cells, "average": False, "scheme": scheme}))
    params = parameters_for(scene)
    numerics, options = numerics_for(scene)
    model, state0 = build_model(scene, params, numerics, options)
    return scene, model, state0


def kept_times(scene):
    times = output_times(scene)
    keep = np.isclose(np.mod(times, ERROR_EVERY), 0.0)
    return times, keep


def run_ours(cells: int, rtol: float, scheme: str = "muscl"):
    """(wall s, kept states (k, n), statistics, model, CPU s of the solve) for our solver on the reference case."""
    scene, model, state0 = make_model(cells, scheme)
    times, keep = kept_times(scene)
    kept_index = np.cumsum(keep) - 1
    states = np.zeros((keep.sum(), model.size))

    def collect(ts, ys, first):
        sel = keep[first:first + len(ts)]
        states[kept_index[first:first + len(ts)][sel]] = ys[sel]
    integrator = BandedBDF(model.rhs, model.jacobian, model.bandwidth, rtol, ATOL, first_step=1e-3)
    start, cpu = time.perf_counter(), time.process_time()
    integrator.run(0.0, state0, scene.t_end, times, collect)
    return time.perf_counter() - start, states, integrator.stats, model, time.process_time() - cpu


def run_scipy(cells: int, rtol: float):
    """solve_ivp BDF with its own dense finite-difference Jacobian, the plain way."""
    scene, model, state0 = make_model(cells)
    times, keep = kept_times(scene)
    start, cpu = time.perf_counter(), time.process_time()
    sol = solve_ivp(model.rhs, (0.0, scene.t_end), state0, method="BDF", t_eval=times, rtol=rtol, atol=ATOL)
    return time.perf_counter() - start, sol.y.T[keep], sol, model, time.process_time() - cpu


def best_of(runs: int, fn):
    """The result of the fastest of `runs` calls; each result starts with its wall s."""
    return min((fn() for _ in range(runs)), key=lambda result: result[0])


def process_time(argv: list[str], runs: int = 3) -> tuple[float, float]:
    """(best wall s, CPU s of that run: user + system of the child) of a command."""
    best = (float("inf"), float("inf"))
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(argv, check=True, cwd=ROOT, capture_output=True)
        wall = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        best = min(best, (wall, cpu))
    return best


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


USER_PATH = "python -m continuum (process, files written)"
OUR_SOLVE = "our banded BDF (solve only, in-process)"
SCIPY_SOLVE = "solve_ivp BDF, dense FD Jacobian (solve only, in-process)"


def baseline_table():
    load = os.getloadavg()[0]  # before the run: a busy machine shows here
    print(f"== the user's path: python -m continuum on {SCENE_FILE.relative_to(ROOT)} with output_every 2 "
          f"({date.today()}, {platform.node()}, {platform.processor() or platform.machine()})")
    rows = []
    with tempfile.TemporaryDirectory() as work:
        scene = Path(work) / "scene.yaml"
        raw = yaml.safe_load(SCENE_FILE.read_text())
        scene.write_text(yaml.safe_dump(dict(raw, output_every=2.0)))
        for label, argv in (("python start-up (python -c pass)", [sys.executable, "-c", "pass"]),
                            ("import continuum", [sys.executable, "-c", "import continuum"]),
                            (USER_PATH,
                             [sys.executable, "-m", "continuum", str(scene), "--out", str(Path(work) / "out"), "--quiet"])):
            wall, cpu = process_time(argv)
            rows.append(dict(what=label, wall_s=wall, cpu_s=cpu))
            print(f"  {label:46s} wall {wall:7.3f} s   cpu {cpu:7.3f} s")
        size = (Path(work) / "out" / "profiles.csv").stat().st_size
        lines = sum(1 for _ in open(Path(work) / "out" / "profiles.csv")) - 1
        print(f"  profiles.csv: {lines} rows, {size / 1e6:.1f} MB")
    # the two solvers alike: same semi-discretisation, rtol, output times, best of three, wall and
    # CPU over the solve alone; no averaging, no files
    for label, solve in ((OUR_SOLVE, lambda: run_ours(200, 1e-6)), (SCIPY_SOLVE, lambda: run_scipy(200, 1e-6))):
        result = best_of(3, solve)
        wall, cpu = result[0], result[4]
        evaluations = result[2].rhs_evaluations if label == OUR_SOLVE else result[2].nfev
        rows.append(dict(what=label, wall_s=wall, cpu_s=cpu, rhs_evaluations=evaluations))
        print(f"  {label:46s} wall {wall:7.3f} s   cpu {cpu:7.3f} s   rhs evals {evaluations}")
    table = pd.DataFrame(rows)
    user, ours, scipy_row = (table.set_index("what").loc[name] for name in (USER_PATH, OUR_SOLVE, SCIPY_SOLVE))
    print(f"  ratio solve_ivp dense / our whole process: wall {scipy_row['wall_s'] / user['wall_s']:.1f}x, "
          f"cpu {scipy_row['cpu_s'] / user['cpu_s']:.1f}x; solver to solver: wall "
          f"{scipy_row['wall_s'] / ours['wall_s']:.1f}x")
    table["ratio_to_user_path_wall"] = table["wall_s"] / user["wall_s"]
    table["ratio_to_user_path_cpu"] = table["cpu_s"] / user["cpu_s"]
    table["date"], table["machine"], table["load_average_1min"] = str(date.today()), platform.node(), load
    table["cpu_model"] = platform.processor() or platform.machine()
    table.to_csv(OUT / "continuum_speed_baseline.csv", index=False, float_format="%.4g")
    return table


def error_vs_runtime(cells_list, rtols, reference_cells, reference_rtol):
    print(f"== error against run time (reference: {reference_cells} cells, muscl, rtol {reference_rtol:g})")
    _, ref_states, _, ref_model, _ = run_ours(reference_cells, reference_rtol)
    rows = []
    for scheme in ("muscl", "upwind"):
        for cells in cells_list:
            for rtol in rtols:
                wall, states, stats, model, _ = run_ours(cells, rtol, scheme)
                err_f, err_v, err_y = errors(model, states, ref_model, ref_states)
                rows.append(dict(scheme=scheme, cells=cells, rtol=rtol, reference_cells=reference_cells,
                                 wall_s=wall, steps=stats.steps,
                                 rhs_evaluations=stats.rhs_evaluations,
                                 jacobian_evaluations=stats.jacobian_evaluations,
                                 err_f=err_f, err_v=err_v, err_ycom=err_y))
                print(f"  {scheme:6s} cells {cells:5d} rtol {rtol:7.0e}  wall {wall:7.3f} s  steps {stats.steps:5d}  "
                      f"err_f {err_f:.2e}  err_v {err_v:.2e}  err_ycom {err_y:.2e}", flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(OUT / "continuum_error_vs_runtime.csv", index=False, float_format="%.4g")
    return table


def figure(table):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for ax, column, label in ((axes[0], "err_f", "error in $f_L$ (RMS, max over t)"),
                              (axes[1], "err_ycom", r"error in $y_{com,L}$ (d, max over t)")):
        for (scheme, rtol), group in table.groupby(["scheme", "rtol"]):
            style = "o-" if scheme == "muscl" else "s--"
            ax.loglog(group["wall_s"], group[column], style, label=f"{scheme}, rtol {rtol:g}")
            for _, row in group.iterrows():
                ax.annotate(str(int(row["cells"])), (row["wall_s"], row[column]), fontsize=6,
                            textcoords="offset points", xytext=(3, 3))
        ax.set_xlabel("wall time of the solve (s)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[1].axhline(0.005, color="grey", lw=0.8, ls=":")
    axes[0].legend(fontsize=8, title="scheme (points: cells)", title_fontsize=8)
    reference = int(table["reference_cells"].iloc[0]) if "reference_cells" in table else 3200
    fig.suptitle("Continuum model, reference case (r = 1.5, LNB, 25 deg, 24 d, t = 6000): "
                 f"error against a {reference}-cell reference", fontsize=10)
    fig.savefig(OUT / "continuum_error_vs_runtime.png", dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="cells 25..200 and an 800-cell reference")
    parser.add_argument("--only", choices=("path", "error"), help="only the user's path, or only the error study")
    parser.add_argument("--replot", action="store_true", help="only redraw the figure from the CSV")
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if args.replot:
        figure(pd.read_csv(OUT / "continuum_error_vs_runtime.csv"))
        return
    if args.only != "error":
        baseline_table()
    if args.only == "path":
        return
    if args.quick:
        table = error_vs_runtime([25, 50, 100, 200], [1e-4, 1e-6], 800, 1e-8)
    else:
        table = error_vs_runtime([25, 50, 100, 200, 400, 800, 1600], [1e-4, 1e-6], 3200, 1e-8)
    figure(table)


if __name__ == "__main__":
    main()
