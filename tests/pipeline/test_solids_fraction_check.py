"""The solids-fraction check: DEM-like profiles built from a known g(f_L) give it back, from
late bulk bins only; the paper's g is there where table SM2 has the size ratio."""
import numpy as np
import pandas as pd
import pytest

from tests.helpers import workflow_script

sfc = workflow_script("solids_fraction_check")

PHI_MAX, BETA = 0.59, 0.16
A0, A1 = 0.3, -0.45  # a g(f) unlike any of the paper's, so nothing is read from its table
Y = np.arange(0.25, 20.0, 0.5)  # layer top at 20 d


def known_g(f):
    return 1.0 - (A0 + A1) * f + A0 * f**2 + A1 * f**3


def profiles(seed=0):
    """Windows t = 2 ... 100; bins obey phi = g(f_L) (phi_max - beta I) except near the base,
    near the surface and early in the run, where phi is off the law."""
    rng = np.random.default_rng(seed)
    t, y = (a.ravel() for a in np.meshgrid(np.arange(2.0, 102.0, 2.0), Y, indexing="ij"))
    f_large = rng.uniform(0.0, 1.0, t.size)
    inertial = rng.uniform(0.05, 0.3, t.size)
    phi = known_g(f_large) * (PHI_MAX - BETA * inertial)
    off_law = (y < 4.0) | (y > 16.0) | (t < 60.0)
    return pd.DataFrame(dict(source="dem", t=t, y=y, f_L=f_large, I=inertial, phi=np.where(off_law, 0.3, phi)))


def test_known_g_is_recovered_from_late_bulk_bins():
    frame = profiles()
    bins = sfc.late_bulk_bins(frame, late_from=0.6, margin=sfc.bulk_margin(1.5, 4.0, 2.0))
    assert bins["t"].min() >= 60.0 and bins["y"].min() > 4.0 and bins["y"].max() < 16.0
    points = bins.assign(scene="synthetic", size_ratio=1.5, g_dem=sfc.g_dem(bins, PHI_MAX, BETA))
    table = sfc.binned_g(points, f_L_bins=10)
    assert len(table) == 10 and table["count"].sum() == len(bins)
    # mean of g over a bin against g at the bin's mean f_L: equal up to g'' (0.1)^2 / 24
    assert table["g_dem_mean"].to_numpy() == pytest.approx(known_g(table["f_L_mean"].to_numpy()), abs=2e-3)
    assert (table["g_dem_std"] < 0.05).all()
    assert table["g_paper"].to_numpy() == pytest.approx(sfc.g_of_f(table["f_L_mean"].to_numpy(), -0.06, -0.05))


def test_margin_grows_with_the_large_diameter():
    assert sfc.bulk_margin(1.5, 4.0, 2.0) == 4.0 and sfc.bulk_margin(3.0, 4.0, 2.0) == 6.0


def test_paper_g_outside_table_is_empty_and_said():
    said = []
    g, source = sfc.paper_g(1.25, [0.2, 0.5], warn=said.append)
    assert np.isnan(g).all() and source == "none" and "1.25" in said[0]
    g, source = sfc.paper_g(2.25, [0.0, 1.0], warn=said.append)
    assert g == pytest.approx([1.0, 1.0]) and "interpolated" in source
