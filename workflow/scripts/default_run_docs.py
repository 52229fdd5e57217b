"""The README's default-run numbers and figures, written from the results (target `docs`).

    snakemake docs --cores 2      # after (or as part of) the default run

writes into docs/default_run/:
    summary.csv   per scene and model: spheres, cells, errors against DEM with DEM's noise
                  (v_avg too: the monodisperse check), surface velocities at the end, wall
                  times, DEM work (atom-steps) and speed, and the closure set each model run used, with its form, constants and
                  calibration date, from its run.json (a committed snapshot of the results)
    summary.md    that table as markdown, made from summary.csv alone (`render`), so a test can
                  check the committed page against the committed numbers
    *.png         copies of the run's figures that the README shows
Every file is written under a temporary name and renamed, so none is ever half-written.
"""

import json
import math
import os
import shutil
from pathlib import Path

import pandas as pd

HEADER = ("<!-- Written by `snakemake docs` (workflow/scripts/default_run_docs.py) from the "
          "results of the default run; do not edit by hand. -->")
COLUMNS = {  # summary.csv column -> (markdown heading, digits; None for text)
    "scene": ("scene", None),
    "model": ("model", None),
    "dem_atoms": ("DEM spheres", 0),
    "dem_box": ("DEM box (d)", None),
    "continuum_cells": ("model cells", 0),
    "ycom_L_error": ("ycom_L error (of h)", 4),
    "ycom_S_error": ("ycom_S error (of h)", 4),
    "ycom_dem_noise": ("DEM noise, ycom (of h)", 4),
    "f_L_profile_error": ("f_L profile error", 3),
    "v_x_profile_error": ("v_x profile error", 3),
    "v_avg_error": ("v_avg error (of max DEM v_avg)", 3),
    "dem_surface_v_x": ("DEM surface v_x at t_end", 2),
    "model_surface_v_x": ("model surface v_x at t_end", 2),
    "dem_wall_s": ("DEM wall s", 0),
    # what makes a DEM time travel: the work, and the speed this machine did it at
    "dem_atom_steps": ("DEM work (1e9 atom-steps)", 2),
    "dem_speed": ("DEM speed (M atom-steps/s per core)", 2),
    "continuum_wall_s": ("model wall s", 1),
    "closure_set": ("closure set", None),
    # the closure set's details: listed under the table, one line a set
    "closure_form": ("form", None),
    "closure_constants": ("constants", None),
    "closure_overrides": ("scene overrides", None),
    "calibration_date": ("calibrated", None),
}
CLOSURE_DETAILS = ("closure_form", "closure_constants", "closure_overrides", "calibration_date")
NOTES = """Errors: ycom as RMS over DEM output times divided by the DEM layer height h; the f_L and
v_x profiles as RMS over DEM (t, y) bins (v_x divided by DEM's largest v_x). DEM noise is the
window-to-window scatter of DEM in the same units (a lower bound). Surface v_x: the velocity of
the highest bin at the last output time, in (g d)^1/2. Wall times: Snakemake's benchmark of
each job on the machine that ran it; DEM work and speed scale a DEM time to another machine (work
over speed, per core). Empty: the scene has no such quantity (one species, no DEM)."""
V_AVG_NOTE = """v_avg: the depth-averaged velocity, RMS over DEM output times divided by DEM's largest v_avg."""


def surface_velocity(profiles_csv: Path) -> float:
    """v_x of the highest bin with a velocity at the last output time."""
    profiles = pd.read_csv(profiles_csv)
    last = profiles[profiles["t"] == profiles["t"].max()].dropna(subset=["v_x"])
    return float(last.sort_values("y")["v_x"].iloc[-1]) if len(last) else math.nan


def constants_text(values: dict) -> str:
    """Closure constants as one CSV cell: `a=0.0833 b=0.0396 ...`, sorted by name."""
    return " ".join(f"{name}={float(value):.6g}" for name, value in sorted(values.items()))


def parse_constants(text) -> dict[str, float]:
    """constants_text read back."""
    if not isinstance(text, str) or not text.strip():
        return {}
    return {name: float(value) for name, value in (item.split("=") for item in text.split())}


def closure_columns(record: dict | None) -> dict:
    """A model run's closure set (run.json `closures`): its name, form, constants, the scene's
    overrides and the date of the calibration it came from (empty for a set not calibrated)."""
    record = record or {}
    provenance = record.get("provenance") or {}
    return {"closure_set": record.get("set"), "closure_form": record.get("form"),
            "closure_constants": constants_text(record.get("values") or {}) or None,
            "closure_overrides": constants_text(record.get("overrides") or {}) or None,
            "calibration_date": (provenance.get("provenance") or {}).get("date")}


def dem_work(record: dict | None) -> dict:
    """A DEM run's atom-steps (in 1e9) and its speed in M atom-steps/s per
    core over the LAMMPS loops: the wall time on another machine is the work over its speed."""
    if not record or not record.get("atom_steps") or not record.get("lammps_loop_s"):
        return {"dem_atom_steps": math.nan, "dem_speed": math.nan}
    cores = int(record.get("mpi") or 1) * int(record.get("threads") or 1)
    return {"dem_atom_steps": record["atom_steps"] / 1e9,
            "dem_speed": record["atom_steps"] / (record["lammps_loop_s"] * cores) / 1e6}


