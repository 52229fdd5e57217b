"""Physics checks that fail if the model or its discretisation is wrong."""
from __future__ import annotations

import math

import numpy as np
import pytest

from continuum import solve
from continuum.friction import inertial_number_for_friction
from continuum.parameters import Parameters

QUIET = dict(warn=lambda message: None)


def bagnold_velocity(y, solid_volume, theta_deg, a=0.0):
    """Steady monodisperse profile: uniform I from mu(I) = tan(theta)/(1 - a tan(theta))."""
    p, theta = Parameters(a=a), math.radians(theta_deg)
    inertial = inertial_number_for_friction(math.tan(theta) / (1 - a * math.tan(theta)), p.mu_s, p.mu_m, p.I0)
    phi = p.phi_max - p.beta * inertial
    h = solid_volume / phi
    return 2.0 / 3.0 * inertial * math.sqrt(phi * math.cos(theta) * (1 - a * math.tan(theta))) * (
        h ** 1.5 - (h - y) ** 1.5), inertial, phi


@pytest.mark.parametrize("angle, a", [(25.0, 0.0), (28.0, 0.1)])
def test_monodisperse_steady_state_is_bagnold(scene_factory, angle, a):
    sol = solve(scene_factory(size_ratio=1.0, f_large=0.0, initial="mixed", angle_deg=angle,
                              layer_height=24.0, t_end=1500.0, output_every=750.0,
                              params={"a": a}, continuum={"cells": 200}), **QUIET)
    assert not sol.record["equations"]["segregation"]
    y, v = sol.profiles["y"][-1], sol.profiles["v_x"][-1]
    exact, inertial, phi = bagnold_velocity(y, sol.record["solid_volume_per_area"], angle, a)
    assert np.max(np.abs(v - exact)) / exact.max() < 0.005
    assert np.allclose(sol.profiles["I"][-1], inertial, rtol=0.005)
    assert np.allclose(sol.profiles["phi"][-1], phi, rtol=0.005)


def test_below_yield_the_layer_stays_at_rest(scene_factory):
    eps = 1e-4
    sol = solve(scene_factory(angle_deg=18.0, t_end=500.0, continuum={"eps": eps}), **QUIET)
    assert sol.record["status"] == "at_rest"
    for values in sol.profiles.values():
        assert np.all(np.isfinite(values))
    height = sol.profiles["y"][-1, -1]
    assert np.abs(sol.profiles["v_x"]).max() < 10 * eps * height   # creep at the eps scale only
    assert abs(sol.timeseries["ycom_L"][-1] - sol.timeseries["ycom_L"][0]) < 1e-2  # no segregation


def test_above_the_friction_limit_no_steady_state_is_reported(scene_factory):
    messages = []
    sol = solve(scene_factory(angle_deg=40.0, t_end=200.0), warn=messages.append)
    assert sol.record["status"] == "no_steady_state" and sol.record["completed"]
    assert any("no steady state" in m for m in messages)
    for values in list(sol.profiles.values()) + list(sol.timeseries.values()):
        assert np.all(np.isfinite(values))
    v_avg = sol.timeseries["v_avg"]
    assert v_avg[-1] > v_avg[-2] > v_avg[0]   # it accelerates


@pytest.mark.parametrize("initial", ["lnb", "LSLS", "SLS", "mixed"])
def test_large_volume_conserved_to_round_off_and_bounded(scene_factory, initial):
    sol = solve(scene_factory(initial=initial, f_large=0.3, t_end=300.0, output_every=10.0,
                              continuum={"cells": 60}), **QUIET)
    assert sol.record["conservation"]["relative_error"] < 1e-12
    assert sol.record["f_large_initial"] == pytest.approx(0.3, abs=1e-12)
    f = sol.profiles["f_L"]
    assert f.min() >= -1e-10 and f.max() <= 1 + 1e-10
    assert sol.record["bounds"]["f_min"] >= -1e-10 and sol.record["bounds"]["f_max"] <= 1 + 1e-10


def test_large_near_base_rises(scene_factory):
    sol = solve(scene_factory(t_end=400.0, output_every=20.0), **QUIET)
    ycom_l, ycom_s = sol.timeseries["ycom_L"], sol.timeseries["ycom_S"]
    assert np.all(np.diff(ycom_l) > 0)
    # the small species sinks once the start-up dilation (which lifts both) is over
    assert np.all(np.diff(ycom_s[2:]) < 0) and ycom_s[-1] < ycom_s[0]


