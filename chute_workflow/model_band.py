"""The model's ycom band from the uncertainty of its fitted constants (rule model_band,
results/<scene>/continuum/ycom_band.csv; drawn around the model line in the ycom figures).

The calibration fits its constants theta on all n training scenes (theta_hat) and once without
each (theta_(j), j = 1..n). The jackknife pseudo-fits

    theta*_j = theta_hat + sqrt(n - 1) (theta_(j) - mean_j theta_(j))

spread about theta_hat by the jackknife standard error of each constant (calibration.yaml,
uncertainty.<name>.std_jackknife) and keep the correlation of the constants between the fits,
which a box of +-1 sigma corners would lose. The model runs once with each; the band is the
envelope of their ycom (min and max at each output time), in the model's coordinates like its
timeseries.csv. With three training scenes it is three runs: a band of about one standard
error, from the constants alone (not the DEM noise, not the model's structural error). A
pseudo-fit outside the box the calibration searched (chute_workflow.calibration_search; for k,
1 + k f_L > 0 needs k > -1) is held at that bound: the band never runs the model where the
fits could not go.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from chute_core.yamlfile import load_yaml
from chute_workflow.calibration_search import bounds
from chute_workflow.comparison import model_in_dem_coordinates

SPECIES_COLUMNS = ("ycom_L", "ycom_S")
# how every figure draws the band around the model line, in the species' colour
HATCH = dict(facecolor="none", hatch="////", lw=0, alpha=0.5)


def pseudo_fits(calibration: dict) -> list[dict[str, float]]:
    """The jackknife pseudo-fits of the fitted constants, each inside the calibration's search
    box; empty where the calibration has no leave-one-out fits (a single training scene)."""
    folds = list((calibration.get("uncertainty") or {}).get("leave_one_out", {}).values())
    names = list(calibration.get("fitted") or [])
    if len(folds) < 2 or not names:
        return []
    best = calibration["params"]
    means = {n: float(np.mean([fold[n] for fold in folds])) for n in names}
    scale = math.sqrt(len(folds) - 1)
    return [{n: float(np.clip(best[n] + scale * (fold[n] - means[n]), *bounds(n))) for n in names} for fold in folds]


def ycom_band(scene_path, calibration_path) -> pd.DataFrame:
    """t and, per species, the low and high ycom over the model runs with each pseudo-fit
    (the scene's own closures and numerics, the pseudo-fit's constants as overrides)."""
    from continuum import solve  # the solver only where a band is asked for

    scene = load_yaml(scene_path)
    fits = pseudo_fits(load_yaml(calibration_path))
    if not fits:
        raise ValueError(f"{calibration_path}: no leave-one-out fits (uncertainty.leave_one_out): "
                         "a band needs a calibration on at least two training scenes")
    base = Path(scene_path).parent
    runs = []
    for fit in fits:
        varied = {**scene, "params": {**(scene.get("params") or {}), **fit}}
        if "profile_csv" in (varied.get("initial") or {}):  # relative to the scene file, as the solver reads it
            varied["initial"] = {"profile_csv": str(base / varied["initial"]["profile_csv"])}
        solution = solve(varied, warn=lambda message: None)
        runs.append(pd.DataFrame({"t": solution.times, **{c: solution.timeseries[c] for c in SPECIES_COLUMNS}}))
    stacked = pd.concat(runs).groupby("t")
    band = pd.DataFrame({"t": stacked.size().index})
    for column in SPECIES_COLUMNS:
        band[f"{column}_low"] = stacked[column].min().to_numpy()
        band[f"{column}_high"] = stacked[column].max().to_numpy()
    return band


def read_in_dem_coordinates(path, base_offset: float) -> pd.DataFrame:
    """A ycom_band.csv with its heights moved into DEM coordinates, as the model line is
    (chute_workflow.comparison.model_in_dem_coordinates)."""
    band = pd.read_csv(path)
    return model_in_dem_coordinates(band, base_offset, [c for c in band.columns if c != "t"])
