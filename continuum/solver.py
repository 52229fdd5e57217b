"""Solve a scene: build the model, integrate, average the outputs like DEM, report.

``solve(scene)`` returns a ``Solution`` (arrays); ``run_scene(scene, out_dir)`` also writes
profiles.csv, timeseries.csv and run.json (data contract, source = "continuum").

Regimes, decided before solving from mu_target = tan(theta) / (1 - a tan(theta)):
  mu_target <= mu_s   below yield: the layer stays at rest (creep at the scale eps), no
                      segregation equation is solved (no shear, so no flux)              -> "at_rest"
  mu_target >= mu_m   no friction can balance gravity: no steady state, the layer
                      accelerates (reported, with a warning; the run still completes) -> "no_steady_state"
  otherwise           "ok"; "failed" (with the reason) if the integrator cannot continue.
"""
from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field, asdict
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np
import pandas as pd
from scipy import sparse

from chute_core.contract import write_profiles, write_run_json, write_timeseries
from .grid import MassGrid
from .initial import initial_state
from .integrator import BandedBDF, IntegrationError
from .model import ChuteModel, Numerics
from .parameters import Parameters, closure_set_of, parameters_for
from .prescribed import PrescribedVelocity
from chute_core.scene import Scene, SceneError, load_scene

AVERAGE_WINDOW = 2.0     # time units, as DEM's fix ave/chunk windows and the paper
AVERAGE_SNAPSHOTS = 20
PROFILE_FIELDS = ("y", "f_L", "v_x", "phi", "P", "tau", "I", "gammadot")
NUMERIC_KEYS = ("cells", "rtol", "atol", "eps", "phi_min", "average", "first_step",
                "solid_volume_per_area", "prescribed_velocity", "max_steps", "wall_limit_s")


@dataclass
class Solution:
    """Outputs at ``times`` (K,): ``profiles[name]`` (K, N) at the cell centres,
    ``timeseries[name]`` (K,). Averaged over (t - 2, t] when ``averaged``."""
    times: np.ndarray
    profiles: dict[str, np.ndarray]
    timeseries: dict[str, np.ndarray]
    record: dict[str, Any] = field(default_factory=dict)


def numerics_for(scene: Scene) -> tuple[Numerics, dict[str, Any]]:
    """Numerics from the scene's ``continuum`` mapping (checked), and the remaining options."""
    raw = dict(scene.continuum or {})
    unknown = sorted(set(raw) - set(NUMERIC_KEYS))
    if unknown:
        raise SceneError(f"scene '{scene.name}': field 'continuum' has unknown key(s) {unknown} "
                         f"(known: {', '.join(NUMERIC_KEYS)})")
    checks = {
        "cells": (lambda x: isinstance(x, int) and not isinstance(x, bool) and x >= 4, "an integer >= 4"),
        "rtol": (lambda x: _positive(x) and x < 1, "0 < rtol < 1"),
        "atol": (_positive, "atol > 0"),
        "eps": (_positive, "eps > 0"),
        "phi_min": (lambda x: _positive(x) and x < 1, "0 < phi_min < phi_max"),
        "average": (lambda x: isinstance(x, bool), "true or false"),
        "first_step": (_positive, "first_step > 0"),
        "solid_volume_per_area": (_positive, "solid_volume_per_area > 0, in d"),
        "max_steps": (lambda x: isinstance(x, int) and x > 0, "a positive integer"),
        "wall_limit_s": (_positive, "wall_limit_s > 0"),
    }
    for key, value in raw.items():
        if key in checks and not checks[key][0](value):
            raise SceneError(f"scene '{scene.name}': field 'continuum.{key}' = {value!r} is out of "
                             f"range (allowed: {checks[key][1]})")
    numerics = Numerics(**{k: (float(v) if k not in ("cells", "average") else v)
                           for k, v in raw.items() if k in Numerics.__dataclass_fields__})
    options = {k: raw[k] for k in ("solid_volume_per_area", "prescribed_velocity", "max_steps",
                                    "wall_limit_s") if k in raw}
    return numerics, options


