"""Calibration recovers a known drag coefficient from synthetic 'DEM' made by the model itself,
and never looks at anything but its training scenes."""
import importlib.util
import json

import numpy as np
import pandas as pd
import pytest
import yaml

from continuum import run_scene
from tests.helpers import REPO

spec = importlib.util.spec_from_file_location("calibrate", REPO / "workflow/scripts/calibrate.py")
calibrate = importlib.util.module_from_spec(spec)
spec.loader.exec_module(calibrate)


def as_binned_dem(profiles: pd.DataFrame, series: pd.DataFrame, base_offset: float, width=0.5):
    """The model's output as DEM would bin it: 0.5 d bins in DEM heights, with the model's base
    at DEM height base_offset (one empty bin of phi = 0 below it, as spheres nesting in a
    bumpy base leave one)."""
    rows = []
    for t, at in profiles.groupby("t"):
        at = at.sort_values("y")
        top = at["y"].max()
        for y in np.arange(width / 2, top + base_offset, width):
            inside = y >= base_offset
            rows.append(dict(source="dem", t=t, y=y, phi=np.interp(y - base_offset, at["y"], at["phi"]) if inside else 0.0,
                             f_L=np.interp(y - base_offset, at["y"], at["f_L"]) if inside else np.nan,
                             v_x=np.interp(y - base_offset, at["y"], at["v_x"]) if inside else 0.0))
    moved = series.assign(source="dem", ycom_L=series["ycom_L"] + base_offset, ycom_S=series["ycom_S"] + base_offset)
    return pd.DataFrame(rows), moved


def synthetic_training(tmp_path, truth, f_large=0.5, base_offset=0.0):
    """A training case whose 'DEM' is the model run with the closure constants `truth`."""
    name = f"synthetic-f{f_large}"
    scene = dict(name=name, size_ratio=1.5, f_large=f_large, angle_deg=25, layer_height=12, initial="lnb",
                 t_end=800, output_every=4, continuum={"cells": 30})
    scene_path = tmp_path / f"{name}.yaml"
    scene_path.write_text(yaml.safe_dump(scene))
    dem = tmp_path / f"dem-{name}"
    # the truth on the paper set: the set every calibration starts from, whatever is packaged
    record = run_scene(dict(scene, closures="paper", params=truth), dem)
    profiles, series = pd.read_csv(dem / "profiles.csv"), pd.read_csv(dem / "timeseries.csv")
    if base_offset:
        profiles, series = as_binned_dem(profiles, series, base_offset)
    profiles.assign(source="dem").to_csv(dem / "profiles.csv", index=False)
    series.assign(source="dem").to_csv(dem / "timeseries.csv", index=False)
    (dem / "run.json").write_text(json.dumps({"solid_volume_per_area": record["solid_volume_per_area"]}))
    return dict(name=name, scene=scene_path, dem_profiles=dem / "profiles.csv",
                dem_timeseries=dem / "timeseries.csv", dem_run=dem / "run.json")


# Recovering c = 5 on a plain base: tests/pipeline/test_closure_sets.py, with the packaged set gone.


def test_measured_values_are_frozen_not_fitted(tmp_path):
    training = [synthetic_training(tmp_path, {"c": 3.0, "a": 0.1})]
    out = tmp_path / "calibration.yaml"
    calibrate.main(training, {"a": 0.1}, out, tmp_path / "trace.csv", names=("c",), max_evaluations=30)
    result = yaml.safe_load(out.read_text())
    assert result["params"]["a"] == 0.1 and result["frozen_from_measurement"] == ["a"]
    assert result["params"]["c"] == pytest.approx(3.0, rel=0.03)
    trace = pd.read_csv(tmp_path / "trace.csv")
    assert "a" not in trace.columns  # a was never a search variable


def test_recovers_the_drag_coefficient_above_a_bumpy_base(tmp_path):
    """'DEM' whose base sits 0.5 d above y = 0: the fit must score the model in DEM heights."""
    training = [synthetic_training(tmp_path, {"c": 5.0}, base_offset=0.5)]
    out = tmp_path / "calibration.yaml"
    calibrate.main(training, {}, out, tmp_path / "trace.csv", names=("c",), max_evaluations=40)
    result = yaml.safe_load(out.read_text())
    assert result["params"]["c"] == pytest.approx(5.0, rel=0.05)
    assert result["ycom_change_rms_error"] < 3e-3


def test_measured_closures_freeze_what_the_dem_measured(tmp_path, caplog):
    table = tmp_path / "rheology_fit.csv"
    pd.DataFrame({"parameter": ["mu_s", "a", "b"], "fitted": [0.37, 0.083, np.nan]}).to_csv(table, index=False)
    with caplog.at_level("WARNING"):
        frozen = calibrate.measured_closures(str(table), ["a", "b"])
    assert frozen == {"a": 0.083}  # b unmeasured (NaN): keeps its default, never NaN
    assert "b not measured" in caplog.text
    assert calibrate.measured_closures(str(table), ["a"]) == {"a": 0.083}
    assert calibrate.measured_closures(None, ["a", "b"]) == {}
