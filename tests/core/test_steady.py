"""The steady-state criterion on series with known answers."""
import numpy as np
import pytest

from chute_core.steady import DRIFT_TOLERANCE, settling_time, steady_state


def test_a_relaxed_series_is_steady_and_a_drifting_one_is_not():
    t = np.arange(2.0, 2001.0, 2.0)
    rng = np.random.default_rng(1)
    relaxed = 10.0 - 4.0 * np.exp(-t / 150.0) + rng.normal(0, 0.05, t.size)
    found = steady_state(t, relaxed, 20.0 - relaxed, height=20.0)
    assert found["steady"] and found["window"] == pytest.approx(200.0) and found["t_end"] == 2000.0
    drifting = 6.0 + 0.002 * t  # 0.4 d between the centres of the last two windows: 0.02 h
    found = steady_state(t, drifting, 20.0 - drifting, height=20.0)
    assert not found["steady"] and found["drift_L"] == pytest.approx(0.02, rel=1e-6)


def test_a_wander_without_trend_is_steady_where_a_fitted_slope_would_call_it_drift():
    t = np.arange(2.0, 2401.0, 2.0)
    wander = 10.0 + 0.04 * np.sin(2 * np.pi * t / 480.0)  # one period per two windows
    assert steady_state(t, wander, 20.0 - wander, height=14.0)["steady"]


def test_the_tolerance_is_the_seed_noise_and_the_window_at_least_a_hundred():
    t = np.arange(2.0, 401.0, 2.0)
    height = 10.0
    step = np.where(t > 300.0, 1.0, 0.0)  # the last window's mean sits `size` above the one before
    nothing = np.full(t.size, np.nan)
    inside = steady_state(t, 5.0 + 0.99 * DRIFT_TOLERANCE * height * step, nothing, height)
    assert inside["window"] == 100.0 and inside["steady"] and np.isnan(inside["drift_S"])
    assert not steady_state(t, 5.0 + 1.01 * DRIFT_TOLERANCE * height * step, nothing, height)["steady"]


def test_a_run_shorter_than_its_two_windows_is_never_steady():
    t = np.arange(2.0, 181.0, 2.0)
    assert not steady_state(t, np.full(t.size, 5.0), np.full(t.size, 3.0), 10.0)["steady"]


def test_settling_time_of_an_exponential_relaxation_is_tau_log_of_amplitude_over_tolerance():
    tau, height, amplitude = 150.0, 20.0, 4.0
    t = np.arange(0.0, 5001.0, 0.5)
    large = 10.0 - amplitude * np.exp(-t / tau)
    small = 8.0 + 0.5 * amplitude * np.exp(-t / tau)  # settles sooner: half the amplitude
    expected = tau * np.log(amplitude / (DRIFT_TOLERANCE * height))
    assert settling_time(t, large, small, height) == pytest.approx(expected, abs=0.5)
    assert settling_time(t, small, np.full(t.size, np.nan), height) == pytest.approx(
        tau * np.log(0.5 * amplitude / (DRIFT_TOLERANCE * height)), abs=0.5)
    assert settling_time(t, np.full(t.size, 3.0), np.full(t.size, 5.0), height) == 0.0
