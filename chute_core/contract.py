"""The data contract (SPEC "Outputs"): column order of the tidy CSVs and safe writers.

profiles.csv    one row per (source, t, y):  source, t, y, f_L, v_x, phi, P, tau, I, gammadot
timeseries.csv  one row per (source, t):     source, t, ycom_L, ycom_S, v_avg

DEM-only additions, after the contract columns (readers select columns by name):
profiles.csv    sigma_yy (vertical normal stress, positive in compression, like P)
diffusion.csv   one row per (y, tau), where the scene sets dem.diffusion_from: y, tau, msd_y, count

A column a source cannot provide is left empty (NaN), never invented. Files are
written to a temporary name and renamed, so a failed job never leaves a file
that looks complete.
"""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping

if TYPE_CHECKING:  # the writers take DataFrames but never need pandas imported themselves
    import pandas as pd

PROFILE_COLUMNS = ("source", "t", "y", "f_L", "v_x", "phi", "P", "tau", "I", "gammadot")
TIMESERIES_COLUMNS = ("source", "t", "ycom_L", "ycom_S", "v_avg")
DEM_PROFILE_COLUMNS = PROFILE_COLUMNS + ("sigma_yy",)
DIFFUSION_COLUMNS = ("y", "tau", "msd_y", "count")
SOURCES = ("dem", "continuum")


def _conform(frame: pd.DataFrame, columns: tuple[str, ...], what: str) -> pd.DataFrame:
    unknown = set(frame.columns) - set(columns)
    if unknown:
        raise ValueError(f"{what}: columns {sorted(unknown)} are not in the data contract {columns}")
    if "source" not in frame or not frame["source"].isin(SOURCES).all():
        raise ValueError(f"{what}: column 'source' must be one of {SOURCES}")
    return frame.reindex(columns=list(columns))


def _replace_atomically(path: Path, write) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_profiles(frame: pd.DataFrame, path: str | Path, columns: tuple[str, ...] = PROFILE_COLUMNS) -> None:
    """profiles.csv with the contract columns (DEM: DEM_PROFILE_COLUMNS, the contract's and its own)."""
    frame = _conform(frame, columns, "profiles")
    _replace_atomically(Path(path), lambda tmp: frame.to_csv(tmp, index=False, float_format="%.8g"))


def write_timeseries(frame: pd.DataFrame, path: str | Path) -> None:
    frame = _conform(frame, TIMESERIES_COLUMNS, "timeseries")
    _replace_atomically(Path(path), lambda tmp: frame.to_csv(tmp, index=False, float_format="%.8g"))


def write_diffusion(frame: pd.DataFrame, path: str | Path) -> None:
    """diffusion.csv (DEM only): vertical mean-square displacement per height bin and lag."""
    if set(frame.columns) != set(DIFFUSION_COLUMNS):
        raise ValueError(f"diffusion: columns {sorted(frame.columns)} are not {DIFFUSION_COLUMNS}")
    _replace_atomically(Path(path), lambda tmp: frame[list(DIFFUSION_COLUMNS)].to_csv(
        tmp, index=False, float_format="%.8g"))


def write_run_json(record: Mapping[str, Any], path: str | Path) -> None:
    text = json.dumps(record, indent=2, sort_keys=True, default=str)
    _replace_atomically(Path(path), lambda tmp: tmp.write_text(text + "\n"))


def write_text_atomically(path: str | Path, text: str) -> None:
    """Any state or input file: whole or not there, never cut short by a kill."""
    _replace_atomically(Path(path), lambda tmp: tmp.write_text(text))


def read_json_state(path: str | Path, say=None) -> dict | None:
    """A JSON state file (a run record, a ledger, a setup): None where it does not exist, and
    None where it cannot be read (truncated by a kill, or edited by hand), after setting it
    aside as <name>.corrupt and saying so, so that the caller rebuilds it."""
    path = Path(path)
    if not path.is_file():
        return None
    try:
        value = json.loads(path.read_text())
        if not isinstance(value, dict):
            raise ValueError(f"holds {type(value).__name__}, not a mapping")
        return value
    except (ValueError, UnicodeDecodeError) as error:
        aside = path.with_name(path.name + ".corrupt")
        os.replace(path, aside)
        if say is not None:
            say(f"{path} is unreadable ({error}); set aside as {aside.name} and rebuilt")
        return None
