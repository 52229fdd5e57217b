"""Calibrate the closure constants the paper does not state, on training scenes only.

The drag coefficient c (and, where asked, the constant k of v_seg ~ (1 - f_L)(1 + k f_L) / c)
is fitted by minimising, over the training scenes, the squared error of both species' ycom change since the
first DEM window (RMS over the DEM output times, as a fraction of the DEM layer height;
`ycom_change_error`), with the model run exactly as in the pipeline (DEM initial profile and
amount of material). The report's metric is the absolute ycom error, which also holds the
start geometry. The
stress anisotropy a and the diffusivity constant b, where the rheology fit measured them,
are frozen at their DEM-measured values first (config calibration.measured_a, measured_b). Search: Nelder-Mead in (ln c[, k]) from the defaults. c and k are nearly degenerate
on LNB training scenes (both scale the segregation speed: a fit of both to data made with
c = 5, k = 0.5 lands near c = 4.1, k = 0 with the same ycom), so the default fits c alone. The frozen values go to
calibration.yaml, which every scene's continuum run then uses (unless the scene sets them);
held-back scenes never enter the fit.
"""
import logging
import math
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from scipy.optimize import minimize

from chute_workflow.comparison import layer_height, series_on_dem_times
from chute_workflow.model_scene import prepare
from continuum import run_scene


def measured_closures(rheology_csv, names):
    """The closure constants `names` (a, b) as our DEM measured them (rheology_fit.csv), to be
    frozen in the calibration; one the DEM did not measure (NaN) keeps its default, logged."""
    if not rheology_csv or not names:
        return {}
    fit = pd.read_csv(rheology_csv).set_index("parameter")["fitted"]
    measured = {name: float(fit[name]) for name in names if math.isfinite(fit.get(name, math.nan))}
    for name in sorted(set(names) - set(measured)):
        logging.warning("%s not measured by the rheology fit: it keeps its default", name)
    return measured


def ycom_objective(params, cases, workdir):
    total = 0.0
    for case in cases:
        raw = dict(case["raw"], params={**case["raw"].get("params", {}), **params})
        scene_path = Path(workdir) / case["name"] / "scene.yaml"
        scene_path.write_text(yaml.safe_dump(raw, sort_keys=False))
        out = scene_path.parent / "run"
        record = run_scene(scene_path, out, warn=logging.warning)
        if record["status"] == "failed":
            return math.inf
        total += ycom_change_error(pd.read_csv(out / "timeseries.csv"), case["dem_series"],
                                   layer_height(case["dem_profiles"]))
    return total


def ycom_change_error(model_series, dem_series, height):
    """Sum over species of the mean squared error of the ycom *change* since the first DEM
    window, over h^2. c sets the segregation rate; the geometry at the start (base offset,
    the fitted initial profile) is not c's to fix, and a constant ycom offset of a few
    hundredths of a diameter biased c by 15 % in a test when absolute ycom was fitted."""
    total = 0.0
    for species in ("ycom_L", "ycom_S"):
        m, d = series_on_dem_times(model_series, dem_series, species)
        total += float(np.mean(((m - m[0]) - (d - d[0])) ** 2)) / height**2
    return total


def to_params(x, names):
    """Search vector -> parameters: c is searched in ln c (positive, scale-free), k as is."""
    return {name: float(math.exp(v)) if name == "c" else float(v) for name, v in zip(names, x)}


START = {"c": math.log(3.0), "k": 0.0}


def main(training, fixed, out_yaml, out_trace, names=("c",), max_evaluations=60):
    trace = []
    with tempfile.TemporaryDirectory() as workdir:
        cases = []
        for case in training:
            folder = Path(workdir) / case["name"]
            folder.mkdir()
            raw, _ = prepare(case["scene"], folder / "initial_fit.csv", case["dem_profiles"], case["dem_run"],
                             fixed)
            cases.append(dict(name=case["name"], raw=raw, dem_profiles=pd.read_csv(case["dem_profiles"]),
                              dem_series=pd.read_csv(case["dem_timeseries"])))

        def objective(x):
            params = to_params(x, names)
            if params.get("k", 0.0) <= -0.95:
                return math.inf
            value = ycom_objective(params, cases, workdir)
            trace.append(dict(params, objective=value))
            logging.info("%s: objective %.4g", params, value)
            return value

        result = minimize(objective, np.array([START[n] for n in names]), method="Nelder-Mead",
                          options={"maxfev": max_evaluations, "xatol": 1e-3, "fatol": 1e-8})
    best = to_params(result.x, names)
    rms = math.sqrt(result.fun / (2 * len(training)))
    Path(out_yaml).write_text(yaml.safe_dump({
        "params": {**fixed, **best},
        "training": [case["name"] for case in training],
        "fitted": list(names), "frozen_from_measurement": sorted(fixed),
        "objective": "sum over training scenes and species of the mean squared ycom change error / h^2",
        "ycom_change_rms_error": rms, "evaluations": int(result.nfev), "converged": bool(result.success),
    }, sort_keys=False))
    pd.DataFrame(trace).to_csv(out_trace, index=False, float_format="%.6g")


if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    names = snakemake.params.training
    inputs = snakemake.input
    training = [dict(name=name, scene=inputs.scenes[i], dem_profiles=inputs.dem_profiles[i],
                     dem_timeseries=inputs.dem_timeseries[i], dem_run=inputs.dem_runs[i])
                for i, name in enumerate(names)]
    main(training, measured_closures(inputs.get("rheology"), snakemake.params.measured), snakemake.output.calibration, snakemake.output.trace,
         snakemake.params.fit, snakemake.params.max_evaluations)
