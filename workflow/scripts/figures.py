"""Per-scene figures in the style of the paper: DEM as symbols, the continuum model as lines
(two-way solid, one-way dashed); the same colour for the same species or time everywhere.
Heights are DEM heights (y = 0 at the mean top of the bumpy base)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import ticker  # noqa: E402
import pandas as pd  # noqa: E402

from chute_workflow.comparison import base_offset, model_in_dem_coordinates, window_noise  # noqa: E402

SPECIES_COLOURS = {"L": "tab:blue", "S": "tab:olive"}  # large blue, small olive (captions say so)
MODEL_STYLES = {"continuum": ("-", "model (two-way)"), "continuum_oneway": ("--", "model (one-way, DEM v_x)")}
LABELS = {"f_L": r"$f_L$", "v_x": r"$v_x$ / $(gd)^{1/2}$", "I": r"$I$",
          "tau": r"$|\tau_{yx}|$ / $(mg/d^2)$", "y": r"$y$ / $d$"}


def load(files: dict, part: str) -> dict:
    """Each source's table, model heights moved into DEM coordinates (comparison.base_alignment)."""
    tables = {}
    for source in ("dem", *MODEL_STYLES):
        if f"{source}_{part}" not in files:
            continue
        table = pd.read_csv(files[f"{source}_{part}"])
        if source != "dem":
            offset = base_offset(files.get("alignment"))
            table = model_in_dem_coordinates(table, offset, ["y", "ycom_L", "ycom_S"])
        tables[source] = table
    return tables


def pick_times(profiles: dict, count: int) -> np.ndarray:
    """Times shared by the sources, spread roughly evenly in sqrt(t) (segregation is fast early)."""
    sets = [set(np.round(frame["t"].unique(), 6)) for frame in profiles.values()]
    common = np.array(sorted(set.intersection(*sets))) if sets else np.array([])
    common = common[common > 0] if (common > 0).any() else common
    if len(common) <= count:
        return common
    targets = np.linspace(np.sqrt(common[0]), np.sqrt(common[-1]), count) ** 2
    return np.unique([common[np.argmin(np.abs(common - t))] for t in targets])


def profile_axes(ax, profiles, column, times):
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(times)))
    for t, colour in zip(times, colours):
        for source, frame in profiles.items():
            at = frame[np.isclose(frame["t"], t, atol=1e-6)].dropna(subset=[column])
            # the time legend names DEM's symbols, or the model's lines where there is no DEM
            label = f"t = {t:g}" if source == next(iter(profiles)) else None
            if source == "dem":
                ax.plot(at[column], at["y"], "o", ms=3.5, mfc="none", color=colour, label=label)
            else:
                ax.plot(at[column], at["y"], MODEL_STYLES[source][0], color=colour, lw=1.3, label=label)
    ax.set_xlabel(LABELS[column])
    ax.set_ylabel(LABELS["y"])


def source_legend(ax, profiles):
    handles = [plt.Line2D([], [], color="k", marker="o", ls="none", mfc="none", label="DEM")] if "dem" in profiles else []
    handles += [plt.Line2D([], [], color="k", ls=MODEL_STYLES[s][0], label=MODEL_STYLES[s][1])
                for s in profiles if s in MODEL_STYLES]
    return handles


def legends_outside(ax, profiles, times_legend=True):
    """Time and source legends to the right of the axes, where they cover no DEM point."""
    if times_legend and ax.get_legend_handles_labels()[0]:
        first = ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1), title="time",
                          title_fontsize=7, borderaxespad=0)
        ax.add_artist(first)
    ax.legend(handles=source_legend(ax, profiles), fontsize=7, loc="lower left", bbox_to_anchor=(1.02, 0),
              borderaxespad=0)


def save(fig, path):
    fig.savefig(path, dpi=130, bbox_inches="tight")  # "tight" keeps the outside legends
    plt.close(fig)


def profile_figure(profiles, column, times, path, title):
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    profile_axes(ax, profiles, column, times)
    legends_outside(ax, profiles)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    save(fig, path)


