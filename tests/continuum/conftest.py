"""Shared scene builder for the continuum tests: small grids and short horizons."""
from __future__ import annotations

import copy

import pytest

BASE = dict(name="test", size_ratio=1.5, f_large=0.5, angle_deg=25.0, layer_height=12.0,
            initial="lnb", t_end=100.0, output_every=50.0, continuum={"cells": 40, "average": False})


def make_scene(**changes):
    """BASE with top-level keys replaced and the ``continuum`` mapping merged."""
    scene = copy.deepcopy(BASE)
    numerics = changes.pop("continuum", {})
    scene.update(changes)
    scene["continuum"] = {**scene["continuum"], **numerics}
    return scene


@pytest.fixture
def scene_factory():
    return make_scene
