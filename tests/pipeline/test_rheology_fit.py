"""The rheology fit recovers known parameters from exact steady layers of a known rheology:
mu(I), phi(I), the anisotropy a (binned sigma_yy, and the overburden fallback) and the
diffusivity constant b (from a synthetic vertical mean-square displacement)."""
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

TRUE = dict(mu_s=0.38, mu_m=0.70, I0=0.30, phi_max=0.60, beta=0.20, a=0.12, b=0.05)
ANGLES = (22, 24, 26, 28, 30)


def steady_layer(angle_deg, height=20.0, bin_width=0.5):
    """Exact steady state of a layer with rheology TRUE: uniform I from mu(I) = tan / (1 - a tan),
    sigma_yy the overburden, gammadot = I sqrt(P / rho_p) / d."""
    theta = math.radians(angle_deg)
    mu = math.tan(theta) / (1 - TRUE["a"] * math.tan(theta))
    inertial = TRUE["I0"] * (mu - TRUE["mu_s"]) / (TRUE["mu_m"] - mu)
    phi = TRUE["phi_max"] - TRUE["beta"] * inertial
    y = np.arange(bin_width / 2, height, bin_width)
    weight = rheology_fit.RHO_P * phi * (height - y)
    sigma_yy = math.cos(theta) * weight
    pressure = (1 - TRUE["a"] * math.tan(theta)) * sigma_yy
    rows = [dict(source="dem", t=t, y=yy, phi=phi, P=p, tau=math.sin(theta) * w, I=inertial, v_x=yy, f_L=0.0,
                 gammadot=inertial * math.sqrt(p / rheology_fit.RHO_P), sigma_yy=s)
            for t in (100.0, 200.0) for yy, w, p, s in zip(y, weight, pressure, sigma_yy)]
    return pd.DataFrame(rows)


def synthetic_msd(profile, y_bins=np.arange(0.5, 20.0, 1.0), taus=(1, 2, 4, 8, 16, 32)):
    """diffusion.csv of a layer with D_y = b |gammadot| d^2: msd_y = 2 D tau + 0.003 once the strain
    |gammadot| tau reaches 1, and a smaller, ballistic-like 2 D tau (|gammadot| tau) before it
    (the fit must leave those lags out)."""
    steady = profile.groupby("y")["gammadot"].mean()
    rows = []
    for y in y_bins:
        rate = float(np.interp(y, steady.index, steady.to_numpy()))
        for tau in taus:
            diffusive = 2 * TRUE["b"] * rate * tau
            msd = diffusive + 0.003 if rate * tau >= 1 else diffusive * rate * tau
            rows.append(dict(y=y, tau=float(tau), msd_y=msd, count=1000))
    return pd.DataFrame(rows)


def fit_layers(tmp_path, with_sigma=ANGLES, with_diffusion=ANGLES):
    """Run the fit on the synthetic layers; sigma_yy and diffusion.csv only for the angles given.
    Each layer in a folder of its own, as DEM outputs are (diffusion.csv beside profiles.csv)."""
    profiles, scenes, diffusion = [], [], []
    for angle in ANGLES:
        folder = tmp_path / f"mono-theta{angle}"
        folder.mkdir()
        layer = steady_layer(angle)
        if angle not in with_sigma:
            layer = layer.drop(columns="sigma_yy")
        profiles.append(folder / "profiles.csv")
        layer.to_csv(profiles[-1], index=False)
        if angle in with_diffusion:
            diffusion.append(folder / "diffusion.csv")
            synthetic_msd(layer).to_csv(diffusion[-1], index=False)
        scenes.append(folder / "scene.yaml")
        scenes[-1].write_text(yaml.safe_dump({"angle_deg": angle}))
    out = tmp_path / "fit.csv"
    rheology_fit.main(profiles, scenes, out, tmp_path / "points.csv", tmp_path / "diffusion_points.csv",
                      tmp_path / "fit.png", diffusion_paths=diffusion)
    return pd.read_csv(out).set_index("parameter")


def test_fit_recovers_known_rheology(tmp_path):
    fit = fit_layers(tmp_path)
    for name, value in TRUE.items():
        assert fit.loc[name, "fitted"] == pytest.approx(value, rel=0.03), name
    assert fit.loc["a", "check"] == pytest.approx(TRUE["a"], rel=0.03)  # the overburden agrees here
    assert "binned in every layer" in fit.loc["a", "note"]
    assert fit.loc["b", "published"] == 0.04 and "literature" in fit.loc["b", "published_source"]
    points = pd.read_csv(tmp_path / "points.csv")
    assert points["tau_balance_ratio"].to_numpy() == pytest.approx(1.0, rel=0.03)
    assert points["sigma_yy_balance_ratio"].to_numpy() == pytest.approx(1.0, rel=0.03)
    assert points["y"].min() > 4.0 and points["y"].max() < 16.0
    diffusion = pd.read_csv(tmp_path / "diffusion_points.csv")
    assert diffusion["b"].to_numpy() == pytest.approx(TRUE["b"], rel=1e-6)
    assert set(diffusion["angle_deg"]) == set(ANGLES) and diffusion["y"].between(4.0, 16.0).all()


