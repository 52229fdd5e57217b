"""The stability suite (benchmarks/stability.py) in its reduced form: every case completes
with the expected status, conserves the large volume, keeps 0 <= f_L <= 1 and stays finite."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from continuum.model import Numerics

SUITE = Path(__file__).resolve().parents[2] / "benchmarks" / "stability.py"
spec = importlib.util.spec_from_file_location("stability_suite", SUITE)
stability = importlib.util.module_from_spec(spec)
spec.loader.exec_module(stability)

EXPECTED_STATUS = {"theta15": ("at_rest",), "theta40": ("no_steady_state",)}


@pytest.mark.parametrize("name, what, scene", stability.load_cases(reduced=True),
                         ids=[c[0] for c in stability.load_cases(reduced=True)])
def test_reduced_stability_case(name, what, scene):
    row = stability.run_case(name, what, scene)
    assert row["completed"] and row["finite"]
    assert row["status"] in EXPECTED_STATUS.get(name, ("steady", "transient"))
    assert row["conservation_error"] < 1e-12
    if row["f_min"] is not None:   # None: no species equation (at rest, below yield)
        # The flux keeps 0 <= f_L <= 1 exactly in the semi-discrete system; a BDF step is not
        # positivity preserving, and its error control admits excursions of the order of atol
        # (seen: -1.3e-8 at b = 0.0004 with the calibrated asymmetric form, k = -0.976).
        atol = scene.get("continuum", {}).get("atol", Numerics.atol)
        assert row["f_min"] >= -atol and row["f_max"] <= 1 + atol
    assert row["diff_f"] < 0.1 and row["diff_vavg"] < 0.01
