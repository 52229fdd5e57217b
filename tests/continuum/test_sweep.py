"""The what-if sweep: a grid expands into checked scenes, solved over two processes, one row
each that agrees with solving the scene alone; t_90 against an analytic case; bad grids stop."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from continuum import solve
from continuum.parameters import closure_set
from continuum.sweep import GridError, check_grid, expand, load_grid, main, run_sweep, segregation_time

GRID = {"name": "g", "base": dict(size_ratio=1.5, f_large=0.5, angle_deg=25.0, layer_height=8.0, initial="lnb",
                                  t_end=400.0, output_every=10.0, continuum={"cells": 24, "rtol": 1e-4}),
        "axes": {"size_ratio": [1.5, 2.0], "params.c": [1.0, 3.0]}}


def test_t90_of_an_exponential_approach_is_tau_ln_10():
    t = np.linspace(0.0, 400.0, 4001)
    separation = 2.0 + 5.0 * (1.0 - np.exp(-t / 30.0))
    assert abs(segregation_time(t, separation) - 30.0 * math.log(10.0 / (1.0 + 9.0 * math.exp(-400 / 30)))) < 0.05
    assert math.isnan(segregation_time(t, np.full_like(t, 3.0)))   # no segregation, no time


def test_sweep_rows_match_single_runs_and_the_maps_are_drawn(tmp_path):
    record = run_sweep(GRID, tmp_path, cores=2)
    table = pd.read_csv(tmp_path / "summary.csv")
    assert len(table) == 4 and record["scenes"] == 4 and record["cores"] == 2 and not record["errors"]
    assert list(table.columns[:3]) == ["scene", "size_ratio", "params.c"]
    assert (tmp_path / "maps" / "size_ratio__params.c.png").is_file()
    for values, scene in expand(load_grid(GRID)):
        row = table[table["scene"] == scene["name"]].iloc[0]
        assert row["size_ratio"] == values["size_ratio"] and row["params.c"] == values["params.c"]
        alone = solve(scene, warn=lambda m: None)
        separation = alone.timeseries["ycom_L"] - alone.timeseries["ycom_S"]
        assert row["t_90"] == pytest.approx(segregation_time(alone.times, separation), rel=1e-6)
        assert row["ycom_L_end"] == pytest.approx(alone.timeseries["ycom_L"][-1], rel=1e-6)
        assert row["status"] == alone.record["status"]
    # physics: weaker drag (c = 1) segregates faster than c = 3, at each size ratio
    for r in (1.5, 2.0):
        fast, slow = (table[(table["size_ratio"] == r) & (table["params.c"] == c)]["t_90"].iloc[0] for c in (1.0, 3.0))
        assert fast < slow


@pytest.mark.parametrize("change, field", [
    ({"axes": {}}, "axes"), ({"axes": {"size_ratio": []}}, "axes.size_ratio"),
    ({"axes": {"dem.box": [[5, 5]]}}, "axes.dem.box"), ({"colour": 1}, "keys"),
    ({"axes": {"f_large": [0.5, 1.5]}}, "f_large"), ({"axes": {"params.cc": [1.0]}}, "cc"),
    ({"base": {**GRID["base"], "dem": {}}}, "base"),
])
def test_bad_grids_name_the_field_before_solving(change, field):
    with pytest.raises(GridError, match=field.replace(".", r"\.")):
        expand(load_grid({**GRID, **change}))


def test_cli_exit_status_two_on_a_bad_grid(tmp_path, capsys):
    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump({**GRID, "axes": {"f_large": [0.5, 1.5]}}))
    assert main([str(path), "--out", str(tmp_path / "out"), "--quiet"]) == 2
    assert "f_large" in capsys.readouterr().err and not (tmp_path / "out").exists()


def test_a_grid_file_is_read_strictly_and_its_points_name_the_file(tmp_path):
    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump(GRID, sort_keys=False) + "name: h\n")
    with pytest.raises(GridError, match=r"line \d+, column 1: invalid YAML: duplicate key 'name'") as info:
        load_grid(path)
    assert str(path) in str(info.value)
    path.write_text(yaml.safe_dump({**GRID, "axes": {"f_large": [0.5, 1.5]}}))
    with pytest.raises(GridError, match=r"point \{'f_large': 1.5\}: scene 'g-0001': field 'f_large'") as info:
        check_grid(path)
    assert str(info.value).startswith(f"{path}: ")
    path.write_text(yaml.safe_dump(GRID))
    grid, points = check_grid(path)
    assert grid["name"] == "g" and len(points) == 4


def test_the_example_sweep_varies_c_around_the_calibrated_set():
    """The example grid's c axis names the packaged calibrated value (to its 3 digits): when a
    campaign moves c, this fails until the example follows."""
    grid = yaml.safe_load((Path(__file__).resolve().parents[2] / "workflow" / "sweeps" / "example.yaml").read_text())
    calibrated = closure_set("calibrated").values["c"]
    assert float(f"{calibrated:.3g}") in grid["axes"]["params.c"]