def summary(metrics: pd.DataFrame, surface: dict[tuple[str, str], float],
            closures: dict[tuple[str, str], dict] | None = None, dem_runs: dict[str, dict] | None = None) -> pd.DataFrame:
    """One row per (scene, model) of metrics.csv; surface maps (scene, source) to surface v_x,
    closures (scene, model) to the `closures` record of that model run's run.json, dem_runs a
    scene to its DEM run.json."""
    rows = []
    for (scene, model), group in metrics.groupby(["scene", "model"], sort=False):
        by = group.set_index("quantity")
        error = lambda name: by["error"].get(name, math.nan)  # noqa: E731
        first = group.iloc[0]
        noise = [by["dem_noise"].get(q, math.nan) for q in ("ycom_L", "ycom_S")]
        rows.append({
            "scene": scene, "model": model, "dem_atoms": first.get("dem_atoms"), "dem_box": first.get("dem_box"),
            "continuum_cells": first.get("continuum_cells"),
            "ycom_L_error": error("ycom_L"), "ycom_S_error": error("ycom_S"),
            "ycom_dem_noise": max((n for n in noise if not pd.isna(n)), default=math.nan),
            "f_L_profile_error": error("f_L_profile"), "v_x_profile_error": error("v_x_profile"),
            "v_avg_error": error("v_avg"),
            "dem_surface_v_x": surface.get((scene, "dem"), math.nan),
            "model_surface_v_x": surface.get((scene, model), math.nan),
            "dem_wall_s": first.get("dem_wall_s"), "continuum_wall_s": first.get("continuum_wall_s"),
            **dem_work((dem_runs or {}).get(scene)),
            **closure_columns((closures or {}).get((scene, model))),
        })
    return pd.DataFrame(rows, columns=list(COLUMNS))


def cell(value, digits) -> str:
    if value is None or (not isinstance(value, str) and pd.isna(value)):
        return ""
    return str(value) if digits is None else f"{float(value):.{digits}f}"


def closure_lines(table: pd.DataFrame) -> list[str]:
    """Under the table: each closure set the model runs used, with its form, constants and
    calibration date, and the runs that used it (a table without closure columns: none)."""
    if "closure_set" not in table:
        return []
    details = [c for c in ("closure_set", *CLOSURE_DETAILS) if c in table]
    lines = []
    for key, group in table.dropna(subset=["closure_set"]).groupby(details, sort=False, dropna=False):
        entry = dict(zip(details, key))
        text = f"- `{entry['closure_set']}`"
        if not pd.isna(entry.get("closure_form")):
            text += f", form {entry['closure_form']}"
        constants = parse_constants(entry.get("closure_constants"))
        text += ": " + (", ".join(f"{name} = {value:g}" for name, value in constants.items()) if constants
                        else "the values of continuum/parameters.py")
        if not pd.isna(entry.get("calibration_date")):
            text += f"; calibrated {entry['calibration_date']}"
        overrides = parse_constants(entry.get("closure_overrides"))
        if overrides:
            text += "; the scene sets " + ", ".join(f"{name} = {value:g}" for name, value in overrides.items())
        runs = ", ".join(f"{row.scene} {row.model}" for row in group.itertuples())
        lines.append(f"{text} ({runs})")
    return ["", "Closure sets of the model runs (continuum/parameters.py; from each run's run.json):", "", *lines]


def render(table: pd.DataFrame) -> str:
    """summary.md from summary.csv's table: nothing but that table's numbers."""
    shown = [c for c in table.columns if c not in CLOSURE_DETAILS]
    heads = [COLUMNS[c][0] for c in shown]
    lines = [HEADER, "", "# The default run, as last committed", "",
             "| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for _, row in table.iterrows():
        lines.append("| " + " | ".join(cell(row[c], COLUMNS[c][1]) for c in shown) + " |")
    notes = NOTES + ("\n" + V_AVG_NOTE if "v_avg_error" in table else "")
    return "\n".join(lines + closure_lines(table) + ["", notes, ""])


def replace(path: Path, write) -> None:
    """Write through `write(temporary path)`, then rename onto path."""
    temporary = path.with_name(f".{path.name}.tmp{os.getpid()}")
    write(temporary)
    temporary.replace(path)


def main(smk) -> None:
    metrics = pd.read_csv(smk.input.metrics)
    metrics["model"] = metrics["model"].fillna("")
    surface = {}
    for path in smk.input.profiles:
        path = Path(path)
        surface[(path.parent.parent.name, path.parent.name)] = surface_velocity(path)
    closures = {}
    for path in smk.input.runs:  # run.json of every model run
        path = Path(path)
        closures[(path.parent.parent.name, path.parent.name)] = json.loads(path.read_text()).get("closures")
    dem_runs = {Path(path).parent.parent.name: json.loads(Path(path).read_text()) for path in smk.input.dem_runs}
    table = summary(metrics, surface, closures, dem_runs)
    out = Path(smk.output.table)
    out.parent.mkdir(parents=True, exist_ok=True)
    replace(out, lambda p: table.to_csv(p, index=False, float_format="%.6g"))
    # the page is made from the written CSV, exactly as the test remakes it
    page = render(pd.read_csv(out, keep_default_na=True))
    replace(Path(smk.output.page), lambda p: p.write_text(page))
    for source, target in zip(smk.input.figures, smk.output.figures):
        replace(Path(target), lambda p, s=source: shutil.copyfile(s, p))


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
