"""Dilatancy: solids fraction phi of the mixture.

    phi = g(f_L) * phi_th(I),   phi_th(I) = max(phi_max - beta I, phi_min)
    g(f_L) = 1 - (a0 + a1) f_L + a0 f_L^2 + a1 f_L^3          (g(0) = g(1) = 1)

phi_max, beta: paper table SM1 (Tripathi & Khakhar 2011). a0, a1: paper table SM2, fitted
to DEM for r = 1.5 ... 3; other r inside the table are interpolated linearly in r (with a
warning, the paper gives no law between the points), r = 1 gives g = 1, and r outside the
table is an error unless the scene gives a0 and a1.

Bound near the free surface: P -> 0 there, so I -> infinity and phi_max - beta I would turn
negative. phi_th is floored at phi_min (a numerics setting, default 0.1 here), i.e. the
dilatancy law is used only for I <= (phi_max - phi_min) / beta (3.1 with the defaults, far
above the I ~ 0.3 to 1 of the flows studied); beyond it the layer is a loose, still
positive, solids fraction and mu(I) keeps rising towards mu_m.

Inversion in the mass coordinate m (dm = phi dy): the solver knows w = dv/dm, not
gammadot = dv/dy = phi w. With X = |w| d_mix / sqrt(P / rho_p), I = phi X, and the dense
branch phi = g (phi_max - beta phi X) solves in closed form to phi = g phi_max / (1 + g beta X).
"""
from __future__ import annotations

import numpy as np

# Paper table SM2: size ratio -> (a0, a1).
G_TABLE = {1.5: (-0.06, -0.05), 1.75: (0.01, -0.13), 2.0: (0.08, -0.25),
           2.5: (0.20, -0.41), 3.0: (0.40, -0.59)}


def g_coefficients(size_ratio: float, warn=None) -> tuple[float, float]:
    """(a0, a1) of g(f_L) for a size ratio: table value, linear interpolation, or ValueError."""
    if size_ratio == 1.0:
        return 0.0, 0.0
    if size_ratio in G_TABLE:
        return G_TABLE[size_ratio]
    ratios = np.array(sorted(G_TABLE))
    if not ratios[0] < size_ratio < ratios[-1]:
        raise ValueError(f"g(f_L) coefficients are tabulated for r = {ratios[0]:g} ... "
                         f"{ratios[-1]:g} only (paper table SM2)")
    a0 = float(np.interp(size_ratio, ratios, [G_TABLE[r][0] for r in ratios]))
    a1 = float(np.interp(size_ratio, ratios, [G_TABLE[r][1] for r in ratios]))
    if warn is not None:
        warn(f"g(f_L) coefficients at r = {size_ratio:g} interpolated linearly in r from paper "
             f"table SM2: a0 = {a0:.4f}, a1 = {a1:.4f}")
    return a0, a1


def g_of_f(f_large, a0: float, a1: float):
    """g(f_L) = 1 - (a0 + a1) f + a0 f^2 + a1 f^3 (evaluated in Horner form)."""
    return 1.0 + f_large * (f_large * (a0 + a1 * f_large) - (a0 + a1))


def solids_fraction(X, g, phi_max: float, beta: float, phi_min: float):
    """phi from X = |dv/dm| d_mix / sqrt(P/rho_p) (see module docstring); I = phi X."""
    return np.maximum(g * phi_max / (1.0 + g * beta * X), g * phi_min)
