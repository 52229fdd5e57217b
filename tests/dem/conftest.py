"""Tiny DEM scenes and session-wide runs shared by the DEM tests (real LAMMPS, one core)."""
from __future__ import annotations

import pytest

from lammps_inputs import run_scene


def tiny_scene(**overrides) -> dict:
    """A 6 d x 6 d, 10 d deep r = 2 LNB chute at 25 deg; overrides replace top-level keys,
    and `dem` entries are merged into the tiny DEM settings."""
    scene = {"name": "tiny-r2-lnb", "size_ratio": 2.0, "f_large": 0.5, "angle_deg": 25,
             "layer_height": 10, "initial": "lnb", "t_end": 40, "output_every": 2,
             "dem": {"box": [6, 6], "seed": 7, "t_settle": 15, "restart_every": 8}}
    dem = {**scene["dem"], **overrides.pop("dem", {})}
    return {**scene, **overrides, "dem": dem}


def quiet(_text: str) -> None:
    """Progress sink: tests keep their output clean."""


def lnb_scene() -> dict:
    """The tiny r = 2 LNB chute with the vertical-diffusion dump from t = 12 (frames 12..40)
    and the lateral dump every 2 time units."""
    return tiny_scene(dem={"diffusion_from": 12, "lateral_every": 2})


@pytest.fixture(scope="session")
def lnb_run(tmp_path_factory):
    """An unbroken r = 2 LNB run to t = 40 (the reference for physics and resume tests)."""
    out = tmp_path_factory.mktemp("lnb")
    record = run_scene(lnb_scene(), out, progress=quiet)
    return out, record


@pytest.fixture(scope="session")
def mono_run(tmp_path_factory):
    """A monodisperse 8 d layer at 25 deg run long enough to reach its steady velocity profile."""
    out = tmp_path_factory.mktemp("mono")
    scene = tiny_scene(name="tiny-mono", size_ratio=1.0, f_large=0.0, layer_height=8, initial="mixed",
                       t_end=200, dem={"restart_every": 50})
    record = run_scene(scene, out, progress=quiet)
    return out, record
