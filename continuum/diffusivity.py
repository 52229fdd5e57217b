"""Shear-induced diffusivity (Tripathi et al. 2021; Sahu et al. 2023).

    D = b |gammadot| d_mix^2,   d_mix = f_L d_L + f_S d_S

b is not stated in the paper; default 0.04 ("values near 0.04 are common in the
literature"), to be measured from DEM (mean-square displacement against gammadot d_mix^2).
"""
from __future__ import annotations

import numpy as np

from chute_core.species import mixture_diameter


def diffusivity(gammadot, f_large, size_ratio: float, b: float):
    """D = b |gammadot| d_mix^2."""
    return b * np.abs(gammadot) * mixture_diameter(f_large, size_ratio) ** 2
