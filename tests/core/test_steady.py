"""The steady-state criterion on series with known answers."""
import numpy as np
import pytest

from chute_core.steady import DRIFT_TOLERANCE, steady_state


def test_a_relaxed_series_is_steady_and_a_drifting_one_is_not():
    t = np.arange(2.0, 2001.0, 2.0)
    rng = np.random.default_rng(1)
    relaxed = 10.0 - 4.0 * np.exp(-t / 150.0) + rng.normal(0, 0.05, t.size)
    found = steady_state(t, relaxed, 20.0 - relaxed, height=20.0)
    assert found["steady"] and found["window"] == pytest.approx(400.0) and found["t_end"] == 2000.0
    drifting = 6.0 + 0.002 * t  # 0.8 d over the last 400, i.e. 0.04 h
    found = steady_state(t, drifting, 20.0 - drifting, height=20.0)
    assert not found["steady"] and found["drift_L"] == pytest.approx(0.04, rel=1e-6)


def test_the_tolerance_is_the_seed_noise_and_the_window_at_least_a_hundred():
    t = np.arange(2.0, 201.0, 2.0)
    height = 10.0
    just_inside = 5.0 + 0.99 * DRIFT_TOLERANCE * height / 100.0 * t
    found = steady_state(t, just_inside, np.full(t.size, np.nan), height)
    assert found["window"] == 100.0 and found["steady"] and np.isnan(found["drift_S"])
    assert not steady_state(t, 5.0 + 1.01 * DRIFT_TOLERANCE * height / 100.0 * t, np.full(t.size, np.nan),
                            height)["steady"]


def test_a_run_shorter_than_its_window_is_never_steady():
    t = np.arange(2.0, 81.0, 2.0)
    assert not steady_state(t, np.full(t.size, 5.0), np.full(t.size, 3.0), 10.0)["steady"]