@pytest.mark.parametrize("scheme, low, high", [("upwind", 0.8, 1.5), ("muscl", 1.6, 2.6)])
def test_grid_convergence_order_of_the_segregation_flux(scene_factory, scheme, low, high):
    """On a smooth case (uniform start), ycom_L converges at first order with the upwind flux
    and at second order with the limited reconstruction."""
    def final_ycom(cells):
        sol = solve(scene_factory(initial="mixed", t_end=200.0, output_every=200.0,
                                  continuum={"cells": cells, "scheme": scheme}), **QUIET)
        return sol.timeseries["ycom_L"][-1]
    reference = final_ycom(320)
    errors = np.array([abs(final_ycom(n) - reference) for n in (20, 40, 80)])
    orders = np.log2(errors[:-1] / errors[1:])
    assert np.all(orders > low) and np.all(orders < high), orders


def test_momentum_grid_convergence_second_order(scene_factory):
    def error(cells):
        sol = solve(scene_factory(size_ratio=1.0, f_large=0.0, initial="mixed", t_end=1500.0, closures="paper",
                                  output_every=1500.0, layer_height=24.0, continuum={"cells": cells}), **QUIET)
        y, v = sol.profiles["y"][-1], sol.profiles["v_x"][-1]
        exact = bagnold_velocity(y, sol.record["solid_volume_per_area"], 25.0)[0]
        return np.max(np.abs(v - exact))
    errors = np.array([error(n) for n in (10, 20, 40)])
    orders = np.log2(errors[:-1] / errors[1:])
    assert np.all(orders > 1.3), orders


def test_results_do_not_depend_on_eps(scene_factory):
    """Default eps = 1e-4 against 100 times smaller: differences far below plot accuracy."""
    runs = [solve(scene_factory(t_end=200.0, output_every=20.0, continuum={"eps": eps}), **QUIET)
            for eps in (1e-4, 1e-6)]
    for name in ("f_L", "v_x"):
        scale = np.abs(runs[1].profiles[name]).max()
        assert np.abs(runs[0].profiles[name] - runs[1].profiles[name]).max() < 1e-3 * scale
    assert np.abs(runs[0].timeseries["ycom_L"] - runs[1].timeseries["ycom_L"]).max() < 1e-3


def test_window_mean_agrees_with_the_20_snapshot_mean(scene_factory):
    """An averaged output is the mean over (t - 2, t]: it matches a fine trapezoidal mean of
    instantaneous outputs (1e-5 of the scale; measured 1e-7), and it differs from the former
    20-snapshot mean (t - 1.9, ..., t) by no more than that first-order rule's own error
    (up to 2.5 % of v during the start from rest), and by under 3 % everywhere."""
    inst = solve(scene_factory(t_end=10.0, output_every=0.01, continuum={"average": False}), **QUIET)
    avg = solve(scene_factory(t_end=10.0, output_every=2.0, continuum={"average": True}), **QUIET)
    assert np.allclose(avg.profiles["v_x"][0], 0.0) and np.allclose(avg.times, 2.0 * np.arange(6))
    for k, t in enumerate(avg.times[1:], start=1):
        inside = (inst.times >= t - 2.0 - 1e-9) & (inst.times <= t + 1e-9)
        # tau jumps from 0 to mu P within t ~ 1e-3 of the start: the 0.01-spaced reference
        # cannot resolve that (the step-wise Gauss rule does), so tau is checked from t = 4
        for name in ("v_x", "f_L", "phi", "y") + (("tau",) if t >= 4 else ()):
            q = inst.profiles[name][inside]
            scale = np.abs(q).max()
            fine = np.trapezoid(q, inst.times[inside], axis=0) / 2.0
            snapshots = q[10::10]   # t - 1.9, ..., t
            assert len(snapshots) == 20
            old = snapshots.mean(axis=0)
            new = avg.profiles[name][k]
            assert np.abs(new - fine).max() < 1e-5 * scale, (t, name)
            assert np.all(np.abs(new - old) <= np.abs(old - fine) + 1e-5 * scale), (t, name)
            assert np.abs(new - old).max() < 0.03 * scale, (t, name)
        fine = np.trapezoid(inst.timeseries["ycom_L"][inside], inst.times[inside]) / 2.0
        assert abs(avg.timeseries["ycom_L"][k] - fine) < 1e-5


