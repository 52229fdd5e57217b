"""JFP mu(I) friction law (Jop, Forterre & Pouliquen 2006) on the mixture inertial number.

    |tau_yx| = mu(I) P,   mu(I) = mu_s + (mu_m - mu_s) / (1 + I0 / I)
    I = |gammadot| d_mix / sqrt(P / rho_p),   d_mix = f_L d_L + f_S d_S

mu_s = tan 20.16 deg, mu_m = tan 37.65 deg, I0 = 0.434 (paper table SM1).
"""
from __future__ import annotations


def mu_of_I(inertial, mu_s: float, mu_m: float, I0: float):
    """mu(I), written as mu_s + (mu_m - mu_s) I / (I + I0) so that I = 0 is regular."""
    return mu_s + (mu_m - mu_s) * inertial / (inertial + I0)


def inertial_number_for_friction(mu: float, mu_s: float, mu_m: float, I0: float) -> float:
    """Inverse of mu(I): the uniform I of a steady layer with mu = tan(theta) / (1 - a tan(theta))."""
    if not mu_s < mu < mu_m:
        raise ValueError(f"mu = {mu:g} is outside (mu_s, mu_m) = ({mu_s:g}, {mu_m:g})")
    return I0 * (mu - mu_s) / (mu_m - mu)
