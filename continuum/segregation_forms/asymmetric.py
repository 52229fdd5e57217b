"""Asymmetric segregation flux: the (1 + k f_L) factor of the particle-force model.

    S = 1 + k f_L      (k > -1, so S > 0)

k > 0 makes the flux largest where large spheres dominate: small spheres percolate down
through a large-rich region faster than large ones rise through a small-rich one, the
asymmetry DEM shows (Gajjar & Gray 2014 use an asymmetric flux for this; the factor
(1 + k f_L) is the one of Tripathi et al. 2021, which the paper cites with k not given).
"""
NAME = "asymmetric"
EQUATION = "S = 1 + k f_L"
SOURCE = "Tripathi et al. (2021) factor (1 + k f_L); k fitted here"
NEUTRAL = {"k": 0.0}


def factor(face, size_ratio, theta, params):
    return 1.0 + params.k * face.f_large
