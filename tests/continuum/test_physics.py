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


def test_grid_convergence_first_order_in_f(scene_factory):
    """The segregation flux is first-order upwind: the error should halve per refinement."""
    def final_ycom(cells):
        sol = solve(scene_factory(initial="mixed", t_end=200.0, output_every=200.0,
                                  continuum={"cells": cells}), **QUIET)
        return sol.timeseries["ycom_L"][-1]
    reference = final_ycom(400)
    errors = np.array([abs(final_ycom(n) - reference) for n in (25, 50, 100)])
    orders = np.log2(errors[:-1] / errors[1:])
    assert np.all(orders > 0.8) and np.all(orders < 2.2), orders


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


def test_averaging_is_the_mean_of_20_snapshots(scene_factory):
    inst = solve(scene_factory(t_end=10.0, output_every=0.1, continuum={"average": False}), **QUIET)
    avg = solve(scene_factory(t_end=10.0, output_every=2.0, continuum={"average": True}), **QUIET)
    window = (inst.times > 8.0 + 1e-9) & (inst.times <= 10.0 + 1e-9)
    assert window.sum() == 20
    assert np.allclose(avg.profiles["v_x"][-1], inst.profiles["v_x"][window].mean(axis=0), rtol=1e-6, atol=1e-9)
    assert np.allclose(avg.profiles["v_x"][0], 0.0)


def test_one_way_mode_reproduces_two_way(scene_factory, tmp_path):
    from continuum import run_scene
    two_way = scene_factory(name="two", t_end=300.0, output_every=1.0, continuum={"cells": 40})
    run_scene(two_way, tmp_path / "two", **QUIET)
    one_way = scene_factory(name="one", t_end=300.0, output_every=1.0,
                            continuum={"cells": 40, "prescribed_velocity": str(tmp_path / "two" / "profiles.csv")})
    record = run_scene(one_way, tmp_path / "one", **QUIET)
    assert record["equations"] == {"momentum": False, "segregation": True}
    import pandas as pd
    a = pd.read_csv(tmp_path / "two" / "timeseries.csv")
    b = pd.read_csv(tmp_path / "one" / "timeseries.csv")
    assert np.abs(a["ycom_L"] - b["ycom_L"]).max() < 2e-3 * a["ycom_L"].max()
    fa = pd.read_csv(tmp_path / "two" / "profiles.csv")["f_L"].to_numpy()
    fb = pd.read_csv(tmp_path / "one" / "profiles.csv")["f_L"].to_numpy()
    assert np.abs(fa - fb).max() < 0.01
