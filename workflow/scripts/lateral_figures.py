"""Rule lateral_figures: maps of f_L across and along the flow at early times, and the
lateral-structure index against time (lammps_inputs/lateral.py defines both)."""
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

PANEL_TIMES = (0.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 300.0)  # the nearest map time to each
INDEX_STYLES = {"index": ("k", "-", "square columns of about 2 d_L"),
                "index_span": ("tab:red", "--", "slabs across the flow (structure in the span)"),
                "index_flow": ("tab:blue", ":", "slabs along the flow (structure in x)")}


def panel_times(available: np.ndarray) -> list[float]:
    picked = [available[np.argmin(np.abs(available - t))] for t in PANEL_TIMES if t <= available.max() + 1e-9]
    return sorted(set(float(t) for t in picked))


def grid(frame: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    s_values, y_values = np.sort(frame["s"].unique()), np.sort(frame["y"].unique())
    table = frame.pivot(index="y", columns="s", values="f_L").reindex(index=y_values, columns=s_values)
    return s_values, y_values, table.to_numpy()


def maps_figure(maps: pd.DataFrame, scene: str, path: str) -> None:
    times = panel_times(np.sort(maps["t"].unique()))
    planes = (("span", "across the flow: $s$ / $d$"), ("flow", "along the flow: $x$ / $d$"))
    fig, axes = plt.subplots(2, len(times), figsize=(1.9 * len(times) + 1.2, 6.4), sharey=True, squeeze=False)
    image = None
    occupied = maps.loc[maps["phi"] > 0, "y"]
    top = float(occupied.max()) + 1.0 if len(occupied) else None  # the highest cell any sphere reached
    for row, (plane, xlabel) in enumerate(planes):
        for col, t in enumerate(times):
            ax = axes[row, col]
            s, y, f_large = grid(maps[(maps["plane"] == plane) & (np.abs(maps["t"] - t) < 1e-6)])
            step = s[1] - s[0] if len(s) > 1 else 1.0
            extent = (0.0, s[-1] + step / 2, 0.0, y[-1] + (y[1] - y[0]) / 2)
            image = ax.imshow(np.ma.masked_invalid(f_large), origin="lower", extent=extent, vmin=0, vmax=1,
                              cmap="coolwarm", aspect="equal", interpolation="nearest")
            if top is not None:
                ax.set_ylim(0.0, top)
            ax.set_title(f"t = {t:g}", fontsize=8)
            ax.set_xlabel(xlabel if col == 0 else "", fontsize=7)
            ax.tick_params(labelsize=6)
        axes[row, 0].set_ylabel("$y$ / $d$")
    fig.colorbar(image, ax=axes, shrink=0.8, label="$f_L$ (blank: no spheres)")
    fig.suptitle(f"{scene}: large-species fraction in the planes across (top) and along (bottom) the flow",
                 fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def index_figure(index: pd.DataFrame, run: dict, scene: str, path: str) -> None:
    fig, ax = plt.subplots(figsize=(6.2, 3.6))
    for column, (colour, style, label) in INDEX_STYLES.items():
        ax.plot(index["t"], index[column], style, color=colour, lw=1.1, label=label)
    ax.axhline(1.0, color="grey", lw=0.8)
    ax.text(index["t"].max(), 1.0, "random placement ", ha="right", va="bottom", fontsize=7, color="grey")
    ax.set_xlabel(r"$t$ / $(d/g)^{1/2}$")
    ax.set_ylabel("lateral-structure index")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
    box = run.get("box", ["?", "?"])
    ax.set_title(f"{scene} (box {box[0]:g} d x {box[1]:g} d)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(scene: str, inputs: dict, outputs: dict) -> None:
    maps_figure(pd.read_csv(inputs["maps"]), scene, outputs["lateral_maps"])
    index_figure(pd.read_csv(inputs["index"]), json.loads(Path(inputs["run"]).read_text()), scene,
                 outputs["lateral_index"])


if __name__ == "__main__":
    main(snakemake.wildcards.scene, dict(snakemake.input.items()), dict(snakemake.output.items()))
