"""The paper's segregation flux, as stated: constant drag coefficient c, no asymmetry.

    S = 1:   v_seg = U (1 - f_L)

Source: Tripathi et al. (2021), as used by the paper (its c, like its k, is not given a value;
see ``continuum/parameters.py``).
"""
NAME = "paper"
EQUATION = "S = 1"
SOURCE = "the paper (Tripathi et al. 2021 particle-force model), c constant, k = 0"
NEUTRAL: dict[str, float] = {}


def factor(face, size_ratio, theta, params):
    return 1.0