def test_anisotropy_from_p_over_sigma_yy_per_layer_with_its_scatter():
    """a = (1 - <P / sigma_yy>) / tan(theta) per layer; the mean over layers and its standard error."""
    a_of_layer = {22: 0.10, 26: 0.14}
    points = pd.DataFrame([dict(angle_deg=angle, P_over_sigma_yy=1 - a * math.tan(math.radians(angle)),
                                P_over_overburden=0.99, tau_balance_ratio=1.0)
                           for angle, a in a_of_layer.items() for _ in range(3)])
    layers = rheology_fit.anisotropy_per_layer(points)
    assert layers["a"].to_numpy() == pytest.approx([0.10, 0.14])
    row = rheology_fit.fit_anisotropy(points)["a"]
    assert row["fitted"] == pytest.approx(0.12) and row["std_error"] == pytest.approx(0.02)


def test_layers_without_sigma_yy_fall_back_to_the_overburden_and_say_so(tmp_path):
    fit = fit_layers(tmp_path, with_sigma=(22, 24, 26))
    assert fit.loc["a", "fitted"] == pytest.approx(TRUE["a"], rel=0.03)
    assert "28 30 deg" in fit.loc["a", "note"] and "overburden" in fit.loc["a", "note"]


def test_diffusivity_is_half_the_msd_slope_over_the_diffusive_lags():
    """Lags before a strain of 1 (ballistic-like) and past 1 d^2 of travel (saturating) are left out."""
    taus = np.array([1.0, 2.0, 4.0, 8.0, 16.0, 32.0])

    def msd(d, rate, tau):
        """Tiny before a strain of 1, then 2 D tau + 0.01, then flat at 1.5 d^2 once past 1 d^2."""
        linear = 2 * d * tau + 0.01
        return 1e-4 if rate * tau < 1 else (linear if linear <= 1 else 1.5)

    layers = ((4.5, 0.01, 0.3), (5.5, 0.02, 0.05), (6.5, 0.05, 1.0))
    table = pd.DataFrame([dict(y=y, tau=tau, msd_y=msd(d, rate, tau), count=10) for y, d, rate in layers
                          for tau in taus])
    # gammadot 0.3: lags 4..32; 0.05: only 32, too few lags, no D; 1.0: lags 1..8 (16, 32 travel > 1 d)
    d_y = rheology_fit.diffusivity(table, np.array([0.3, 0.05, 1.0]))
    assert d_y[0] == pytest.approx(0.01) and np.isnan(d_y[1]) and d_y[2] == pytest.approx(0.05)


def test_b_is_not_measured_without_diffusion_files(tmp_path):
    fit = fit_layers(tmp_path, with_diffusion=())
    assert np.isnan(fit.loc["b", "fitted"]) and "not measured" in fit.loc["b", "note"]
    assert fit.loc["b", "n_points"] == 0


def test_mixture_b_is_recovered_with_d_mix_from_the_local_composition():
    """Synthetic msd of a segregated mixture (f_L from 0 at the base to 1 at the top, r = 2):
    msd_y = 2 b |gammadot| d_mix^2 tau + 0.002 with b = 0.04 gives b = 0.04 back; read with
    d = 1 instead of d_mix it would not."""
    from chute_workflow.diffusion import mixture_b

    heights, taus = np.arange(0.5, 14.0, 1.0), [1, 2, 4, 8, 16, 32, 64]
    f_l, rate = heights / 14.0, np.full(heights.size, 0.5)
    d_mix = 1.0 + f_l  # r = 2
    msd = pd.DataFrame([dict(y=y, tau=tau, msd_y=2 * 0.04 * g * d ** 2 * tau + 0.002, count=1000)
                        for y, g, d in zip(heights, rate, d_mix) for tau in taus])
    profiles = pd.DataFrame([dict(t=t, y=y, gammadot=g, f_L=f) for t in (100.0, 200.0)
                             for y, g, f in zip(heights, rate, f_l)])
    found = mixture_b(msd, profiles, 2.0, t_from=100.0, height=14.0, margin=2.0)
    assert found["b"] == pytest.approx(0.04, rel=1e-6) and found["bins"] == 10
    assert found["b_std_error"] == pytest.approx(0.0, abs=1e-9)
