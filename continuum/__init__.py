"""chute-seg continuum model: the 1D transient two-way coupled segregation model.

    run_scene(scene_or_path, out_dir) -> dict   solve and write profiles.csv, timeseries.csv, run.json
    solve(scene_or_path) -> Solution            the same outputs as arrays (no files)

See continuum/README.md for the equations, parameters and numerics.
"""
from .integrator import IntegrationError
from .parameters import KNOWN_NAMES, Parameters
from chute_core.scene import Scene, SceneError, load_scene
from .solver import Solution, run_scene, solve

__all__ = ["IntegrationError", "KNOWN_NAMES", "Parameters", "Scene", "SceneError", "Solution",
           "load_scene", "run_scene", "solve"]
