"""The model's ycom band from its constants' jackknife: the pseudo-fits spread by the jackknife
standard error that calibrate.py reports and keep the fits' correlation; the band of real model
runs closes to the central run when every fold agrees, and opens when c varies."""
import math

import numpy as np
import pandas as pd
import pytest
import yaml

from chute_workflow import model_band


def calibration(folds, best):
    return {"params": {"a": 0.08, "b": 0.04, **best}, "closures": "paper", "form": "asymmetric",
            "fitted": list(best), "uncertainty": {"leave_one_out": dict(enumerate(folds))}}


def test_pseudo_fits_spread_by_the_jackknife_error_and_keep_the_correlation():
    folds = [{"c": 0.60, "k": -0.50}, {"c": 0.55, "k": -0.70}, {"c": 0.62, "k": -0.55}]
    fits = model_band.pseudo_fits(calibration(folds, {"c": 0.58, "k": -0.6}))
    for name in ("c", "k"):
        values = np.array([f[name] for f in folds])
        jackknife = math.sqrt((len(values) - 1) / len(values) * np.sum((values - values.mean()) ** 2))
        spread = math.sqrt(np.mean([(f[name] - {"c": 0.58, "k": -0.6}[name]) ** 2 for f in fits]))
        assert spread == pytest.approx(jackknife, rel=1e-12)
    fold_c, fold_k = [f["c"] for f in folds], [f["k"] for f in folds]
    fit_c, fit_k = [f["c"] for f in fits], [f["k"] for f in fits]
    assert np.corrcoef(fit_c, fit_k)[0, 1] == pytest.approx(np.corrcoef(fold_c, fold_k)[0, 1], rel=1e-9)
    assert model_band.pseudo_fits(calibration(folds[:1], {"c": 0.58, "k": -0.97})) == []
    # a pseudo-fit beyond the searched box (k <= -1 would make 1 + k f_L negative) stays on its bound
    near_bound = [{"c": 0.58, "k": -0.99}, {"c": 0.58, "k": -0.99}, {"c": 0.58, "k": -0.84}]
    assert min(f["k"] for f in model_band.pseudo_fits(calibration(near_bound, {"c": 0.58, "k": -0.976}))) == -0.99


def scene_files(tmp_path, folds, best):
    scene = dict(name="band", size_ratio=1.5, f_large=0.5, angle_deg=25, layer_height=10, initial="lnb",
                 t_end=60, output_every=2, continuum={"cells": 40}, closures=str(tmp_path / "calibration.yaml"))
    (tmp_path / "calibration.yaml").write_text(yaml.safe_dump(calibration(folds, best)))
    (tmp_path / "scene.yaml").write_text(yaml.safe_dump(scene))
    return tmp_path / "scene.yaml", tmp_path / "calibration.yaml"


def test_band_of_agreeing_folds_is_the_central_run_and_opens_when_c_varies(tmp_path):
    from continuum import solve

    best = {"c": 0.58, "k": -0.97}
    scene, cal = scene_files(tmp_path, [best, best, best], best)
    closed = model_band.ycom_band(scene, cal)
    central = solve(scene, warn=lambda m: None).timeseries
    assert np.allclose(closed["ycom_L_low"], central["ycom_L"]) and np.allclose(closed["ycom_L_high"], central["ycom_L"])
    scene, cal = scene_files(tmp_path, [{"c": 0.4, "k": -0.97}, {"c": 0.58, "k": -0.97}, {"c": 0.76, "k": -0.97}], best)
    opened = model_band.ycom_band(scene, cal)
    width = opened["ycom_L_high"] - opened["ycom_L_low"]
    assert (width >= 0).all() and width.iloc[-1] > 0.01 and width.iloc[0] == pytest.approx(0.0, abs=1e-9)
    assert list(opened.columns) == ["t", "ycom_L_low", "ycom_L_high", "ycom_S_low", "ycom_S_high"]
