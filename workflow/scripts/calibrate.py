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

Closure sets (continuum/parameters.py): the fit starts from the `paper` set, named in every
training run and in calibration.yaml (`closures: paper`), never from the packaged calibrated
set, so an earlier calibration cannot leak into what this one fits or freezes. calibration.yaml
records its provenance: the training DEM runs (run record, seed, box, spheres, SHA-256 of the
DEM files read), the rheology layers and table the frozen values came from, the date and the
commit. Where asked (`package`), the same mapping is also written as the packaged closure set
`calibrated` (continuum/closure_sets/calibrated.yaml), the default of every model run.
"""
import datetime
import hashlib
import json
import logging
import math
import os
import subprocess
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


def measurement_provenance(rheology_csv, measured, layers):
    """Where each frozen value came from: the rheology table, its layers, and per value its
    standard error, the layer angles and the number of bins (rheology_fit.csv)."""
    if not measured:
        return {}
    table = pd.read_csv(rheology_csv).set_index("parameter")
    return {"table": str(rheology_csv), "table_sha256": sha256(rheology_csv), "layers": list(layers),
            **{name: {"std_error": float(table.loc[name, "std_error"]), "n_points": int(table.loc[name, "n_points"]),
                      "angles_deg": str(table.loc[name, "angles_deg"])} for name in sorted(measured)}}


def sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def dem_provenance(case) -> dict:
    """Which DEM run a training scene's fit read: its run record, settings and file digests."""
    run = json.loads(Path(case["dem_run"]).read_text())
    return {"run": str(case["dem_run"]), "seed": run.get("seed"), "box": run.get("box"),
            "spheres": (run["n_large"] + run["n_small"]) if "n_large" in run else None,
            "t_end": run.get("t_end"), "lammps_version": run.get("lammps_version"),
            "profiles_sha256": sha256(case["dem_profiles"]), "timeseries_sha256": sha256(case["dem_timeseries"])}


def code_commit(repo=Path(__file__).resolve().parents[2]) -> str:
    """The commit the calibration ran at, '-dirty' where the code differs from it."""
    def git(*args):
        return subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, check=True).stdout.strip()
    try:
        dirty = git("status", "--porcelain", "--untracked-files=no", "--", "continuum", "chute_core", "workflow")
        return git("rev-parse", "HEAD") + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (no git checkout)"


def write_atomically(path, text: str) -> None:
    """Nothing half-written under the final name: a temporary file, then a rename."""
    tmp = Path(path).with_name(f".{Path(path).name}.tmp{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def closure_set_text(calibration_text: str, source: str) -> str:
    """The packaged closure set `calibrated` made from a calibration file: the same mapping,
    with the file it was copied from."""
    data = yaml.safe_load(calibration_text)
    return (f"# The closure set 'calibrated' (continuum/parameters.py), the default of every model run.\n"
            f"# Written by workflow/scripts/calibrate.py from {source};\n"
            f"# do not edit: the validation campaign (workflow/config/validation.yaml) rewrites both.\n"
            + yaml.safe_dump({"calibration": source, **data}, sort_keys=False))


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
BASE_CLOSURES = "paper"  # what is neither fitted nor frozen: never an earlier calibration


def main(training, fixed, out_yaml, out_trace, names=("c",), max_evaluations=60, measured_from=None,
         package=None):
    """Fit `names` on the training cases with `fixed` frozen; write calibration.yaml (and, where
    `package` is (path, source), the packaged closure set) and the trace of every evaluation."""
    trace = []
    with tempfile.TemporaryDirectory() as workdir:
        cases = []
        for case in training:
            folder = Path(workdir) / case["name"]
            folder.mkdir()
            raw, _ = prepare(case["scene"], folder / "initial_fit.csv", case["dem_profiles"], case["dem_run"],
                             closures=BASE_CLOSURES, params=fixed)
            if raw["closures"] != BASE_CLOSURES:
                raise ValueError(f"training scene {case['name']!r} names closures: {raw['closures']!r}; the "
                                 f"calibration starts from {BASE_CLOSURES!r} (remove the key from the scene)")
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
    text = yaml.safe_dump({
        "params": {**fixed, **best},
        "closures": BASE_CLOSURES,
        "training": [case["name"] for case in training],
        "fitted": list(names), "frozen_from_measurement": sorted(fixed),
        "objective": "sum over training scenes and species of the mean squared ycom change error / h^2",
        "ycom_change_rms_error": rms, "evaluations": int(result.nfev), "converged": bool(result.success),
        "provenance": {"training_dem": {case["name"]: dem_provenance(case) for case in training},
                       "measured": measured_from or {},
                       "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
                       "commit": code_commit()},
    }, sort_keys=False)
    write_atomically(out_yaml, text)
    if package:
        write_atomically(package[0], closure_set_text(text, package[1]))
    pd.DataFrame(trace).to_csv(out_trace, index=False, float_format="%.6g")


if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    names = snakemake.params.training
    inputs = snakemake.input
    training = [dict(name=name, scene=inputs.scenes[i], dem_profiles=inputs.dem_profiles[i],
                     dem_timeseries=inputs.dem_timeseries[i], dem_run=inputs.dem_runs[i])
                for i, name in enumerate(names)]
    fixed = measured_closures(inputs.get("rheology"), snakemake.params.measured)
    package = snakemake.output.get("closure_set")
    main(training, fixed, snakemake.output.calibration, snakemake.output.trace, snakemake.params.fit,
         snakemake.params.max_evaluations,
         measurement_provenance(inputs.get("rheology"), fixed, snakemake.params.rheology_layers),
         (package, snakemake.output.calibration) if package else None)
