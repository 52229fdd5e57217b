"""How small spheres reach the base of a large-near-base (LNB) start, in DEM and in the model,
from binned profiles f_L(y, t) alone (workflow rule front_or_percolation, validation config).

    t_base        first output time at which f_L averaged over the lowest BASE_DEPTH large
                  diameters above the base falls below 1/2: small spheres have reached the base
                  and hold it;
    y_interface   the f_L = 1/2 level at the first output (the lowest height above BASE_DEPTH d_L
                  where f_L falls below 1/2), as a fraction of the layer height h;
    f_L_middle    f_L over the middle fifth of the initial large layer (0.4 to 0.6 of
                  y_interface) at t_base.

Every LNB run, DEM or model, ends with the small spheres at the base; the 1D model brings them
there by a flux that moves small spheres only where some already are (S f_L (1 - f_L)), so the
comparison that tells a missing mechanism is the time: t_base of DEM against t_base of the model
on the same scene (both in DEM heights: the model is moved by its base alignment). DEM small
spheres that fall through the voids of the large layer (percolation, kinetic sieving) reach the
base sooner than any front the model's flux can make.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

BASE_DEPTH = 1.0   # large diameters above the base whose f_L says whether small spheres arrived


def interface_height(profile: pd.DataFrame, d_large: float) -> float:
    """The f_L = 1/2 level above the large layer's core: the lowest height above BASE_DEPTH d_L
    where f_L falls below 1/2 (NaN where it never does)."""
    above = profile[profile["y"] > BASE_DEPTH * d_large].sort_values("y")
    low = above[above["f_L"] < 0.5]
    return float(low["y"].iloc[0]) if len(low) else math.nan


def base_fraction(profile: pd.DataFrame, d_large: float) -> float:
    """f_L over the lowest BASE_DEPTH large diameters above y = 0."""
    return float(profile.loc[(profile["y"] >= 0.0) & (profile["y"] <= BASE_DEPTH * d_large), "f_L"].mean())


def arrival(profiles: pd.DataFrame, d_large: float, layer_height: float) -> dict:
    """t_base, the initial interface height (of h) and f_L_middle at t_base of one LNB run."""
    times = np.sort(profiles["t"].unique())
    by_time = {t: frame for t, frame in profiles.groupby("t")}
    start = interface_height(by_time[times[0]], d_large)
    t_base = next((float(t) for t in times if base_fraction(by_time[t], d_large) < 0.5), math.nan)
    middle = math.nan
    if not math.isnan(t_base) and not math.isnan(start):
        at = by_time[t_base]
        middle = float(at.loc[(at["y"] >= 0.4 * start) & (at["y"] <= 0.6 * start), "f_L"].mean())
    return {"t_end": float(times[-1]), "t_base": t_base, "y_interface_start": start / layer_height,
            "f_L_middle_at_t_base": middle, "f_L_base_at_t_end": base_fraction(by_time[times[-1]], d_large)}


def comparison_row(dem_profiles: pd.DataFrame, models: dict[str, pd.DataFrame], d_large: float) -> dict:
    """DEM's arrival measures and each model's t_base (profiles already in DEM heights) with its
    ratio to DEM's: above 1, the model's small spheres reach the base later than DEM's."""
    from chute_workflow.comparison import layer_height

    height = layer_height(dem_profiles)
    dem = arrival(dem_profiles, d_large, height)
    row = {f"dem_{key}": value for key, value in dem.items()}
    for name, profiles in models.items():
        model = arrival(profiles[profiles["t"] <= dem["t_end"] + 1e-9], d_large, height)
        row[f"{name}_t_base"] = model["t_base"]
        row[f"{name}_f_L_base_at_dem_t_end"] = model["f_L_base_at_t_end"]
        row[f"{name}_t_base_over_dem"] = model["t_base"] / dem["t_base"] if dem["t_base"] > 0 else math.nan
    return row
