"""Check the solids-fraction law of the model against bidisperse DEM (docs/model.md, "dilatancy").

The model takes phi = g(f_L) (phi_max - beta I), g(f) = 1 - (a0 + a1) f + a0 f^2 + a1 f^3,
with (a0, a1) by size ratio r from the paper's table SM2 (continuum.dilatancy). From each DEM
window late in the run (t >= late_from * t_last) and each bulk bin of it (more than
max(margin_d, margin_large * r) diameters d from the base y = 0 and from that window's free
surface), the DEM's own g is

    g_DEM = phi / (phi_max - beta I),

with phi, f_L and I = gammadot d_mix / sqrt(P / rho_p) the bin's window values and phi_max,
beta our DEM's monodisperse fit (rheology_fit.csv), so g_DEM = 1 wherever the monodisperse
law holds. Window values, not time averages: g is a local law, and averaging a bin over a
moving interface would mix two pure layers into a fake intermediate f_L. g_DEM is then
grouped by size ratio and f_L bin (mean, standard deviation, count); the (t, y) samples of
one scene are correlated in time and over neighbouring bins (a sphere spans several), so
count is not a number of independent samples.
"""
import logging

import numpy as np
import pandas as pd

from continuum.dilatancy import G_TABLE, g_coefficients, g_of_f


def bulk_margin(size_ratio: float, margin_d: float, margin_large: float) -> float:
    """Distance from base and surface, in d, inside which bins are not bulk: margin_d, or
    margin_large large diameters where that is more (layering next to a boundary scales with d_L)."""
    return max(margin_d, margin_large * size_ratio)


def late_bulk_bins(profiles: pd.DataFrame, late_from: float, margin: float) -> pd.DataFrame:
    """The (t, y) bins of windows t >= late_from * t_last lying more than `margin` from y = 0
    and from the window's surface (top of its highest bin with phi), with phi, f_L, I > 0."""
    late = profiles[profiles["t"] >= late_from * profiles["t"].max()].dropna(subset=["phi"])
    bin_width = float(np.median(np.diff(np.sort(profiles["y"].unique()))))
    surface = late.groupby("t")["y"].transform("max") + 0.5 * bin_width
    inside = (late["y"] > margin) & (late["y"] < surface - margin) & (late["phi"] > 0) & (late["I"] > 0)
    return late[inside].dropna(subset=["f_L"])


def g_dem(bins: pd.DataFrame, phi_max: float, beta: float) -> pd.Series:
    """g_DEM = phi / (phi_max - beta I) of each bin."""
    return bins["phi"] / (phi_max - beta * bins["I"])


def paper_g(size_ratio: float, f_large, warn=logging.warning):
    """The model's g(f_L) at this size ratio and where its (a0, a1) come from; NaN outside the
    paper's table SM2 (r = 1.5 ... 3), which gives no g there."""
    try:
        a0, a1 = g_coefficients(size_ratio, warn=warn)
    except ValueError as error:
        warn(f"r = {size_ratio:g}: {error}; g_paper left empty")
        return np.full(np.shape(f_large), np.nan), "none"
    source = "paper table SM2" if size_ratio in G_TABLE else "SM2 interpolated linearly in r"
    return g_of_f(np.asarray(f_large, dtype=float), a0, a1), source


def binned_g(points: pd.DataFrame, f_L_bins: int) -> pd.DataFrame:
    """Per size ratio and f_L bin (f_L_bins equal bins on [0, 1]): mean f_L, mean and standard
    deviation of g_DEM, bins counted, scenes contributing, and the model's g at the mean f_L."""
    edges = np.linspace(0.0, 1.0, f_L_bins + 1)
    index = np.clip(np.digitize(points["f_L"], edges) - 1, 0, f_L_bins - 1)  # f_L = 1 in the last bin
    grouped = points.assign(bin=index).groupby(["size_ratio", "bin"])
    table = grouped.agg(f_L_mean=("f_L", "mean"), g_dem_mean=("g_dem", "mean"), g_dem_std=("g_dem", "std"),
                        count=("g_dem", "size"), scenes=("scene", "nunique")).reset_index()
    table.insert(1, "f_L_low", edges[table["bin"]])
    table.insert(2, "f_L_high", edges[table["bin"] + 1])
    for ratio, rows in table.groupby("size_ratio"):
        table.loc[rows.index, "g_paper"], table.loc[rows.index, "g_paper_source"] = paper_g(ratio, rows["f_L_mean"])
    return table.drop(columns="bin")


def figure(points: pd.DataFrame, table: pd.DataFrame, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ratios = sorted(table["size_ratio"].unique())
    fig, axes = plt.subplots(1, len(ratios), figsize=(4.2 * len(ratios), 3.8), sharey=True, squeeze=False)
    grid = np.linspace(0.0, 1.0, 101)
    for ax, ratio in zip(axes[0], ratios):
        cloud = points[points["size_ratio"] == ratio]
        cloud = cloud.sample(min(len(cloud), 3000), random_state=0)  # a readable cloud, not every bin
        ax.plot(cloud["f_L"], cloud["g_dem"], ".", ms=1.5, color="0.75", label="DEM bins (sample)")
        rows = table[table["size_ratio"] == ratio]
        ax.errorbar(rows["f_L_mean"], rows["g_dem_mean"], yerr=rows["g_dem_std"], fmt="o", ms=4, mfc="none",
                    color="tab:blue", capsize=2, label="DEM mean +- std")
        g, source = paper_g(ratio, grid, warn=lambda message: None)  # the table has logged it
        if np.isfinite(g).any():
            ax.plot(grid, g, "k-", label=f"model g(f_L) ({source})")
        ax.axhline(1.0, color="0.4", ls=":", lw=0.8)
        ax.set(xlabel="$f_L$", xlim=(0, 1), title=f"r = {ratio:g}")
        ax.legend(fontsize=7, loc="lower center")
    axes[0][0].set_ylabel(r"$g_{DEM} = \phi / (\phi_{max} - \beta I)$")
    fig.suptitle("Solids fraction of the mixture: DEM bulk bins late in each run against g(f_L)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(profile_paths, scenes, size_ratios, rheology_csv, out_csv, out_png, late_from, margin_d, margin_large,
         f_L_bins):
    fit = pd.read_csv(rheology_csv).set_index("parameter")["fitted"]
    phi_max, beta = float(fit["phi_max"]), float(fit["beta"])
    logging.info("phi_max = %.4g, beta = %.4g (rheology_fit.csv); windows t >= %g t_last", phi_max, beta, late_from)
    points = []
    for path, scene, ratio in zip(profile_paths, scenes, size_ratios):
        margin = bulk_margin(ratio, margin_d, margin_large)
        bins = late_bulk_bins(pd.read_csv(path), late_from, margin)
        logging.info("%s (r = %g): %d bulk (t, y) bins, margin %g d", scene, ratio, len(bins), margin)
        points.append(bins.assign(scene=scene, size_ratio=ratio, g_dem=g_dem(bins, phi_max, beta)))
    points = pd.concat(points, ignore_index=True)
    table = binned_g(points, f_L_bins)
    table.to_csv(out_csv, index=False, float_format="%.6g")
    figure(points, table, out_png)


if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    params = snakemake.params
    main(snakemake.input.profiles, params.scenes, params.size_ratios, snakemake.input.rheology,
         snakemake.output.table, snakemake.output.figure, params.late_from, params.margin_d, params.margin_large,
         params.f_L_bins)
