"""The paper-style summary of the validation: ycom / h against t for every size ratio, one
panel each, both species; DEM as symbols with its noise band, the model as lines.

One scene per size ratio: the large-near-base mixture closest to f_L^T = 0.5 among the paper's
scenes of the config (the rule picks them). h is the DEM layer height (the norm of the ycom
errors). The band is DEM's seed-to-seed noise where the config measured it (dem_noise.csv,
already in units of h, applied to every scene as an estimate), else its window-to-window noise.
"""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from chute_workflow.comparison import base_offset, layer_height, model_in_dem_coordinates, window_noise  # noqa: E402

COLOURS = {"L": "tab:blue", "S": "tab:olive"}  # as in the per-scene figures


def seed_noise(dem_noise_csv) -> dict:
    """ycom_L, ycom_S -> the seed-to-seed DEM noise in units of h (mean over measured pairs)."""
    if not dem_noise_csv:
        return {}
    table = pd.read_csv(dem_noise_csv)
    table = table[table["quantity"].isin(["ycom_L", "ycom_S"])]
    return table.groupby("quantity")["dem_noise"].mean().to_dict()


def panel(ax, name, size_ratio, dem, model, height, noise):
    """One size ratio: both species' ycom / h, DEM symbols and band, model lines."""
    every = max(1, len(dem) // 40)  # about 40 symbols per species, so the lines stay visible
    for species in ("L", "S"):
        column, colour = f"ycom_{species}", COLOURS[species]
        values = dem[column] / height
        band = noise.get(column)
        if band is None or not math.isfinite(band):
            band = window_noise(values.to_numpy())
        ax.fill_between(dem["t"], values - band, values + band, color=colour, alpha=0.2, lw=0)
        ax.plot(dem["t"][::every], values[::every], "o", ms=3, mfc="none", color=colour)
        ax.plot(model["t"], model[column] / height, "-", color=colour, lw=1.4)
    ax.set_title(f"r = {size_ratio:g}  ({name})", fontsize=8)
    ax.set_xlabel(r"$t$ / $(d/g)^{1/2}$")


def figure(rows: list[dict], noise: dict, path: str) -> None:
    """rows: per size ratio, name, size_ratio and the DEM and model tables (ycom in d)."""
    fig, axes = plt.subplots(1, len(rows), figsize=(2.9 * len(rows) + 1.6, 3.4), sharey=True, squeeze=False)
    for ax, row in zip(axes[0], rows):
        panel(ax, row["name"], row["size_ratio"], row["dem"], row["model"], row["height"], noise)
    axes[0][0].set_ylabel(r"$y_{com}$ / $h$")
    handles = [plt.Line2D([], [], color=COLOURS["L"], lw=6, alpha=0.5, label="large"),
               plt.Line2D([], [], color=COLOURS["S"], lw=6, alpha=0.5, label="small"),
               plt.Line2D([], [], color="k", marker="o", mfc="none", ls="none", label="DEM (band: its noise)"),
               plt.Line2D([], [], color="k", lw=1.4, label="model (two-way)")]
    axes[0][-1].legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.03, 1), borderaxespad=0)
    fig.suptitle("Species centre of mass against time, every size ratio: DEM and the model", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)


def load_rows(names, size_ratios, dem_series, dem_profiles, model_series, alignments) -> list[dict]:
    rows = []
    for name, ratio, dem_ts, dem_prof, model_ts, alignment in zip(names, size_ratios, dem_series, dem_profiles,
                                                                 model_series, alignments):
        model = model_in_dem_coordinates(pd.read_csv(model_ts), base_offset(alignment), ["ycom_L", "ycom_S"])
        rows.append({"name": name, "size_ratio": float(ratio), "dem": pd.read_csv(dem_ts), "model": model,
                     "height": layer_height(pd.read_csv(dem_prof))})
    return sorted(rows, key=lambda row: row["size_ratio"])


if __name__ == "__main__":
    smk = snakemake  # noqa: F821
    rows = load_rows(smk.params.scenes, smk.params.size_ratios, smk.input.dem_timeseries, smk.input.dem_profiles,
                     smk.input.model_timeseries, smk.input.alignment)
    figure(rows, seed_noise(smk.input.get("dem_noise")), smk.output[0])
