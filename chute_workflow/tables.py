"""The README's tables, written from committed results: the validation table (from
results/validation/validation_metrics.csv) and what each closure buys (from
results/validation/closure_forms.csv and closure_study.csv).

    python -m chute_workflow.tables            # rewrite both blocks in README.md from the committed tables

Each block sits between its markers below; tests/pipeline/test_readme_tables.py fails when the
committed README differs from what the committed tables give, so its numbers cannot go stale.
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
CLOSURE_START = "<!-- closure-study: written by `python -m chute_workflow.tables`; do not edit -->"
CLOSURE_END = "<!-- closure-study end -->"
FORMS_TABLE = ROOT / "results/validation/closure_forms.csv"
STUDY_TABLE = ROOT / "results/validation/closure_study.csv"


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
             "v_x profile error | goal (0.03 at r <= 2, 0.05 at r <= 3) | DEM t_end | steady | DEM CPU s | model s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for _, row in rows.iterrows():
        steady = "yes" if str(row["steady"]).lower() == "true" else "no"
        lines.append(f"| {row['scene']} | {row['role']} | {row['size_ratio']:g} | {_num(row['ycom_L_error'])} / "
                     f"{_num(row['ycom_S_error'])} | {_num(row['oneway_ycom_error'])} | "
                     f"{_num(row['f_L_profile_error'])} | {_num(row['v_x_profile_error'])} | {_goal(row)} | "
                     f"{row['t_end']:g} | {steady} | {row['dem_cpu_s']:.0f} | {row['continuum_wall_s']:.1f} |")
    return "\n".join([START, *lines, END])


def _constants(row) -> str:
    """Fitted constants with their jackknife spread over the leave-one-out fits."""
    parts = []
    for name in str(row["fitted"]).split():
        spread = row.get(f"{name}_std_jackknife", math.nan)
        parts.append(f"{name} = {row[name]:.3g}" + ("" if pd.isna(spread) else f" ± {spread:.2g}"))
    return ", ".join(parts)


def _worst(study: pd.DataFrame, form: str, role: str, column: str, ratios=None) -> float:
    rows = study[(study["form"] == form) & (study["role"] == role)]
    if ratios is not None:
        rows = rows[rows["size_ratio"].apply(ratios)]
    values = rows[column].dropna()
    return float(values.max()) if len(values) else math.nan


def closure_markdown(forms: pd.DataFrame, study: pd.DataFrame) -> str:
    """One row per segregation form: its constants, its cross-validation score (what chose the
    form) and, reported only, its worst training and held-back errors by size ratio."""
    lines = ["| form | fitted on the training scenes | CV score | training ycom, worst | held-back ycom, worst: "
             "r <= 2 | r = 2.5 | r = 3 | held-back steady ycom, worst | chosen |",
             "|---|---|---|---|---|---|---|---|---|"]
    for _, row in forms.iterrows():
        form = row["form"]
        lines.append(
            f"| {form} | {_constants(row)} | {_num(row['cv_score'])} | {_num(_worst(study, form, 'training', 'ycom_error'))} | "
            f"{_num(_worst(study, form, 'held_back', 'ycom_error', lambda r: r <= 2))} | "
            f"{_num(_worst(study, form, 'held_back', 'ycom_error', lambda r: r == 2.5))} | "
            f"{_num(_worst(study, form, 'held_back', 'ycom_error', lambda r: r == 3))} | "
            f"{_num(_worst(study, form, 'held_back', 'steady_ycom_error'))} | "
            f"{'**yes**' if str(row['chosen']).lower() == 'true' else '-'} |")
    return "\n".join([CLOSURE_START, *lines, CLOSURE_END])


def with_table(readme: str, block: str, start: str = START, end: str = END) -> str:
    """The README text with one block replaced (error if its markers are missing)."""
    if start not in readme or end not in readme:
        raise ValueError(f"README.md has no markers {start!r} ... {end!r}")
    head, rest = readme.split(start, 1)
    _, tail = rest.split(end, 1)
    return head + block + tail


def readme_with_tables(readme: str) -> str:
    """The README with both blocks rewritten from the committed tables."""
    text = with_table(readme, validation_markdown(pd.read_csv(TABLE)))
    return with_table(text, closure_markdown(pd.read_csv(FORMS_TABLE), pd.read_csv(STUDY_TABLE)),
                      CLOSURE_START, CLOSURE_END)


def main(argv: list[str]) -> int:
    readme = Path(argv[0]) if argv else ROOT / "README.md"
    readme.write_text(readme_with_tables(readme.read_text()))
    print(f"wrote the tables of {TABLE.relative_to(ROOT)}, {FORMS_TABLE.relative_to(ROOT)} and "
          f"{STUDY_TABLE.relative_to(ROOT)} into {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
