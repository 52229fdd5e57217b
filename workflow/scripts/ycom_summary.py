"""The paper-style summary of the validation: ycom / h against t for every size ratio, one
panel each, both species; DEM as symbols with its noise band, the model as lines.

One scene per size ratio: the large-near-base mixture closest to f_L^T = 0.5 among the paper's
scenes of the config (the rule picks them). h is the DEM layer height (the norm of the ycom
errors). DEM's band is the scene's DEM uncertainty from the validation table: its seed noise and
finite-size error combined (ycom_dem_band), else its seed noise, else its window-to-window noise,
in units of h, the worse species' for both. The model's band (hatched), where the run has it, is
its ycom over the jackknife of its fitted constants (rule model_band).
"""

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from chute_workflow.comparison import base_offset, layer_height, model_in_dem_coordinates, window_noise  # noqa: E402
from chute_workflow.model_band import HATCH, read_in_dem_coordinates  # noqa: E402

COLOURS = {"L": "tab:blue", "S": "tab:olive"}  # as in the per-scene figures


def dem_bands(validation_table_csv) -> dict:
    """scene -> DEM's ycom uncertainty in units of h (the validation table's ycom_dem_band, else
    its ycom_seed_noise); scenes with neither are left out."""
    table = pd.read_csv(validation_table_csv).set_index("scene")
    bands = table["ycom_dem_band"] if "ycom_dem_band" in table else pd.Series(np.nan, index=table.index)
    bands = bands.fillna(table["ycom_seed_noise"])
    return bands.dropna().to_dict()


def panel(ax, name, size_ratio, dem, model, height, band, model_band=None):
    """One size ratio: both species' ycom / h, DEM symbols and band, model lines and band."""
    every = max(1, len(dem) // 40)  # about 40 symbols per species, so the lines stay visible
    for species in ("L", "S"):
        column, colour = f"ycom_{species}", COLOURS[species]
        values = dem[column] / height
        width = band if band is not None and math.isfinite(band) else window_noise(values.to_numpy())
        ax.fill_between(dem["t"], values - width, values + width, color=colour, alpha=0.2, lw=0)
        ax.plot(dem["t"][::every], values[::every], "o", ms=3, mfc="none", color=colour)
        ax.plot(model["t"], model[column] / height, "-", color=colour, lw=1.4)
        if model_band is not None:
            ax.fill_between(model_band["t"], model_band[f"{column}_low"] / height, model_band[f"{column}_high"] / height,
                            edgecolor=colour, **HATCH)
    ax.set_title(f"r = {size_ratio:g}  ({name})", fontsize=8)
    ax.set_xlabel(r"$t$ / $(d/g)^{1/2}$")


def figure(rows: list[dict], bands: dict, path: str) -> None:
    """rows: per size ratio, name, size_ratio, the DEM and model tables (ycom in d) and the
    model's band (or None); bands: scene -> DEM's ycom band in units of h."""
    fig, axes = plt.subplots(1, len(rows), figsize=(2.9 * len(rows) + 1.6, 3.4), sharey=True, squeeze=False)
    for ax, row in zip(axes[0], rows):
        panel(ax, row["name"], row["size_ratio"], row["dem"], row["model"], row["height"], bands.get(row["name"]),
              row.get("model_band"))
    axes[0][0].set_ylabel(r"$y_{com}$ / $h$")
    handles = [plt.Line2D([], [], color=COLOURS["L"], lw=6, alpha=0.5, label="large"),
               plt.Line2D([], [], color=COLOURS["S"], lw=6, alpha=0.5, label="small"),
               plt.Line2D([], [], color="k", marker="o", mfc="none", ls="none",
                          label="DEM (band: seed noise and box-size error)"),
               plt.Line2D([], [], color="k", lw=1.4, label="model (two-way; hatched: its constants' jackknife)")]
    axes[0][-1].legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.03, 1), borderaxespad=0)
    fig.suptitle("Species centre of mass against time, every size ratio: DEM and the model", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)


def load_rows(names, size_ratios, dem_series, dem_profiles, model_series, alignments, model_bands=()) -> list[dict]:
    """One row per scene; model_bands: the model band files, each under its scene's results folder."""
    band_of = {Path(path).parent.parent.name: path for path in model_bands}
    rows = []
    for name, ratio, dem_ts, dem_prof, model_ts, alignment in zip(names, size_ratios, dem_series, dem_profiles,
                                                                 model_series, alignments):
        offset = base_offset(alignment)
        model = model_in_dem_coordinates(pd.read_csv(model_ts), offset, ["ycom_L", "ycom_S"])
        band = read_in_dem_coordinates(band_of[name], offset) if name in band_of else None
        rows.append({"name": name, "size_ratio": float(ratio), "dem": pd.read_csv(dem_ts), "model": model,
                     "height": layer_height(pd.read_csv(dem_prof)), "model_band": band})
    return sorted(rows, key=lambda row: row["size_ratio"])


if __name__ == "__main__":
    smk = snakemake  # noqa: F821
    rows = load_rows(smk.params.scenes, smk.params.size_ratios, smk.input.dem_timeseries, smk.input.dem_profiles,
                     smk.input.model_timeseries, smk.input.alignment, smk.input.model_band)
    figure(rows, dem_bands(smk.input.validation_table), smk.output[0])
