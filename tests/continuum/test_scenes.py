"""Invalid scenes fail before solving with messages naming the field; initial states."""
from __future__ import annotations


import numpy as np
import pytest

from continuum import SceneError, load_scene, solve
from continuum.dilatancy import g_coefficients, g_of_f
from continuum.initial import initial_state
from continuum.parameters import KNOWN_NAMES, parameters_for


@pytest.mark.parametrize("changes, field", [
    (dict(size_ratio=0.0), "size_ratio"),
    (dict(size_ratio=-2.0), "size_ratio"),
    (dict(f_large=1.5), "f_large"),
    (dict(angle_deg=95.0), "angle_deg"),
    (dict(angle_deg=0.0), "angle_deg"),
    (dict(layer_height=0.0), "layer_height"),
    (dict(initial="sideways"), "initial"),
    (dict(params={"mu_x": 1.0}), "params.mu_x"),
    (dict(params={"b": -1.0}), "params.b"),
    (dict(params={"mu_m": 0.1}), "params.mu_m"),
    (dict(size_ratio=1.25), "size_ratio"),
    (dict(size_ratio=4.0), "size_ratio"),
    (dict(continuum={"cells": 2}), "continuum.cells"),
    (dict(continuum={"rtol": 0.0}), "continuum.rtol"),
    (dict(continuum={"stepper": "rk4"}), "continuum.stepper"),
    (dict(continuum={"prescribed_velocity": "/no/such/file.csv"}), "continuum.prescribed_velocity"),
])
def test_invalid_scene_names_the_field(scene_factory, changes, field):
    with pytest.raises(SceneError) as info:
        solve(scene_factory(**changes), warn=lambda m: None)
    assert f"'{field}'" in str(info.value)


def test_unknown_parameter_lists_the_known_ones(scene_factory):
    with pytest.raises(SceneError) as info:
        solve(scene_factory(params={"mu_x": 1.0}))
    for name in KNOWN_NAMES:
        assert name in str(info.value)


def test_missing_g_coefficients_can_be_given(scene_factory):
    scene = load_scene(scene_factory(size_ratio=1.25, params={"a0": -0.1, "a1": 0.0}))
    assert parameters_for(scene).a0 == -0.1


def test_g_table_interpolation_and_limits():
    assert g_coefficients(2.0) == (0.08, -0.25)
    assert g_coefficients(1.0) == (0.0, 0.0)
    messages = []
    a0, a1 = g_coefficients(2.25, warn=messages.append)
    assert (a0, a1) == pytest.approx((0.14, -0.33)) and "interpolated" in messages[0]
    assert g_of_f(np.array([0.0, 1.0]), a0, a1) == pytest.approx([1.0, 1.0])


@pytest.mark.parametrize("initial, f_large, layers", [
    ("LSLS", 0.5, [1, 0, 1, 0]), ("LSL", 0.5, [1, 0, 1]), ("LSLS", 0.3, [1, 0, 1, 0]), ("snb", 0.25, [0, 1]),
])
def test_layer_lists_hold_the_scene_composition(scene_factory, initial, f_large, layers):
    scene = load_scene(scene_factory(initial=initial, f_large=f_large))
    params = parameters_for(scene)
    solid, f = initial_state(scene, params, 400)
    assert f.mean() == pytest.approx(f_large, abs=1e-12)   # equal-mass cells: mean = composition
    assert solid == pytest.approx(scene.layer_height * params.phi_max)   # pure layers: g = 1
    # layers appear in order: count sign changes of f - 0.5
    runs = np.sum(np.abs(np.diff(f > 0.5))) + 1
    assert runs == len(layers) and (f[0] > 0.5) == bool(layers[0])


def test_sigmoid_csv_and_solid_volume(scene_factory, tmp_path):
    sigmoid = {"sigmoid": {"y0": 6.0, "width": 1.0, "f_bottom": 0.9, "f_top": 0.1}}
    scene = load_scene(scene_factory(initial=sigmoid))
    params = parameters_for(scene)
    solid, f = initial_state(scene, params, 200)
    assert f[0] > 0.85 and f[-1] < 0.15 and np.all(np.diff(f) < 0)
    csv = tmp_path / "profile.csv"
    y = np.linspace(0, 12, 50)
    csv.write_text("y,f_L\n" + "\n".join(f"{a},{b}" for a, b in zip(y, 0.9 - 0.8 * y / 12)))
    solid_csv, f_csv = initial_state(load_scene(scene_factory(initial={"profile_csv": str(csv)})), params, 200)
    assert f_csv[0] > 0.85 and f_csv[-1] < 0.15
    solid_given, _ = initial_state(scene, params, 200, solid_volume=5.0)
    assert solid_given == 5.0
    sol = solve(scene_factory(continuum={"solid_volume_per_area": 5.0}), warn=lambda m: None)
    assert sol.record["solid_volume_per_area"] == 5.0


def test_monodisperse_scene_solves_no_segregation(scene_factory):
    for changes in (dict(size_ratio=1.0), dict(f_large=0.0), dict(f_large=1.0)):
        sol = solve(scene_factory(**changes), warn=lambda m: None)
        assert sol.record["equations"] == {"momentum": True, "segregation": False}
        assert np.ptp(sol.profiles["f_L"]) < 1e-12