def _positive(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and x > 0


def regime(scene: Scene, params: Parameters) -> tuple[str, str]:
    """(status, message) from the balance of friction and gravity."""
    mu_target = math.tan(scene.theta) / (1.0 - params.a * math.tan(scene.theta))
    if mu_target <= params.mu_s:
        return "at_rest", (f"below yield: tan(theta)/(1 - a tan(theta)) = {mu_target:.4f} <= mu_s = "
                           f"{params.mu_s:.4f}; the layer stays at rest")
    if mu_target >= params.mu_m:
        return "no_steady_state", (f"no steady state: tan(theta)/(1 - a tan(theta)) = {mu_target:.4f} "
                                   f">= mu_m = {params.mu_m:.4f}; no friction mu(I) balances gravity "
                                   f"and the layer accelerates")
    return "ok", "steady flow possible"


def output_times(scene: Scene) -> np.ndarray:
    count = int(math.floor(scene.t_end / scene.output_every + 1e-9))
    return scene.output_every * np.arange(count + 1)


def _snapshots(times: np.ndarray, average: bool) -> tuple[np.ndarray, np.ndarray]:
    """(sample times, index of the output each belongs to), sorted by time."""
    if not average:
        return times, np.arange(len(times))
    offsets = AVERAGE_WINDOW * (np.arange(1, AVERAGE_SNAPSHOTS + 1) / AVERAGE_SNAPSHOTS - 1.0)
    samples = times[:, None] + offsets[None, :]
    owner = np.broadcast_to(np.arange(len(times))[:, None], samples.shape)
    keep = samples >= -1e-12
    samples, owner = np.maximum(samples[keep], 0.0), owner[keep]
    order = np.argsort(samples, kind="stable")
    return samples[order], owner[order]


def build_model(scene: Scene, params: Parameters, numerics: Numerics,
                options: Mapping[str, Any]) -> tuple[ChuteModel, np.ndarray]:
    """The model and its initial state for a scene."""
    solid_volume, f0 = initial_state(scene, params, numerics.cells, options.get("solid_volume_per_area"))
    grid = MassGrid(numerics.cells, solid_volume)
    prescribed = None
    if "prescribed_velocity" in options:
        prescribed = PrescribedVelocity.from_csv(options["prescribed_velocity"], scene)
    # Below yield there is no shear in the model's eps -> 0 limit, hence no segregation
    # flux and no diffusion: the species equation is left out (the creep at the eps scale
    # would only feed round-off into it, and it made Newton fail on fine grids).
    segregating = not scene.monodisperse and regime(scene, params)[0] != "at_rest"
    if prescribed is not None and not segregating:
        raise SceneError(f"scene '{scene.name}': field 'continuum.prescribed_velocity' leaves nothing "
                         "to solve in a monodisperse scene (no segregation equation)")
    model = ChuteModel(grid, params, scene.size_ratio, scene.theta, numerics,
                       solve_momentum=prescribed is None, solve_segregation=segregating,
                       fixed_f=None if segregating else f0, prescribed_velocity=prescribed)
    fields0 = {"v": np.zeros(numerics.cells), "f": f0}
    return model, model.join(**{k: fields0[k] for k in model.variables})


class _Accumulator:
    """Sums of the derived profiles and time series of the snapshots, per output."""

    def __init__(self, model: ChuteModel, count: int):
        self.model = model
        n = model.grid.cells
        self.sums = {name: np.zeros((count, n)) for name in PROFILE_FIELDS}
        self.series = {name: np.zeros(count) for name in ("ycom_L", "ycom_S", "v_avg")}
        self.counts = np.zeros(count)

    def add(self, times, states, owner):
        """Add a batch of snapshots (k, n) belonging to outputs ``owner`` (k,)."""
        model = self.model
        v, f = model.fields_batch(times, states)
        local = model.centre_state(v, f)
        y = model.grid.heights(local.phi)[1]
        values = {"y": y, "f_L": f, "v_x": v, "phi": local.phi,
                  "P": np.broadcast_to(model.p_centres, v.shape), "tau": np.abs(local.tau),
                  "I": local.inertial, "gammadot": local.gammadot}
        first = int(owner.min())
        rows = owner - first
        # summing matrix: output row <- its snapshots (np.add.at is far slower on 2-D data)
        collect = sparse.csr_matrix((np.ones(len(rows)), (rows, np.arange(len(rows)))),
                                    shape=(int(rows.max()) + 1, len(rows)))
        span = slice(first, first + collect.shape[0])
        for name, value in values.items():
            self.sums[name][span] += collect @ value
        # integral(y phi f dy) = sum(y f dm); the mass-weighted depth mean weights by phi dy = dm
        with np.errstate(invalid="ignore", divide="ignore"):
            series = {"ycom_L": np.sum(y * f, axis=1) / np.sum(f, axis=1),
                      "ycom_S": np.sum(y * (1.0 - f), axis=1) / np.sum(1.0 - f, axis=1),
                      "v_avg": np.mean(v, axis=1)}
        for name, value in series.items():
            self.series[name][span] += collect @ value
        self.counts[span] += collect @ np.ones(len(rows))

    def means(self):
        """Means per output; outputs never reached (failed run) are NaN and dropped by the caller."""
        c = np.where(self.counts > 0, self.counts, np.nan)
        return ({k: v / c[:, None] for k, v in self.sums.items()},
                {k: v / c for k, v in self.series.items()})


def solve(scene_or_path: Scene | str | Path | Mapping[str, Any], progress: Callable[[float], None] | None = None,
          warn: Callable[[str], None] | None = None) -> Solution:
    """Solve a scene and return the (averaged) outputs with the run record."""
    warn = warn or (lambda message: warnings.warn(message, stacklevel=2))
    scene = scene_or_path if isinstance(scene_or_path, Scene) else load_scene(scene_or_path)
    params = parameters_for(scene, warn=warn)
    numerics, options = numerics_for(scene)
    if numerics.phi_min >= params.phi_max:
        raise SceneError(f"scene '{scene.name}': field 'continuum.phi_min' = {numerics.phi_min} must be "
                         f"below phi_max = {params.phi_max}")
    status, message = regime(scene, params)
    if status == "no_steady_state":
        warn(message)
    model, state0 = build_model(scene, params, numerics, options)
    f_initial = float(np.mean(model.fields(0.0, state0)[1]))  # equal-mass cells
    if abs(f_initial - scene.f_large) > 0.01:
        warn(f"the initial profile holds f_L^T = {f_initial:.4f}, not the scene's f_large = "
             f"{scene.f_large:g}; the profile is used as given")
    times = output_times(scene)
    samples, owner = _snapshots(times, numerics.average)
    acc = _Accumulator(model, len(times))
    bounds = {"f_min": math.inf, "f_max": -math.inf}

    def track(t, state):
        if model.solve_segregation:
            f = model.split(state)["f"]
            bounds["f_min"], bounds["f_max"] = min(bounds["f_min"], f.min()), max(bounds["f_max"], f.max())

    integrator = BandedBDF(model.rhs, model.jacobian, model.bandwidth, numerics.rtol, numerics.atol,
                        numerics.first_step, max_steps=options.get("max_steps", 200_000))
    wall0, cpu0 = time.perf_counter(), time.process_time()
    t_reached, state = 0.0, state0
    track(0.0, state0)
    try:
        t_reached, state = integrator.run(
            0.0, state0, scene.t_end, samples,
            on_samples=lambda ts, ys, first: acc.add(ts, ys, owner[first:first + len(ts)]),
            on_step=track, progress=progress, wall_limit=options.get("wall_limit_s"))
    except IntegrationError as err:
        t_reached, state = integrator.t, integrator.y
        status, message = "failed", f"integration failed: {err}"
        warn(message)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    done = acc.counts > 0
    profiles, series = acc.means()
    profiles = {k: v[done] for k, v in profiles.items()}
    series = {k: v[done] for k, v in series.items()}
    v_end, f_end = model.fields(t_reached, state)
    large0 = float(np.sum(model.fields(0.0, state0)[1]) * model.grid.dm)
    large_end = float(np.sum(f_end) * model.grid.dm)
    record = {
        "scene": scene.name, "source": "continuum", "status": status, "message": message,
        "completed": status != "failed", "t_reached": t_reached,
        "parameters": params.as_dict(), "closures": closure_set_of(scene).record(scene.params),
        "numerics": asdict(numerics),
        "average": {"enabled": numerics.average, "window": AVERAGE_WINDOW, "snapshots": AVERAGE_SNAPSHOTS},
        "equations": {"momentum": model.solve_momentum, "segregation": model.solve_segregation},
        "cells": numerics.cells, "rtol": numerics.rtol, "atol": numerics.atol,
        "solid_volume_per_area": model.grid.solid_volume,
        "layer_height_settled": scene.layer_height, "f_large_initial": large0 / model.grid.solid_volume,
        "solver": {"method": "variable-order BDF (NDF), banded Newton", **asdict(integrator.stats)},
        "wall_s": wall, "cpu_s": cpu,
        "conservation": {"large_volume_initial": large0, "large_volume_final": large_end,
                         "relative_error": abs(large_end - large0) / large0 if large0 > 0 else 0.0},
        "bounds": {k: (float(v) if math.isfinite(v) else None) for k, v in bounds.items()},
        "final": {"v_surface": float(v_end[-1]), "height": float(model.grid.heights(
            model.centre_state(v_end, f_end).phi)[0][-1])},
    }
    if "prescribed_velocity" in options:
        record["prescribed_velocity"] = str(options["prescribed_velocity"])
    return Solution(times[done], profiles, series, record)


def run_scene(scene_or_path: Scene | str | Path | Mapping[str, Any], out_dir: str | Path,
              progress: Callable[[float], None] | None = None,
              warn: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Solve a scene and write DIR/profiles.csv, DIR/timeseries.csv and DIR/run.json.

    Returns the run.json record. Scene errors (SceneError) are raised before any solving.
    """
    out = Path(out_dir)
    solution = solve(scene_or_path, progress=progress, warn=warn)
    k, n = solution.profiles["y"].shape
    profiles = pd.DataFrame({"source": "continuum", "t": np.repeat(solution.times, n),
                             **{name: solution.profiles[name].reshape(-1) for name in PROFILE_FIELDS}})
    series = pd.DataFrame({"source": "continuum", "t": solution.times, **solution.timeseries})
    write_profiles(profiles, out / "profiles.csv")
    write_timeseries(series, out / "timeseries.csv")
    record = dict(solution.record, outputs=k, files=["profiles.csv", "timeseries.csv", "run.json"])
    write_run_json(record, out / "run.json")
    return record
