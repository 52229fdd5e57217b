"""Where LAMMPS lives in this virtual environment, and how to start it without user setup.

The lammps wheel ships the `lmp` binary inside the package and links it against the
MPI library of the mpich wheel, which is not on the loader path of a fresh venv. Runs
use the binary as a subprocess with that folder added to LD_LIBRARY_PATH (robust: a
crash or an MPI launch never takes the Python process down). For the Python module,
`load_lammps()` preloads the MPI library first so `lammps.lammps()` can be created.

Two environment variables let a site use its own build instead (read at each launch):

    CHUTE_SEG_LMP       a LAMMPS executable (module, KOKKOS build...) with the GRANULAR package;
                        the wheel's MPI library is then kept off its loader path
    CHUTE_SEG_MPIEXEC   the MPI launcher, e.g. "srun --mpi=pmi2" or the site's mpirun; it is
                        called as `$CHUTE_SEG_MPIEXEC -n RANKS lmp ...` (default: the mpiexec of
                        this environment; inside a SLURM allocation the wheel's MPICH mpiexec
                        starts its ranks with srun within the job's CPUs, measured with
                        slurm-wlm 22.05)
"""
from __future__ import annotations

import ctypes
import os
import shlex
import shutil
import sys
from functools import lru_cache
from importlib import metadata
from pathlib import Path


class LammpsNotFound(RuntimeError):
    """The lammps wheel (or its MPI library) is not installed in this environment."""


@lru_cache(maxsize=None)
def mpi_library_dir() -> Path | None:
    """Folder of libmpi.so.* from the mpich wheel, or None where MPI comes from the system."""
    try:
        files = metadata.files("mpich") or []
    except metadata.PackageNotFoundError:
        return None
    for entry in files:
        if "libmpi.so" in entry.name:
            return Path(entry.locate()).resolve().parent
    return None


def site_lmp() -> Path | None:
    """The executable named by CHUTE_SEG_LMP, or None where the wheel's `lmp` is used."""
    name = os.environ.get("CHUTE_SEG_LMP", "").strip()
    if not name:
        return None
    found = shutil.which(name)
    if not found:
        raise LammpsNotFound(f"CHUTE_SEG_LMP={name!r}: no such executable (give a path or a name on PATH)")
    return Path(found)


def lmp_binary() -> Path:
    """The LAMMPS executable: CHUTE_SEG_LMP where set, else the wheel's."""
    return site_lmp() or wheel_lmp()


@lru_cache(maxsize=None)
def wheel_lmp() -> Path:
    try:
        import lammps
    except ImportError as err:
        raise LammpsNotFound('the lammps package is missing: pip install "lammps[mpi]"') from err
    binary = Path(lammps.__file__).with_name("lmp")
    if not binary.is_file():
        raise LammpsNotFound(f"no lmp executable next to {lammps.__file__}")
    return binary


def mpi_launch(ranks: int) -> list[str]:
    """The command prefix that starts `ranks` MPI ranks: CHUTE_SEG_MPIEXEC where set."""
    launcher = shlex.split(os.environ.get("CHUTE_SEG_MPIEXEC", "")) or [str(mpiexec())]
    return [*launcher, "-n", str(ranks)]


def mpiexec() -> Path:
    """mpiexec of the same environment (the mpich wheel puts it next to python)."""
    local = Path(sys.executable).with_name("mpiexec")
    found = local if local.is_file() else shutil.which("mpiexec")
    if not found:
        raise LammpsNotFound("no mpiexec in this environment; install lammps[mpi] or run with --mpi 1")
    return Path(found)


def subprocess_env(threads: int) -> dict[str, str]:
    """Environment for the LAMMPS subprocess: MPI library on the loader path, OpenMP threads."""
    env = dict(os.environ)
    lib = None if site_lmp() else mpi_library_dir()
    if lib is not None:
        env["LD_LIBRARY_PATH"] = os.pathsep.join(p for p in (str(lib), env.get("LD_LIBRARY_PATH")) if p)
    env["OMP_NUM_THREADS"] = str(threads)
    # threads sleep at barriers instead of spinning: on shared cores spinning made a 2-thread
    # run 10x slower than serial (measured here: 32 s against 2.8 s passive)
    env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    return env


def load_lammps(*cmdargs: str):
    """A lammps.lammps instance (Python library interface) in a fresh venv."""
    lib = mpi_library_dir()
    if lib is not None:
        # the versioned file: plain libmpi.so in the wheel is a linker script, not a library
        for candidate in sorted(lib.glob("libmpi.so.[0-9]*")):
            ctypes.CDLL(str(candidate), mode=ctypes.RTLD_GLOBAL)
            break
    from lammps import lammps
    return lammps(cmdargs=list(cmdargs) or ["-log", "none", "-screen", "none"])
