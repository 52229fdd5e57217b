"""DEM error against run time: what a smaller periodic box costs in accuracy (workflow rule
dem_box_size, <results>/validation/dem_box_size.csv and .png; results/box_study/ in its config).

One scene's DEM at several box sizes L x L, all read up to a common time t_max. For each box:

    error_q(L)   the difference of its run from the reference run (the largest box), in the
                 validation norms of chute_workflow.comparison (ycom: RMS over t / h; f_L: RMS
                 over (t, y) bins; v_x: RMS over (t, y) / max v_x), the reference scored as
                 the report scores the model;
    noise_q(L)   the seed-to-seed noise of one run where the box has a second seed: the RMS
                 difference of the two seeds over sqrt 2 (as results/validation/dem_noise.csv);
    f_L noise by averaging window W: the two seeds' f_L profiles, each averaged over
                 consecutive blocks of W time units, RMS difference over sqrt 2: how long a
                 window a profile needs for a given noise;
    cpu_s        the run's CPU seconds to t_max (its record's CPU seconds times t_max / t_end:
                 the cost per time unit of a segregating layer is close to constant), not
                 LAMMPS's loop time, which is wall time and grows when the machine is busy.

The error of a box holds its own seed noise and the reference's: two runs that differ by noise
alone differ by about sqrt(2) sigma, the limit `recommended_box` judges against (column
`recommended`), and the uncertainty of each error (`<q>_error_uncertainty`): sqrt(2) x the box's
own seed noise, or that of the largest seeded box for a larger box without a second seed (an
upper bound either way: the larger reference box is the quieter of the two runs).

What the reference box costs to its steady state: its CPU seconds per time unit (to t_max) times
the time the model, on the reference scene with its closures, takes to settle (t_steady_model:
chute_core.steady.settling_time of a model run long enough to be steady). The model, not DEM,
because no DEM run of this layer reaches its steady state; the DEM cost per time unit of a
segregating layer is close to constant, so the estimate scales.
"""
from __future__ import annotations

import json
import logging
import math
from pathlib import Path

import numpy as np
import pandas as pd

from chute_core.steady import settling_time
from chute_workflow import comparison

QUANTITIES = ("ycom_L", "ycom_S", "f_L_profile", "v_x_profile")
WINDOWS = (2.0, 10.0, 50.0, 100.0)  # averaging windows of the f_L noise, time units
STEADY_T_END = 20000.0  # the model run that finds t_steady: a 24 d layer at r = 1.5 settles by t ~ 3300


def up_to(frame: pd.DataFrame, t_max: float) -> pd.DataFrame:
    return frame[frame["t"] <= t_max + 1e-9]


def run_cost(run_json, t_max: float) -> tuple[float, int]:
    """(CPU seconds to t_max, spheres) from a DEM run record."""
    run = json.loads(Path(run_json).read_text())
    cpu = comparison.dem_cpu_seconds(run)
    return cpu * min(1.0, t_max / float(run["t_end"])), int(run.get("n_small", 0) + run.get("n_large", 0))


def difference(profiles, series, reference_profiles, reference_series) -> dict:
    """Per quantity, the RMS difference of one run from another in the validation norms."""
    found = comparison.errors(profiles, series, reference_profiles, reference_series,
                              comparison.layer_height(reference_profiles))
    return {q: found[q][0] for q in QUANTITIES}


def block_means(profiles: pd.DataFrame, window: float) -> pd.DataFrame:
    """f_L per (block of `window` time units, y): the mean over the windows in each block."""
    block = np.floor((profiles["t"].to_numpy() - 1e-9) / window)
    return profiles.assign(block=block).groupby(["block", "y"], as_index=False)["f_L"].mean()


def seed_noise_of_window_means(profiles_a: pd.DataFrame, profiles_b: pd.DataFrame, window: float) -> float:
    """Seed-to-seed f_L noise of profiles averaged over `window`: RMS over (block, y) of the
    difference of two seeds' block means, over sqrt 2 (bins of both seeds only)."""
    joined = block_means(profiles_a, window).merge(block_means(profiles_b, window), on=["block", "y"])
    values = (joined["f_L_x"] - joined["f_L_y"]).to_numpy()
    values = values[np.isfinite(values)]
    return float(np.sqrt(np.mean(values ** 2)) / math.sqrt(2.0)) if values.size else math.nan


def study(boxes: list[dict], reference: str, t_max: float) -> pd.DataFrame:
    """One row per box. boxes: [{scene, box, profiles, timeseries, run, replica (or None):
    {profiles, timeseries}}]; reference: the scene every other is compared with."""
    read = {b["scene"]: (up_to(pd.read_csv(b["profiles"]), t_max), up_to(pd.read_csv(b["timeseries"]), t_max))
            for b in boxes}
    reference_profiles, reference_series = read[reference]
    rows = []
    for b in sorted(boxes, key=lambda b: b["box"]):
        profiles, series = read[b["scene"]]
        cpu, spheres = run_cost(b["run"], t_max)
        row = dict(box=b["box"], scene=b["scene"], spheres=spheres, cpu_s=cpu, t_max=t_max,
                   reference=b["scene"] == reference)
        errors = difference(profiles, series, reference_profiles, reference_series)
        row.update({f"{q}_error": (0.0 if b["scene"] == reference else v) for q, v in errors.items()})
        replica = b.get("replica")
        if replica:
            other = (up_to(pd.read_csv(replica["profiles"]), t_max), up_to(pd.read_csv(replica["timeseries"]), t_max))
            noise = difference(*other, profiles, series)
            row.update({f"{q}_seed_noise": v / math.sqrt(2.0) for q, v in noise.items()})
            row.update({f"f_L_seed_noise_window_{w:g}": seed_noise_of_window_means(profiles, other[0], w) for w in WINDOWS})
        else:
            row.update({f"{q}_seed_noise": math.nan for q in QUANTITIES})
            row.update({f"f_L_seed_noise_window_{w:g}": math.nan for w in WINDOWS})
        rows.append(row)
    return pd.DataFrame(rows)


