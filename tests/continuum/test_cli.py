"""The command line writes the data-contract files and fails cleanly on bad scenes."""
from __future__ import annotations

import json

import pandas as pd
import yaml

from continuum.__main__ import main
from chute_core.contract import PROFILE_COLUMNS, TIMESERIES_COLUMNS


def test_cli_writes_contract_files(scene_factory, tmp_path, capsys):
    scene = tmp_path / "scene.yaml"
    scene.write_text(yaml.safe_dump(scene_factory(name="cli", t_end=20.0, output_every=2.0,
                                                  continuum={"cells": 20, "average": True})))
    assert main([str(scene), "--out", str(tmp_path / "out")]) == 0
    profiles = pd.read_csv(tmp_path / "out" / "profiles.csv")
    series = pd.read_csv(tmp_path / "out" / "timeseries.csv")
    assert tuple(profiles.columns) == PROFILE_COLUMNS and tuple(series.columns) == TIMESERIES_COLUMNS
    assert (profiles["source"] == "continuum").all() and len(profiles) == 11 * 20
    assert list(series["t"]) == [2.0 * k for k in range(11)]
    assert not profiles.drop(columns="source").isna().any().any()
    record = json.loads((tmp_path / "out" / "run.json").read_text())
    for key in ("parameters", "numerics", "solver", "wall_s", "cpu_s", "conservation", "status", "cells", "rtol"):
        assert key in record
    assert record["status"] == "transient" and record["solver"]["jacobian_evaluations"] >= 1
    assert "t =" in capsys.readouterr().err   # progress line


def test_cli_rejects_bad_scene_before_solving(scene_factory, tmp_path, capsys):
    scene = tmp_path / "bad.yaml"
    scene.write_text(yaml.safe_dump(scene_factory(name="bad", f_large=2.0)))
    assert main([str(scene), "--out", str(tmp_path / "out"), "--quiet"]) == 2
    assert "f_large" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_import_continuum_is_light():
    """`import continuum` loads neither pandas nor scipy nor matplotlib (start-up of the CLI)."""
    import subprocess
    import sys
    code = ("import sys, continuum; print(sorted({m.split('.')[0] for m in sys.modules} & "
            "{'scipy', 'pandas', 'matplotlib'}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
