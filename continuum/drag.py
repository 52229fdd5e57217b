"""Drag on a large particle moving through the mixture relative to it.

    F_drag = c pi eta d_L v_seg    (Stokes-like; eta = |tau_yx| / |gammadot|)

The paper takes c(phi) from Tripathi & Khakhar (2013) without stating its values. Here c is
a constant parameter, default 3 (the Stokes value 3 pi eta d v): a placeholder to be fitted
by the validation campaign on training scenes.
"""
from __future__ import annotations


def drag_coefficient(phi, c: float):
    """c(phi); constant in this model (the paper's phi dependence is not published)."""
    del phi  # kept in the signature: a fitted c(phi) replaces this body
    return c
