"""The README's validation table, written from results/validation/validation_metrics.csv.

    python -m chute_workflow.tables            # rewrite the block in README.md from the committed table

The block sits between the markers below; tests/pipeline/test_readme_tables.py fails when the
committed README differs from what the committed table gives, so its numbers cannot go stale.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import pandas as pd

START = "<!-- validation-table: written by `python -m chute_workflow.tables`; do not edit -->"
END = "<!-- validation-table end -->"
ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "results/validation/validation_metrics.csv"


def _num(value, digits=3) -> str:
    return "-" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.{digits}f}"


def _goal(row) -> str:
    if row["role"] != "held_back":
        return "-"
    if isinstance(row["goal"], str) and row["goal"]:
        return "met" if str(row["goal_met"]).lower() == "true" else "**missed**"
    return "reported as is"


def validation_markdown(table: pd.DataFrame) -> str:
    """Training, replica and held-back rows (monodisperse checks are in the rheology table)."""
    rows = table[table["role"] != "check"]
    lines = ["| scene | role | r | ycom error, large / small (of h) | one-way ycom error | f_L profile error | "
             "v_x profile error | goal (<= 0.03) | DEM t_end | steady | DEM CPU s | model s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for _, row in rows.iterrows():
        steady = "yes" if str(row["steady"]).lower() == "true" else "no"
        lines.append(f"| {row['scene']} | {row['role']} | {row['size_ratio']:g} | {_num(row['ycom_L_error'])} / "
                     f"{_num(row['ycom_S_error'])} | {_num(row['oneway_ycom_error'])} | "
                     f"{_num(row['f_L_profile_error'])} | {_num(row['v_x_profile_error'])} | {_goal(row)} | "
                     f"{row['t_end']:g} | {steady} | {row['dem_cpu_s']:.0f} | {row['continuum_wall_s']:.1f} |")
    return "\n".join([START, *lines, END])


def with_table(readme: str, block: str) -> str:
    """The README text with its validation block replaced (error if the markers are missing)."""
    if START not in readme or END not in readme:
        raise ValueError("README.md has no validation-table markers")
    head, rest = readme.split(START, 1)
    _, tail = rest.split(END, 1)
    return head + block + tail


def main(argv: list[str]) -> int:
    readme = Path(argv[0]) if argv else ROOT / "README.md"
    text = readme.read_text()
    readme.write_text(with_table(text, validation_markdown(pd.read_csv(TABLE))))
    print(f"wrote the validation table of {TABLE.relative_to(ROOT)} into {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
