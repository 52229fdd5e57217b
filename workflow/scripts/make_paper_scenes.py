"""Write the paper's cases as scene files in three forms (python workflow/scripts/make_paper_scenes.py).

Cases: the paper's DEM set-up and the paper's figures 1-4 and SM5-6 (Kumawat, Sahu & Tripathi):
r = 1.5 LNB at f_L^T 0.25, 0.5, 0.75; SNB, mixed, LSLS, LSL (small sandwiched between large) at
0.5; r = 1.25, 2.0, 2.5, 3.0 LNB at 0.5; r = 2.5 and 3.0 LNB at 0.25 and 0.75; all at 25 deg.

Forms:
- full:    20 d x 20 d box, as in the paper; t_end 6000 (the paper's r = 1.5 LNB is steady by
           t ~ 6000). For a cluster.
- reduced: 10 d x 10 d box (12 x 12 for r >= 2.5, so a large sphere is not a third of the box),
           t_end 1000: under an hour on 2 cores (measured cost: ~1800 atoms take ~20 min per 1000
           time units on one core).
- tiny:    6 d x 6 d box, thin layer, t_end 20: minutes in CI, a smoke test of every arrangement.
Layer heights: the paper gives only "box height about 15 d_L" and 25 d to 30 d at r = 1.5 (25 d
for LSL); we take 24 d up to r = 1.5 (25 d for LSL) and about 12 large diameters above that.
The files are committed; tests/pipeline/test_scenes.py checks they equal this script's output.
"""
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2] / "workflow" / "scenes" / "paper"
LAYER_HEIGHT = {1.25: 24, 1.5: 24, 2.0: 28, 2.5: 32, 3.0: 36}
# g(f_L) below the paper's table (r = 1.5 ... 3): linear in r between r = 1, where g = 1
# exactly (a monodisperse material: a0 = a1 = 0), and the table's r = 1.5 (-0.06, -0.05).
# Our interpolation, not a paper value.
G_BELOW_TABLE = {1.25: {"a0": -0.03, "a1": -0.025}}
CASES = (
    [(1.5, "lnb", f) for f in (0.25, 0.5, 0.75)]
    + [(1.5, initial, 0.5) for initial in ("snb", "mixed", "LSLS", "LSL")]
    + [(r, "lnb", 0.5) for r in (1.25, 2.0, 2.5, 3.0)]
    + [(r, "lnb", f) for r in (2.5, 3.0) for f in (0.25, 0.75)]
)
FORMS = {
    "full": dict(box=lambda r: [20, 20], t_end=6000, height=lambda r, initial: LAYER_HEIGHT[r] + (initial == "LSL")),
    "reduced": dict(box=lambda r: [12, 12] if r >= 2.5 else [10, 10], t_end=1000,
                    height=lambda r, initial: LAYER_HEIGHT[r] + (initial == "LSL")),
    "tiny": dict(box=lambda r: [6, 6], t_end=20, height=lambda r, initial: 10 if r <= 1.5 else 4 * r),
}


def scene(form: str, r: float, initial: str, f_large: float) -> dict:
    spec = FORMS[form]
    name = f"r{r:g}-{initial.lower()}-f{f_large:.2f}" + ("" if form == "full" else f"-{form}")
    return {
        "name": name,
        "size_ratio": r,
        "f_large": f_large,
        "angle_deg": 25,
        "layer_height": spec["height"](r, initial),
        "initial": initial,
        "t_end": spec["t_end"],
        "output_every": 2,
        "continuum": {"cells": 200},
        **({"params": G_BELOW_TABLE[r]} if r in G_BELOW_TABLE else {}),
        "dem": {"box": spec["box"](r), "seed": 1},
    }


def all_scenes():
    for form in FORMS:
        for r, initial, f_large in CASES:
            yield ROOT / form / f"{scene(form, r, initial, f_large)['name']}.yaml", scene(form, r, initial, f_large)


def render(data: dict) -> str:
    return "# written by workflow/scripts/make_paper_scenes.py; edit there\n" + yaml.safe_dump(
        data, sort_keys=False, default_flow_style=None)


if __name__ == "__main__":
    for path, data in all_scenes():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(render(data))
        print(path.relative_to(ROOT.parents[2]))
