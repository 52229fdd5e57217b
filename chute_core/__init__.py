"""chute-seg core: what the DEM engine, the continuum model and the workflow share.

    chute_core.scene     the scene: its fields, checks and defaults (load_scene, Scene, SceneError)
    chute_core.species   species diameters, the mixture diameter d_mix, the particle density rho_p
    chute_core.layer     the free-surface and layer-height rules applied to binned profiles
    chute_core.contract  the data contract: column orders and atomic writers of the CSVs and run.json

Neither engine imports the other; both import this package. Importing it is light: no solver,
no scipy, no LAMMPS (pandas and numpy are imported only by the functions that need them).
"""
from .scene import Scene, SceneError, load_scene

__all__ = ["Scene", "SceneError", "load_scene"]
