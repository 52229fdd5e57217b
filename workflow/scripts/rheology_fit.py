"""Fit the mu(I) and phi(I) rheology, and the stress anisotropy a, to steady monodisperse DEM.

For each steady layer (one inclination theta), profiles are averaged over the second half of
the run, and only bulk bins are kept (more than `margin` diameters from the base and from the
free surface, where the local rheology is known to fail). Across all layers:
- mu = |tau| / P against I is fitted with JFP, mu(I) = mu_s + (mu_m - mu_s) / (1 + I0 / I);
- phi against I is fitted with the dilatancy law phi = phi_max - beta I;
- the stress anisotropy a follows from P = (1 - a tan theta) sigma_yy, with the overburden
  sigma_yy(y) = rho_p cos(theta) * integral_y^h phi dy computed from the DEM phi profile
  (momentum balance of a steady layer), so a = (1 - <P / sigma_yy>) / tan(theta) per layer;
  its error adds, to the scatter across layers, the overburden's own error as bounded by the
  shear-stress balance below (SPEC asks for P / sigma_zz binned directly: not binned yet);
- the shear stress is checked against its own balance, tau = rho_p sin(theta) integral_y^h phi dy
  (`tau_balance_ratio`, 1 for a correct stress measurement).
Published values (SPEC, the paper's table SM1 from Tripathi & Khakhar 2011) sit beside each fit.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from scipy.optimize import curve_fit

RHO_P = 6.0 / math.pi
PUBLISHED = {
    "mu_s": (math.tan(math.radians(20.16)), "paper table SM1: tan(20.16 deg)"),
    "mu_m": (math.tan(math.radians(37.65)), "paper table SM1: tan(37.65 deg)"),
    "I0": (0.434, "paper table SM1"),
    "phi_max": (0.59, "paper table SM1"),
    "beta": (0.16, "paper table SM1"),
    "a": (float("nan"), "not stated in the paper (SPEC)"),
}


def jfp(inertial, mu_s, mu_m, i0):
    return mu_s + (mu_m - mu_s) / (1.0 + i0 / inertial)


def steady_profile(profiles: pd.DataFrame) -> pd.DataFrame:
    """Time average over the second half of the run, per bin; only bins present in at least
    90 % of those windows (the free surface moves: a bin seen in a few windows is no average)."""
    late = profiles[profiles["t"] >= 0.5 * profiles["t"].max()]
    windows = late["t"].nunique()
    grouped = late.groupby("y")
    kept = grouped[["phi", "P", "tau", "I", "v_x"]].mean()[grouped["t"].nunique() >= 0.9 * windows]
    return kept.reset_index().sort_values("y")


def overburden(y: np.ndarray, phi: np.ndarray, bin_width: float) -> np.ndarray:
    """rho_p * integral_y^h phi dy at the bin centres (midpoint rule; half the own bin)."""
    above = np.cumsum((phi * bin_width)[::-1])[::-1]
    return RHO_P * (above - 0.5 * phi * bin_width)


def bulk_points(steady: pd.DataFrame, theta: float, margin: float) -> pd.DataFrame:
    y = steady["y"].to_numpy()
    bin_width = float(np.median(np.diff(y)))
    height = y.max() + 0.5 * bin_width
    weight = overburden(y, steady["phi"].to_numpy(), bin_width)
    points = steady.assign(angle_deg=math.degrees(theta), mu=steady["tau"].abs() / steady["P"],
                           P_over_sigma_yy=steady["P"] / (weight * math.cos(theta)),
                           tau_balance_ratio=steady["tau"].abs() / (weight * math.sin(theta)))
    inside = (y > margin) & (y < height - margin) & (steady["I"] > 0)
    return points[inside.to_numpy()]


def fit(points: pd.DataFrame):
    """Fitted parameters with one-sigma standard errors from the least-squares covariance."""
    rows = {}
    (mu_s, mu_m, i0), cov = curve_fit(jfp, points["I"], points["mu"], p0=(0.38, 0.75, 0.4),
                                      bounds=([0, 0, 1e-3], [2, 3, 10]), maxfev=20000)
    errors = np.sqrt(np.diag(cov))
    rows.update(mu_s=(mu_s, errors[0]), mu_m=(mu_m, errors[1]), I0=(i0, errors[2]))
    (slope, intercept), cov = np.polyfit(points["I"], points["phi"], 1, cov=True)
    errors = np.sqrt(np.diag(cov))
    rows.update(phi_max=(intercept, errors[1]), beta=(-slope, errors[0]))
    per_angle = points.groupby("angle_deg")[["P_over_sigma_yy", "tau_balance_ratio"]].mean()
    tan = np.tan(np.radians(per_angle.index.to_numpy()))
    a_values = (1.0 - per_angle["P_over_sigma_yy"]) / tan
    statistical = float(a_values.std(ddof=1) / math.sqrt(len(a_values))) if len(a_values) > 1 else float("nan")
    # sigma_yy comes from the phi profile: its error is bounded by how far the shear stress
    # misses its own balance (the same overburden with sin theta), and moves a by P/sigma/tan.
    systematic = float(np.mean(per_angle["P_over_sigma_yy"] * np.abs(per_angle["tau_balance_ratio"] - 1) / tan))
    rows["a"] = (float(a_values.mean()), math.hypot(statistical, systematic))
    return rows


def table(rows, points) -> pd.DataFrame:
    return pd.DataFrame([
        dict(parameter=name, fitted=value, std_error=error, published=PUBLISHED[name][0],
             published_source=PUBLISHED[name][1], n_points=len(points),
             angles_deg=" ".join(f"{a:g}" for a in sorted(points["angle_deg"].unique())))
        for name, (value, error) in rows.items()
    ])


def figure(points, rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.8))
    grid = np.linspace(max(points["I"].min() * 0.8, 1e-3), points["I"].max() * 1.2, 200)
    for angle, group in points.groupby("angle_deg"):
        left.plot(group["I"], group["mu"], "o", ms=3, mfc="none", label=f"DEM {angle:g} deg")
        right.plot(group["I"], group["phi"], "o", ms=3, mfc="none")
    pub = {k: v[0] for k, v in PUBLISHED.items()}
    left.plot(grid, jfp(grid, pub["mu_s"], pub["mu_m"], pub["I0"]), "k-", label="published")
    left.plot(grid, jfp(grid, rows["mu_s"][0], rows["mu_m"][0], rows["I0"][0]), "r--", label="fit")
    right.plot(grid, pub["phi_max"] - pub["beta"] * grid, "k-", label="published")
    right.plot(grid, rows["phi_max"][0] - rows["beta"][0] * grid, "r--", label="fit")
    left.set(xlabel="$I$", ylabel=r"$\mu = |\tau| / P$")
    right.set(xlabel="$I$", ylabel=r"$\phi$")
    left.legend(fontsize=7)
    right.legend(fontsize=7)
    fig.suptitle("Monodisperse steady layers: bulk rheology, DEM against the published fits", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(profile_paths, scene_paths, out_csv, out_points, out_png, margin=4.0):
    points = []
    for profile_path, scene_path in zip(profile_paths, scene_paths):
        theta = math.radians(yaml.safe_load(Path(scene_path).read_text())["angle_deg"])
        points.append(bulk_points(steady_profile(pd.read_csv(profile_path)), theta, margin))
    points = pd.concat(points, ignore_index=True)
    rows = fit(points)
    table(rows, points).to_csv(out_csv, index=False, float_format="%.6g")
    points.to_csv(out_points, index=False, float_format="%.6g")
    figure(points, rows, out_png)


if __name__ == "__main__":
    sys.exit(main(snakemake.input.profiles, snakemake.input.scenes, snakemake.output.table,
                  snakemake.output.points, snakemake.output.figure, snakemake.params.margin))