def test_one_way_mode_reproduces_two_way(scene_factory, tmp_path):
    """Fed the two-way model's own (window-mean) velocity, the one-way model reproduces its
    segregation: ycom_L to 0.5 % and f_L to 0.03 (at the sharp early LNB front, t < 10, where
    the window means hide the start from rest), 0.005 from t = 50 on; data without window
    noise are not smoothed, and the rebuilt v(t) needs no more steps than the two-way run."""
    from continuum import run_scene
    # the paper's closures (c = 3): the bounds below were measured on this slower front
    two_way = scene_factory(name="two", t_end=300.0, output_every=2.0, closures="paper", continuum={"cells": 40})
    two = run_scene(two_way, tmp_path / "two", **QUIET)
    one_way = scene_factory(name="one", t_end=300.0, output_every=2.0, closures="paper",
                            continuum={"cells": 40, "prescribed_velocity": str(tmp_path / "two" / "profiles.csv")})
    record = run_scene(one_way, tmp_path / "one", **QUIET)
    assert record["equations"] == {"momentum": False, "segregation": True}
    assert record["solver"]["steps"] <= two["solver"]["steps"]
    assert record["prescribed_smoothing"]["residual_rms"] < 1e-3 * 3.0   # v ~ 3 here: barely smoothed
    import pandas as pd
    a = pd.read_csv(tmp_path / "two" / "timeseries.csv")
    b = pd.read_csv(tmp_path / "one" / "timeseries.csv")
    assert np.abs(a["ycom_L"] - b["ycom_L"]).max() < 5e-3 * a["ycom_L"].max()
    pa, pb = pd.read_csv(tmp_path / "two" / "profiles.csv"), pd.read_csv(tmp_path / "one" / "profiles.csv")
    difference = np.abs(pa["f_L"].to_numpy() - pb["f_L"].to_numpy())
    assert difference.max() < 0.03 and difference[pa["t"].to_numpy() >= 50].max() < 0.005


def test_one_way_smoothing_removes_window_noise_only(scene_factory):
    """DEM-like data: a smooth v(t, y) plus independent window noise. The smoothed field keeps
    the window means within the noise (discrepancy principle) and is closer to the truth than
    the data are."""
    from chute_core.scene import load_scene
    from continuum.prescribed import PrescribedVelocity
    rng = np.random.default_rng(4)
    times, heights = 2.0 * np.arange(1, 101), np.linspace(0.25, 11.75, 24)
    truth = 3.0 * (1 - np.exp(-times[:, None] / 30.0)) * (heights / 12.0) ** 1.5
    noisy = truth + rng.normal(0.0, 0.05, truth.shape)
    field = PrescribedVelocity(times, [heights] * len(times), list(noisy))
    assert field.smoothing["applied"]
    assert abs(field.smoothing["residual_rms"] - field.smoothing["noise_sigma"]) < 0.03 * field.smoothing["noise_sigma"]
    assert 0.03 < field.smoothing["noise_sigma"] < 0.07      # the noise is found, not the trend
    means = np.array([np.mean([field(t, heights) for t in np.linspace(t - 2, t, 41)[1:]], axis=0)
                      for t in times[10:]])
    assert np.sqrt(np.mean((means - truth[10:]) ** 2)) < 0.5 * np.sqrt(np.mean((noisy - truth)[10:] ** 2))


def test_statuses_say_whether_the_run_reached_steady_state(scene_factory):
    """A thin mixed layer at r = 1.5 settles within a few hundred time units (status steady by
    the shared criterion of chute_core.steady); the same run cut at t = 150 is transient."""
    steady = solve(scene_factory(initial="mixed", layer_height=6.0, t_end=1500.0, output_every=10.0), **QUIET)
    assert steady.record["status"] == "steady" and steady.record["steady_state"]["steady"]
    short = solve(scene_factory(initial="lnb", t_end=150.0, output_every=10.0), **QUIET)
    assert short.record["status"] == "transient" and not short.record["steady_state"]["steady"]


def test_wall_limit_stops_the_run_and_keeps_the_outputs_so_far(scene_factory, tmp_path):
    from continuum import run_scene
    import pandas as pd
    import time

    def slow_after_start(t):  # each step past t = 10 takes 0.5 s: the 3 s limit falls mid-run
        if t > 10.0:
            time.sleep(0.5)
    record = run_scene(scene_factory(t_end=2000.0, output_every=2.0, continuum={"wall_limit_s": 3.0}),
                       tmp_path, progress=slow_after_start, **QUIET)
    assert record["status"] == "stopped" and not record["completed"] and 0 < record["t_reached"] < 2000
    series = pd.read_csv(tmp_path / "timeseries.csv")
    # every window completed before the stop is written, and no window after it
    assert record["t_reached"] - 2.0 <= series["t"].max() <= record["t_reached"] and len(series) == record["outputs"]


def test_memory_guard_refuses_before_solving(scene_factory):
    from chute_core.scene import SceneError
    scene = scene_factory(t_end=1e7, output_every=0.5, continuum={"cells": 400})
    with pytest.raises(SceneError, match="memory_limit_gb"):
        solve(scene, **QUIET)
    with pytest.raises(SceneError, match="memory_limit_gb"):
        solve(scene_factory(t_end=1e4, output_every=2.0, continuum={"cells": 400, "memory_limit_gb": 1e-3}), **QUIET)
