"""Per-scene figures in the style of the paper: DEM as symbols, the continuum model as lines
(two-way solid, one-way dashed); the same colour for the same species or time everywhere.
Heights are DEM heights (y = 0 at the mean top of the bumpy base)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import patches, ticker  # noqa: E402
import pandas as pd  # noqa: E402

from chute_workflow.comparison import base_offset, model_in_dem_coordinates, window_noise  # noqa: E402
from chute_workflow.model_band import HATCH, read_in_dem_coordinates  # noqa: E402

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


def shared_times(profiles: dict) -> np.ndarray:
    sets = [set(np.round(frame["t"].unique(), 6)) for frame in profiles.values()]
    return np.array(sorted(set.intersection(*sets))) if sets else np.array([])


def pick_times(profiles: dict, count: int) -> np.ndarray:
    """Times shared by the sources, spread roughly evenly in sqrt(t) (segregation is fast early)."""
    common = shared_times(profiles)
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


def source_legend(ax, profiles, seeds=1):
    handles = [plt.Line2D([], [], color="k", marker="o", ls="none", mfc="none", label="DEM")] if "dem" in profiles else []
    handles += [plt.Line2D([], [], color="k", ls=MODEL_STYLES[s][0], label=MODEL_STYLES[s][1])
                for s in profiles if s in MODEL_STYLES]
    if seeds > 1:
        handles.append(patches.Patch(color="k", alpha=0.3, lw=0, label=f"DEM min–max of {seeds} seeds"))
    return handles


def legends_outside(ax, profiles, times_legend=True, seeds=1):
    """Time and source legends to the right of the axes, where they cover no DEM point."""
    if times_legend and ax.get_legend_handles_labels()[0]:
        first = ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1), title="time",
                          title_fontsize=7, borderaxespad=0)
        ax.add_artist(first)
    ax.legend(handles=source_legend(ax, profiles, seeds), fontsize=7, loc="lower left", bbox_to_anchor=(1.02, 0),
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


def long_window(t: float, first: float, last: float) -> tuple:
    """The span the long-window panel averages over around figure time t: t +- 10 % of the run,
    at least t +- 10 (a 20-time-unit window), clipped to [first, last], the times every source
    has, so DEM, model and seeds are averaged over the same span. Runs start at t = 0, so the
    run length is last."""
    half = max(0.1 * last, 10.0)
    return max(t - half, first), min(t + half, last)


def window_mean(frame: pd.DataFrame, column: str, window: tuple, heights: np.ndarray) -> np.ndarray:
    """Mean over the output times in window of a column's profile at heights, each time
    interpolated linearly in y and NaN outside its own layer, so a height near the surface is
    averaged over the times that reach it."""
    start, end = window
    inside = frame[frame["t"].between(start - 1e-6, end + 1e-6)].dropna(subset=[column]).sort_values("y")
    rows = [np.interp(heights, at["y"], at[column], left=np.nan, right=np.nan) for _, at in inside.groupby("t")]
    return pd.DataFrame(rows, columns=range(len(heights))).mean().to_numpy()


def seed_band(means) -> tuple:
    """Lowest and highest of the seeds' window means at each height; NaN where a seed has none,
    so the band is drawn only where every seed measures."""
    stacked = np.vstack(means)
    return stacked.min(axis=0), stacked.max(axis=0)


def long_window_axes(ax, profiles, replicas, column, times):
    """Each source's profile averaged over the long window around each figure time
    (long_window), at the DEM bin centres; with replicas, the band between the DEM seeds."""
    span = shared_times(profiles)
    heights = np.sort(profiles["dem"]["y"].unique())
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(times)))
    for t, colour in zip(times, colours):
        window = long_window(t, span[0], span[-1])
        label = f"t = {t:g} (mean {window[0]:g}–{window[1]:g})"
        means = {source: window_mean(frame, column, window, heights) for source, frame in profiles.items()}
        for source, mean in means.items():
            if source == "dem":
                ax.plot(mean, heights, "o", ms=3.5, mfc="none", color=colour, label=label)
            else:
                ax.plot(mean, heights, MODEL_STYLES[source][0], color=colour, lw=1.3)
        if replicas:
            low, high = seed_band([means["dem"], *(window_mean(f, column, window, heights) for f in replicas)])
            ax.fill_betweenx(heights, low, high, color=colour, alpha=0.3, lw=0)
    ax.set_xlabel(LABELS[column])


def f_L_figure(profiles, replicas, times, path, title):
    """f_L at the output times and, where there is DEM, beside it the same times averaged over a
    long window: one 2-time-unit DEM window is too noisy to compare the model's shape with by eye."""
    if "dem" not in profiles:
        profile_figure(profiles, "f_L", times, path, title)
        return
    fig, (outputs, means) = plt.subplots(1, 2, figsize=(9.8, 4.4), sharey=True)
    profile_axes(outputs, profiles, "f_L", times)
    outputs.set_title("at the output times (2-time-unit windows)", fontsize=8)
    long_window_axes(means, profiles, replicas, "f_L", times)
    band = f"; band: min–max of {1 + len(replicas)} DEM seeds" if replicas else ""
    means.set_title(f"mean over t ± max(10 % of run, 10), clipped to the run{band}", fontsize=8)
    legends_outside(means, profiles, seeds=1 + len(replicas))
    fig.suptitle(title, fontsize=9)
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