def log_axis(axis, low, high):
    """Few labels in plain numbers, none overlapping on a narrow panel: at 1 and 3 of each
    decade over a wide range, at three round values over a range of less than a decade
    (where matplotlib would label every minor tick in long powers of ten)."""
    if high > 10 * low:
        axis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 3.0), numticks=12))
    else:
        axis.set_major_locator(ticker.MaxNLocator(nbins=3))
    axis.set_major_formatter(ticker.FuncFormatter(lambda value, _: f"{value:.3g}"))
    axis.set_minor_formatter(ticker.NullFormatter())


def noise_band(values: pd.Series) -> np.ndarray:
    noise = window_noise(values.to_numpy())
    return np.full(len(values), noise if np.isfinite(noise) else 0.0)


def series_figure(series, columns, path, title, ylabel, replicas=()):
    """DEM symbols with their window-noise band, model lines; replicas (other DEM seeds of the
    scene, where the config has them) as crosses: their spread is the seed-to-seed noise."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    # a species no source has (the absent one of a monodisperse scene) gets no entry at all
    columns = [c for c in columns if any(frame[c[0]].notna().any() for frame in series.values())]
    for column, colour, name in columns:
        for replica in replicas:
            ax.plot(replica["t"], replica[column], "x", ms=3, color=colour, alpha=0.6, label=f"{name} DEM, other seed")
        for source, frame in series.items():
            if source == "dem":
                ax.plot(frame["t"], frame[column], "o", ms=3, mfc="none", color=colour, label=f"{name} DEM")
                band = noise_band(frame[column])
                ax.fill_between(frame["t"], frame[column] - band, frame[column] + band, color=colour,
                                alpha=0.15, lw=0)
            else:
                style, label = MODEL_STYLES[source]
                ax.plot(frame["t"], frame[column], style, color=colour, lw=1.4, label=f"{name} {label}")
    ax.set_xlabel(r"$t$ / $(d/g)^{1/2}$")
    ax.set_ylabel(ylabel)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1), borderaxespad=0)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    save(fig, path)


def main(scene, files, outputs, figure_times):
    profiles, series = load(files, "profiles"), load(files, "timeseries")
    times = pick_times(profiles, figure_times)
    if "f_L_profiles" in outputs:  # a mixture: one species has neither f_L nor a second ycom
        profile_figure(profiles, "f_L", times, outputs["f_L_profiles"], f"{scene}: large-species fraction")
    profile_figure(profiles, "v_x", times, outputs["v_x_profiles"], f"{scene}: velocity")
    replicas = [pd.read_csv(path) for path in files.get("replica_timeseries") or []]
    if "ycom" in outputs:
        series_figure(series, [("ycom_L", SPECIES_COLOURS["L"], "large"), ("ycom_S", SPECIES_COLOURS["S"], "small")],
                      outputs["ycom"], f"{scene}: species centre of mass", r"$y_{com}$ / $d$", replicas)
    series_figure(series, [("v_avg", "k", "")], outputs["v_avg"], f"{scene}: depth-averaged velocity",
                  r"$v_{avg}$ / $(gd)^{1/2}$")
    fig, axes = plt.subplots(1, 2, figsize=(8.6, 4), sharey=True)
    late = times[-2:] if len(times) >= 2 else times
    for ax, column in zip(axes, ("I", "tau")):
        profile_axes(ax, profiles, column, late)
    axes[0].set_xscale("log")
    log_axis(axes[0].xaxis, *axes[0].get_xlim())
    axes[1].set_ylabel("")
    legends_outside(axes[1], profiles)
    fig.suptitle(f"{scene}: inertial number and shear stress", fontsize=9)
    fig.tight_layout()
    save(fig, outputs["I_tau_profiles"])


if __name__ == "__main__":
    files = {key: value for key, value in snakemake.input.items()}
    main(snakemake.wildcards.scene, files, dict(snakemake.output.items()), snakemake.params.figure_times)
