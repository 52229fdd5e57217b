"""A drag coefficient that falls with the packing: c(phi) = c (phi / phi_max)^(-n_phi).

    S = (phi / phi_max)^n_phi    (n_phi >= 0)

The paper takes c(phi) from Tripathi & Khakhar (2013), who find that c decreases with the
packing fraction phi but whose fitted form the paper does not reproduce; this power law has
that trend and is ours. Its effect is largest where phi drops, at the free surface.
"""
NAME = "packing_drag"
EQUATION = "S = (phi / phi_max)^n_phi"
SOURCE = "trend of Tripathi & Khakhar (2013) (c decreases with phi); the power law is ours"
NEUTRAL = {"n_phi": 0.0}


def factor(face, size_ratio, theta, params):
    return (face.phi / params.phi_max) ** params.n_phi
