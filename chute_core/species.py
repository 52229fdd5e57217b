"""The two species and the mixture, in the units every engine uses.

Units: the small sphere's diameter d_S = 1, gravity g = 1, particle density rho_p = 6/pi
(so a small sphere has mass 1); times in (d_S/g)^1/2. The large species has d_L = r.

    d_mix = f_L r + (1 - f_L)      the volume-weighted mixture diameter (the paper's d_mix)
"""
from __future__ import annotations

import math

from .scene import Scene

RHO_P = 6.0 / math.pi  # particle density: a small sphere of diameter 1 has mass 1


def species_diameters(scene: Scene) -> dict[str, float]:
    """Flowing species present in the scene: 'S' (d = 1) and/or 'L' (d = r)."""
    if scene.size_ratio == 1.0 or scene.f_large == 0.0:
        return {"S": 1.0}
    if scene.f_large == 1.0:
        return {"L": scene.size_ratio}
    return {"S": 1.0, "L": scene.size_ratio}


def mixture_diameter(f_large, size_ratio: float):
    """d_mix = f_L r + (1 - f_L) (small diameter 1); f_large may be an array."""
    return 1.0 + (size_ratio - 1.0) * f_large
