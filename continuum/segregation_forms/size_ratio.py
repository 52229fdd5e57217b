"""A drag coefficient that depends on the size ratio: c(r) = c r^q.

    S = r^(-q):   v_seg = U (1 - f_L) r^(-q),  U with the constant c

The paper's F(r) and alpha carry the size-ratio dependence of the segregation force; the
drag c pi eta d_L v grows with d_L = r alone. DEM of large spheres among small ones finds the
segregation velocity to rise less than that with r beyond r ~ 2 (Jing et al. 2020 measure the
force; the drag at large r is not given), so q is fitted. The form is ours; q = 0 is the paper.
"""
NAME = "size_ratio"
EQUATION = "S = r^(-q)"
SOURCE = "ours: c(r) = c r^q, q fitted on training scenes at several r"
NEUTRAL = {"q": 0.0}


def factor(face, size_ratio, theta, params):
    return size_ratio ** (-params.q)