def model_band(files: dict):
    """The two-way model's ycom band from its constants' jackknife (rule model_band), in DEM
    coordinates like the model line; None where the run has none."""
    if "model_band" not in files:
        return None
    return read_in_dem_coordinates(files["model_band"], base_offset(files.get("alignment")))


def series_figure(series, columns, path, title, ylabel, replicas=(), band=None):
    """DEM symbols with their window-noise band, model lines; replicas (other DEM seeds of the
    scene, where the config has them) as crosses: their spread is the seed-to-seed noise; the
    two-way model's band from its constants' uncertainty (model_band), hatched, where given."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    # a species no source has (the absent one of a monodisperse scene) gets no entry at all
    columns = [c for c in columns if any(frame[c[0]].notna().any() for frame in series.values())]
    for column, colour, name in columns:
        for replica in replicas:
            ax.plot(replica["t"], replica[column], "x", ms=3, color=colour, alpha=0.6, label=f"{name} DEM, other seed")
        for source, frame in series.items():
            if source == "dem":
                ax.plot(frame["t"], frame[column], "o", ms=3, mfc="none", color=colour, label=f"{name} DEM")
                noise = noise_band(frame[column])
                ax.fill_between(frame["t"], frame[column] - noise, frame[column] + noise, color=colour,
                                alpha=0.15, lw=0)
            else:
                style, label = MODEL_STYLES[source]
                ax.plot(frame["t"], frame[column], style, color=colour, lw=1.4, label=f"{name} {label}")
                if source == "continuum" and band is not None:
                    ax.fill_between(band["t"], band[f"{column}_low"], band[f"{column}_high"], edgecolor=colour,
                                    label=f"{name} model, constants +- jackknife", **HATCH)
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
        replica_profiles = [pd.read_csv(path) for path in files.get("replica_profiles") or []]
        f_L_figure(profiles, replica_profiles, times, outputs["f_L_profiles"], f"{scene}: large-species fraction")
    profile_figure(profiles, "v_x", times, outputs["v_x_profiles"], f"{scene}: velocity")
    replicas = [pd.read_csv(path) for path in files.get("replica_timeseries") or []]
    if "ycom" in outputs:
        series_figure(series, [("ycom_L", SPECIES_COLOURS["L"], "large"), ("ycom_S", SPECIES_COLOURS["S"], "small")],
                      outputs["ycom"], f"{scene}: species centre of mass", r"$y_{com}$ / $d$", replicas,
                      model_band(files))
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
