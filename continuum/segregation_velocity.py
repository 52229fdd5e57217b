"""Particle-force segregation velocity of the large species (Tripathi et al. 2021).

    v_seg = m_L g cos(theta) / (c pi eta d_L) * alpha * (1 - f_L)(1 + k f_L)
    alpha = [F(r) - 1] [1 + (A - B r) tan(theta)]           (Yennemadi & Khakhar 2023)
    F(r)  = phi [1 - c1 exp(-r / R1)] [1 + c2 exp(-r / R2)]  (Jing et al. 2020 form)

A = 0.027, B = 0.028, c1 = 20.3, c2 = 2.11, R1 = 0.25, R2 = 4.17 (paper). m_L = rho_p pi d_L^3 / 6,
d_L = r. c: see ``drag``; k: a placeholder, default 0.

The solver uses the mobility U = m_L g cos(theta) alpha / (c pi eta d_L), so that
v_seg = U (1 - f_L)(1 + k f_L) and the upwinded flux can keep 0 <= f_L <= 1.
"""
from __future__ import annotations

import math

from chute_core.species import RHO_P

from .drag import drag_coefficient
from .parameters import Parameters


def buoyancy_ratio(phi, size_ratio: float, p: Parameters):
    """F(r) = phi [1 - c1 exp(-r/R1)] [1 + c2 exp(-r/R2)]."""
    return phi * (1.0 - p.c1 * math.exp(-size_ratio / p.R1)) * (1.0 + p.c2 * math.exp(-size_ratio / p.R2))


def alpha(phi, size_ratio: float, theta: float, p: Parameters):
    """Net upward force over weight of a large particle: [F(r) - 1][1 + (A - B r) tan(theta)]."""
    return (buoyancy_ratio(phi, size_ratio, p) - 1.0) * (1.0 + (p.A - p.B * size_ratio) * math.tan(theta))


def mobility(phi, eta, size_ratio: float, theta: float, p: Parameters):
    """U = m_L g cos(theta) alpha / (c pi eta d_L); v_seg = U (1 - f_L)(1 + k f_L)."""
    mass_over_pi_d = RHO_P * size_ratio ** 2 / 6.0  # m_L / (pi d_L) with m_L = rho_p pi r^3 / 6
    return mass_over_pi_d * math.cos(theta) * alpha(phi, size_ratio, theta, p) / (
        drag_coefficient(phi, p.c) * eta)

