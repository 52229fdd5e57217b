"""Calibration recovers a known drag coefficient from synthetic 'DEM' made by the model itself,
and never looks at anything but its training scenes."""
import importlib.util
import json
import sys

import pandas as pd
import pytest
import yaml

from continuum import run_scene
from tests.helpers import REPO

sys.path.insert(0, str(REPO / "workflow/scripts"))
spec = importlib.util.spec_from_file_location("calibrate", REPO / "workflow/scripts/calibrate.py")
calibrate = importlib.util.module_from_spec(spec)
spec.loader.exec_module(calibrate)


def synthetic_training(tmp_path, truth, f_large=0.5):
    """A training case whose 'DEM' is the model run with the closure constants `truth`."""
    name = f"synthetic-f{f_large}"
    scene = dict(name=name, size_ratio=1.5, f_large=f_large, angle_deg=25, layer_height=12, initial="lnb",
                 t_end=800, output_every=4, continuum={"cells": 30})
    scene_path = tmp_path / f"{name}.yaml"
    scene_path.write_text(yaml.safe_dump(scene))
    dem = tmp_path / f"dem-{name}"
    record = run_scene(dict(scene, params=truth), dem)
    for part in ("profiles", "timeseries"):
        pd.read_csv(dem / f"{part}.csv").assign(source="dem").to_csv(dem / f"{part}.csv", index=False)
    (dem / "run.json").write_text(json.dumps({"solid_volume_per_area": record["solid_volume_per_area"]}))
    return dict(name=name, scene=scene_path, dem_profiles=dem / "profiles.csv",
                dem_timeseries=dem / "timeseries.csv", dem_run=dem / "run.json")


def test_recovers_the_drag_coefficient(tmp_path):
    training = [synthetic_training(tmp_path, {"c": 5.0})]
    out = tmp_path / "calibration.yaml"
    calibrate.main(training, {}, out, tmp_path / "trace.csv", names=("c",), max_evaluations=40)
    result = yaml.safe_load(out.read_text())
    assert result["params"]["c"] == pytest.approx(5.0, rel=0.03)
    assert result["ycom_rms_error"] < 2e-3
    assert result["training"] == [training[0]["name"]]


def test_measured_values_are_frozen_not_fitted(tmp_path):
    training = [synthetic_training(tmp_path, {"c": 3.0, "a": 0.1})]
    out = tmp_path / "calibration.yaml"
    calibrate.main(training, {"a": 0.1}, out, tmp_path / "trace.csv", names=("c",), max_evaluations=30)
    result = yaml.safe_load(out.read_text())
    assert result["params"]["a"] == 0.1 and result["frozen_from_measurement"] == ["a"]
    assert result["params"]["c"] == pytest.approx(3.0, rel=0.03)
    trace = pd.read_csv(tmp_path / "trace.csv")
    assert "a" not in trace.columns  # a was never a search variable