def recommended_box(table: pd.DataFrame) -> tuple[float | None, str]:
    """The smallest box below the reference whose difference from it is within the noise of a
    difference of two runs, sqrt(2) sigma_q, in every quantity, with sigma_q the seed noise of
    the largest box that has a second seed (the reference, larger, is quieter: the test is the
    lenient one). Returns (box or None, the reason)."""
    seeded = table[table["ycom_L_seed_noise"].notna()]
    if seeded.empty:
        return None, "no box has a second seed: no noise to judge the differences against"
    noise_box = seeded.sort_values("box").iloc[-1]
    limit = {q: math.sqrt(2.0) * noise_box[f"{q}_seed_noise"] for q in QUANTITIES}
    for _, row in table[~table["reference"].astype(bool)].sort_values("box").iterrows():
        if all(row[f"{q}_error"] <= limit[q] for q in QUANTITIES):
            return float(row["box"]), (f"within sqrt(2) x the seed noise of the {noise_box['box']:g} d box "
                                       "in every quantity")
    return None, (f"no box below the reference is within sqrt(2) x the seed noise of the "
                  f"{noise_box['box']:g} d box in every quantity")


def with_recommendation(table: pd.DataFrame) -> tuple[pd.DataFrame, str]:
    """The table with column `recommended` (recommended_box's box), and the reason."""
    box, why = recommended_box(table)
    return table.assign(recommended=table["box"] == box), why


def model_settling_time(scene: dict) -> tuple[float, dict]:
    """(t_steady, the closure record) of the model on `scene` (its DEM section dropped), run to
    STEADY_T_END; NaN where even that run is not steady."""
    from continuum import solve  # the solver only where the study needs it

    model_scene = {key: value for key, value in scene.items() if key != "dem"}
    model_scene.update(t_end=STEADY_T_END, output_every=10.0)
    solution = solve(model_scene, warn=logging.warning)
    series, record = solution.timeseries, solution.record
    if not record["steady_state"]["steady"]:
        return math.nan, record["closures"]
    return settling_time(solution.times, series["ycom_L"], series["ycom_S"], float(scene["layer_height"])), \
        record["closures"]


def with_error_uncertainty(table: pd.DataFrame) -> pd.DataFrame:
    """Each box's error with its uncertainty, sqrt(2) sigma_q (see the module's docstring); zero
    for the reference, NaN below the smallest seeded box where the box has no seed of its own."""
    seeded = table[table["ycom_L_seed_noise"].notna()].sort_values("box")
    columns = {}
    for q in QUANTITIES:
        values = []
        for _, row in table.iterrows():
            noise = row[f"{q}_seed_noise"]
            if not np.isfinite(noise):
                larger_than = seeded[seeded["box"] < row["box"]]
                noise = larger_than[f"{q}_seed_noise"].iloc[-1] if len(larger_than) else math.nan
            values.append(0.0 if bool(row["reference"]) else math.sqrt(2.0) * noise)
        columns[f"{q}_error_uncertainty"] = values
    return table.assign(**columns)


def with_cost_to_steady(table: pd.DataFrame, t_steady: float) -> pd.DataFrame:
    """Each box's CPU seconds per time unit and to the model's t_steady."""
    per_time = table["cpu_s"] / table["t_max"]
    return table.assign(cpu_s_per_time_unit=per_time, t_steady_model=t_steady, cpu_s_to_steady=per_time * t_steady)


def figure(table: pd.DataFrame, path) -> None:
    """Error (filled), seed noise (open) and the noise of a difference (dotted) of each quantity
    against CPU seconds, log axes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    others = table[~table["reference"].astype(bool)]
    fig, axes = plt.subplots(1, len(QUANTITIES), figsize=(4 * len(QUANTITIES), 3.6), constrained_layout=True)
    for ax, q in zip(axes, QUANTITIES):
        ax.loglog(others["cpu_s"], others[f"{q}_error"], "o-", label="difference from the largest box")
        if f"{q}_error_uncertainty" in others:
            ax.loglog(others["cpu_s"], others[f"{q}_error_uncertainty"], ":", color="grey",
                      label="sqrt(2) x seed noise: a difference of noise alone")
        noisy = table[table[f"{q}_seed_noise"].notna()]
        ax.loglog(noisy["cpu_s"], noisy[f"{q}_seed_noise"], "s--", mfc="none", label="seed-to-seed noise")
        for _, row in others.iterrows():
            ax.annotate(f"{row['box']:g} d", (row["cpu_s"], row[f"{q}_error"]), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
        ax.set(xlabel="DEM CPU s to t_max", title=comparison.NORMS.get(q, q), ylabel=q)
        # plain numbers at 1, 2 and 5 of each decade: the range is about one decade
        ax.xaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda value, _: f"{value:g}"))
        ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    axes[0].legend(fontsize=7)
    fig.suptitle(f"DEM box size: t <= {table['t_max'].iloc[0]:g}, reference {table.loc[table['reference'], 'box'].iloc[0]:g} d box")
    fig.savefig(path, dpi=120)
    plt.close(fig)
