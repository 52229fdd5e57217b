"""The banded Jacobian and the integrator against independent references."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from continuum.parameters import parameters_for
from chute_core.scene import load_scene
from continuum.solver import build_model, numerics_for
from continuum.integrator import BandedBDF


def _model(scene_factory, **changes):
    scene = load_scene(scene_factory(**changes))
    params = parameters_for(scene)
    numerics, options = numerics_for(scene)
    return build_model(scene, params, numerics, options)


def _dense(model, ab):
    n, bw = model.size, model.bandwidth
    full = np.zeros((n, n))
    for i in range(n):
        for j in range(max(0, i - bw), min(n, i + bw + 1)):
            full[i, j] = ab[2 * bw + i - j, j]
    return full


def _finite_differences(residual, state):
    """Dense Jacobian of residual(state), one forward difference per column."""
    base = residual(state)
    reference = np.zeros((base.size, state.size))
    for j in range(state.size):
        bumped = state.copy()
        step = 1e-7 * (1 + abs(state[j]))
        bumped[j] += step
        reference[:, j] = (residual(bumped) - base) / step
    return reference


@pytest.mark.parametrize("scheme, bandwidth", [("upwind", 3), ("muscl", 5)])
def test_banded_jacobian_matches_dense_finite_differences(scene_factory, scheme, bandwidth):
    model, y0 = _model(scene_factory, continuum={"cells": 12, "scheme": scheme})
    assert model.bandwidth == bandwidth
    rng = np.random.default_rng(1)
    state = model.join(v=np.linspace(0.2, 3.0, 12) + 0.1 * rng.random(12), f=rng.uniform(0.1, 0.9, 12))
    reference = _finite_differences(lambda x: model.rhs(0.0, x), state)
    assert np.allclose(_dense(model, model.jacobian(0.0, state)), reference, rtol=1e-4, atol=1e-6 * np.abs(reference).max())
    # columns of the species rows sum to zero: conservation survives the Newton solves
    species_rows = np.arange(1, model.size, 2)
    assert np.abs(_dense(model, model.jacobian(0.0, state))[species_rows].sum(axis=0)).max() < 1e-9 * np.abs(reference).max()


def test_integrator_agrees_with_scipy_bdf(scene_factory):
    model, y0 = _model(scene_factory, continuum={"cells": 30})
    times = np.linspace(0, 200, 11)
    ours = np.zeros((len(times), model.size))

    def keep(ts, ys, first):
        ours[first:first + len(ts)] = ys
    BandedBDF(model.rhs, model.jacobian, model.bandwidth, 1e-8, 1e-10, 1e-3).run(0.0, y0, 200.0, times, keep)
    scipy = solve_ivp(model.rhs, (0, 200), y0, method="BDF", t_eval=times, rtol=1e-8, atol=1e-10).y.T
    assert np.abs(ours - scipy).max() < 1e-5


@pytest.mark.parametrize("mode", ["one-way", "monodisperse"])
def test_banded_jacobian_of_one_solved_variable(scene_factory, mode):
    """The batched Jacobian with one variable solved and the other held (the one-way model's
    prescribed v, or a monodisperse layer's fixed f), against dense finite differences of the
    residual with that variable held."""
    from continuum.model import ChuteModel, Numerics
    full, _ = _model(scene_factory, continuum={"cells": 12})
    rng = np.random.default_rng(2)
    v, f = np.linspace(0.2, 3.0, 12) + 0.1 * rng.random(12), rng.uniform(0.1, 0.9, 12)
    if mode == "one-way":
        model = ChuteModel(full.grid, full.p, full.r, full.theta, Numerics(cells=12), solve_momentum=False,
                           prescribed_velocity=lambda t, y: v)
        state, residual = f.copy(), lambda x: model.rhs_fields(v, x)
    else:
        model = ChuteModel(full.grid, full.p, full.r, full.theta, Numerics(cells=12), solve_segregation=False,
                           fixed_f=f)
        state, residual = v.copy(), lambda x: model.rhs_fields(x, f)
    assert model.size == 12
    reference = _finite_differences(residual, state)
    dense = _dense(model, model.jacobian(0.0, state))
    assert np.abs(reference).max() > 0
    assert np.allclose(dense, reference, rtol=1e-4, atol=1e-6 * np.abs(reference).max())
