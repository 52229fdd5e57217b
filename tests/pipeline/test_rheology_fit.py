"""The rheology fit recovers known parameters from exact steady layers of a known rheology."""
import importlib.util
import math

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.helpers import REPO

spec = importlib.util.spec_from_file_location("rheology_fit", REPO / "workflow/scripts/rheology_fit.py")
rheology_fit = importlib.util.module_from_spec(spec)
spec.loader.exec_module(rheology_fit)

TRUE = dict(mu_s=0.38, mu_m=0.70, I0=0.30, phi_max=0.60, beta=0.20, a=0.12)


def steady_layer(angle_deg, height=20.0, bin_width=0.5):
    """Exact steady state of a layer with rheology TRUE: uniform I from mu(I) = tan / (1 - a tan)."""
    theta = math.radians(angle_deg)
    mu = math.tan(theta) / (1 - TRUE["a"] * math.tan(theta))
    inertial = TRUE["I0"] * (mu - TRUE["mu_s"]) / (TRUE["mu_m"] - mu)
    phi = TRUE["phi_max"] - TRUE["beta"] * inertial
    y = np.arange(bin_width / 2, height, bin_width)
    weight = rheology_fit.RHO_P * phi * (height - y)
    rows = [dict(source="dem", t=t, y=yy, phi=phi, P=(1 - TRUE["a"] * math.tan(theta)) * math.cos(theta) * w,
                 tau=math.sin(theta) * w, I=inertial, v_x=yy, f_L=0.0) for t in (100.0, 200.0)
            for yy, w in zip(y, weight)]
    return pd.DataFrame(rows)


def test_fit_recovers_known_rheology(tmp_path):
    profiles, scenes = [], []
    for angle in (22, 24, 26, 28, 30):
        profiles.append(tmp_path / f"p{angle}.csv")
        steady_layer(angle).to_csv(profiles[-1], index=False)
        scenes.append(tmp_path / f"s{angle}.yaml")
        scenes[-1].write_text(yaml.safe_dump({"angle_deg": angle}))
    out = tmp_path / "fit.csv"
    rheology_fit.main(profiles, scenes, out, tmp_path / "points.csv", tmp_path / "fit.png")
    fitted = pd.read_csv(out).set_index("parameter")["fitted"]
    for name, value in TRUE.items():
        assert fitted[name] == pytest.approx(value, rel=0.03), name
    points = pd.read_csv(tmp_path / "points.csv")
    assert points["tau_balance_ratio"].to_numpy() == pytest.approx(1.0, rel=0.03)
    assert points["y"].min() > 4.0 and points["y"].max() < 16.0
