"""Lateral structure of the DEM runs that dumped sphere positions (dem.lateral_every), one row
per run (workflow rule lateral_study, <results>/validation/lateral_study.csv):

    index_{early,late}_{median,p95}       the lateral-structure index (lammps_inputs/lateral.py:
    index_span_{early,late}_{median,p95}  square columns, and slabs across the flow), median and
                                          95th percentile over t <= EARLY and over t > EARLY;
    index_t0                              its value at the tilt (the settled packing, before any
                                          flow): a layer's own level without structure;
    dem_t_base, ...                       when small spheres reached the base of an LNB start
                                          (chute_workflow.percolation), from the binned profiles.

A dense packing's columns hold more even volumes than random placement gives, so a
structureless layer sits below 1; growth above its t = 0 level, and above the SNB control's,
is lateral structure.
"""
from __future__ import annotations

import math

import pandas as pd

from chute_workflow.percolation import arrival
from chute_workflow.comparison import layer_height

EARLY = 100.0  # time units: the early flow, where an instability would grow


def index_summary(index: pd.DataFrame) -> dict:
    row = {"index_t0": float(index.loc[index["t"] == index["t"].min(), "index"].iloc[0])}
    for column in ("index", "index_span"):
        for part, frame in (("early", index[index["t"] <= EARLY]), ("late", index[index["t"] > EARLY])):
            values = frame[column].dropna()
            row[f"{column}_{part}_median"] = float(values.median()) if len(values) else math.nan
            row[f"{column}_{part}_p95"] = float(values.quantile(0.95)) if len(values) else math.nan
    return row


def study(runs: list[dict]) -> pd.DataFrame:
    """runs: {scene, size_ratio, f_large, box, initial, profiles, lateral_index} (paths)."""
    rows = []
    for run in runs:
        profiles = pd.read_csv(run["profiles"])
        row = {key: run[key] for key in ("scene", "size_ratio", "f_large", "box", "initial")}
        row.update(index_summary(pd.read_csv(run["lateral_index"])))
        if run["initial"] == "lnb":
            measures = arrival(profiles, float(run["size_ratio"]), layer_height(profiles))
            row.update({f"dem_{key}": value for key, value in measures.items()})
        rows.append(row)
    return pd.DataFrame(rows).sort_values(["initial", "size_ratio", "box", "scene"]).reset_index(drop=True)
