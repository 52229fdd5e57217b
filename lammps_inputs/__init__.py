"""chute-seg DEM: LAMMPS inputs for a periodic bumpy-base chute scene, runs, and binning.

Python API (the command line `python -m lammps_inputs generate|run|bin` wraps it):
    load_dem_settings(scene) -> DemSettings     validate the scene's dem: mapping
    generate(scene, out_dir) -> setup dict      write the LAMMPS inputs
    run_scene(scene_or_path, out_dir, threads=1, mpi=1, raw_only=False) -> run.json record
    write_contract(out_dir)                     raw LAMMPS outputs -> profiles.csv, timeseries.csv
                                                (and diffusion.csv with dem.diffusion_from)
    bin_outputs(out_dir) -> (profiles, timeseries) DataFrames, nothing written
    load_lammps(*cmdargs) -> lammps.lammps      the Python library interface, MPI preloaded
"""
from .binning import bin_outputs, write_contract
from .generate import generate
from .lammps_env import load_lammps
from .runner import run_scene
from .settings import DemSettings, load_dem_settings

__all__ = ["DemSettings", "bin_outputs", "generate", "load_dem_settings", "load_lammps", "run_scene",
           "write_contract"]
