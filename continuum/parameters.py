"""Closure parameters of the model, their defaults and the source of each default.

Names follow the paper and SPEC. A scene overrides any of them under ``params``;
an unknown name is an error that lists the known ones.

    name     default           source
    mu_s     tan(20.16 deg)    paper, table SM1 (JFP friction, static)
    mu_m     tan(37.65 deg)    paper, table SM1 (JFP friction, limiting)
    I0       0.434             paper, table SM1
    phi_max  0.59              paper, table SM1 (dilatancy law)
    beta     0.16              paper, table SM1
    a        0.0               NOT in the paper: stress anisotropy P = (1 - a tan theta) * weight;
                               0 = isotropic; to be measured from DEM (P / sigma_yy)
    b        0.04              NOT in the paper: D = b gammadot d_mix^2; "values near 0.04 are
                               common in the literature" (SPEC); to be measured from DEM MSD
    c        3.0               NOT in the paper: drag coefficient in F = c pi eta d v; 3 is the
                               Stokes value; placeholder to be fitted on training scenes
    k        0.0               NOT in the paper: v_seg factor (1 - f_L)(1 + k f_L); 0 gives the
                               plain (1 - f_L) form; placeholder to be fitted on training scenes
    A, B     0.027, 0.028      paper (Yennemadi & Khakhar 2023), lift term of alpha
    c1, c2   20.3, 2.11        paper (Yennemadi & Khakhar 2023 refit of Jing et al. 2020 F(r))
    R1, R2   0.25, 4.17        paper, same fit
    a0, a1   from r            paper, table SM2 (g(f_L) cubic), see ``dilatancy.g_coefficients``
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace

from .dilatancy import g_coefficients
from chute_core.scene import Scene, SceneError


@dataclass(frozen=True)
class Parameters:
    """Every closure parameter of one run (dimensionless, d = g = 1, rho_p = 6/pi)."""

    mu_s: float = math.tan(math.radians(20.16))
    mu_m: float = math.tan(math.radians(37.65))
    I0: float = 0.434
    phi_max: float = 0.59
    beta: float = 0.16
    a: float = 0.0
    b: float = 0.04
    c: float = 3.0
    k: float = 0.0
    A: float = 0.027
    B: float = 0.028
    c1: float = 20.3
    c2: float = 2.11
    R1: float = 0.25
    R2: float = 4.17
    a0: float = 0.0
    a1: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


KNOWN_NAMES = tuple(f.name for f in fields(Parameters))

# name -> (test, allowed range as text); checked after overrides are applied.
_RANGES = {
    "mu_s": (lambda p: p.mu_s > 0, "mu_s > 0"),
    "mu_m": (lambda p: p.mu_m > p.mu_s, "mu_m > mu_s"),
    "I0": (lambda p: p.I0 > 0, "I0 > 0"),
    "phi_max": (lambda p: 0 < p.phi_max < 1, "0 < phi_max < 1"),
    "beta": (lambda p: p.beta >= 0, "beta >= 0"),
    "b": (lambda p: p.b > 0, "b > 0"),
    "c": (lambda p: p.c > 0, "c > 0"),
    "k": (lambda p: p.k > -1, "k > -1 (so that 1 + k f_L > 0)"),
}


def parameters_for(scene: Scene, warn=None) -> Parameters:
    """The parameters of a scene: defaults, g(f_L) coefficients for its size ratio, overrides.

    Raises SceneError for an unknown name, a non-numeric value, a value out of range, or a
    size ratio outside the g(f_L) table without a0 and a1 in ``params``.
    """
    overrides = dict(scene.params)
    unknown = sorted(set(overrides) - set(KNOWN_NAMES))
    if unknown:
        raise SceneError(f"scene '{scene.name}': field 'params' has unknown name(s) {unknown} "
                         f"(known: {', '.join(KNOWN_NAMES)})")
    for key, value in overrides.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise SceneError(f"scene '{scene.name}': field 'params.{key}' must be a finite number, "
                             f"got {value!r}")
    if scene.monodisperse:
        a0 = a1 = 0.0
    elif "a0" in overrides and "a1" in overrides:
        a0, a1 = overrides["a0"], overrides["a1"]
    else:
        try:
            a0, a1 = g_coefficients(scene.size_ratio, warn=warn)
        except ValueError as err:
            raise SceneError(f"scene '{scene.name}': field 'size_ratio' = {scene.size_ratio:g}: "
                             f"{err}; give both 'params.a0' and 'params.a1'") from None
    params = replace(Parameters(a0=a0, a1=a1), **{k: float(v) for k, v in overrides.items()})
    for name, (ok, allowed) in _RANGES.items():
        if not ok(params):
            raise SceneError(f"scene '{scene.name}': field 'params.{name}' = {getattr(params, name)!r} "
                             f"is out of range (allowed: {allowed})")
    if 1.0 - params.a * math.tan(scene.theta) <= 0:
        raise SceneError(f"scene '{scene.name}': field 'params.a' = {params.a!r} makes the pressure "
                         f"factor 1 - a tan(theta) <= 0 (allowed: a < 1/tan(theta))")
    return params
