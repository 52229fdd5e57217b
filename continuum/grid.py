"""Mass (Lagrangian) vertical coordinate.

m(y) = integral_0^y phi dy' is the solid volume per unit base area below height y; the
layer holds M = m(h) in total. N cells of equal solid volume dm = M / N: cell j spans
[j dm, (j + 1) dm], its centre is at (j + 1/2) dm, face k at k dm (k = 0: the base,
k = N: the free surface). In this coordinate

  * the pressure is explicit and constant in time:
        P(m) = rho_p g cos(theta) (1 - a tan(theta)) (M - m);
  * the layer's solid volume is conserved by construction, and integral f_L dm (the
    large-species solid volume) by the flux form of the segregation equation;
  * heights are recovered from phi: dy = dm / phi.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from chute_core.species import RHO_P


@dataclass(frozen=True)
class MassGrid:
    cells: int
    solid_volume: float  # M, integral of phi dy over the layer, in d

    @property
    def dm(self) -> float:
        return self.solid_volume / self.cells

    @property
    def faces(self) -> np.ndarray:
        return self.dm * np.arange(self.cells + 1)

    @property
    def centres(self) -> np.ndarray:
        return self.dm * (np.arange(self.cells) + 0.5)

    def pressure(self, m, theta: float, a: float):
        """P(m) = rho_p g cos(theta) (1 - a tan(theta)) (M - m)."""
        return RHO_P * math.cos(theta) * (1.0 - a * math.tan(theta)) * (self.solid_volume - m)

    def heights(self, phi_centres):
        """(face heights, centre heights) from the cell solids fractions, y = 0 at the base.

        Works on the last axis, so a stack of snapshots (..., N) gives (..., N + 1), (..., N).
        """
        dy = self.dm / phi_centres
        faces = np.concatenate([np.zeros(dy.shape[:-1] + (1,)), np.cumsum(dy, axis=-1)], axis=-1)
        return faces, faces[..., :-1] + 0.5 * dy
