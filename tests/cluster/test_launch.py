"""How LAMMPS is started: the environment's mpiexec, or a site's launcher and LAMMPS named by
CHUTE_SEG_MPIEXEC and CHUTE_SEG_LMP (lammps_inputs/lammps_env.py), run for real."""
import re
import subprocess

import pytest

from lammps_inputs import lammps_env
from lammps_inputs.runner import Launch

pytestmark = pytest.mark.lammps
LJ = """units lj
lattice fcc 0.8442
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 box
mass 1 1.0
velocity all create 1.0 87287
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
fix 1 all nve
run 50
"""


def run(launch, tmp_path):
    (tmp_path / "in.lj").write_text(LJ)
    done = subprocess.run(launch.command("-in", "in.lj", "-log", "none"), cwd=tmp_path, capture_output=True,
                          text=True, env=lammps_env.subprocess_env(launch.threads), timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    return int(re.search(r"Loop time of \S+ on (\d+) procs", done.stdout).group(1))


def test_default_launch_is_the_wheels_mpiexec(monkeypatch, tmp_path):
    monkeypatch.delenv("CHUTE_SEG_MPIEXEC", raising=False)
    monkeypatch.delenv("CHUTE_SEG_LMP", raising=False)
    assert lammps_env.mpi_launch(2) == [str(lammps_env.mpiexec()), "-n", "2"]
    assert Launch(mpi=1).command("-in", "x")[0] == str(lammps_env.wheel_lmp())  # serial: no launcher
    assert run(Launch(mpi=2), tmp_path) == 2


def test_site_launcher_and_lammps_from_the_environment(monkeypatch, tmp_path):
    # a "site" launcher with its own options, and a "site" lmp: here the wheel's, named by path
    monkeypatch.setenv("CHUTE_SEG_MPIEXEC", f"{lammps_env.mpiexec()} -launcher fork")
    monkeypatch.setenv("CHUTE_SEG_LMP", str(lammps_env.wheel_lmp()))
    assert lammps_env.mpi_launch(3)[-3:] == ["fork", "-n", "3"]
    assert lammps_env.lmp_binary() == lammps_env.wheel_lmp()
    # a site build brings its own MPI: the wheel's library is kept off its loader path
    monkeypatch.delenv("LD_LIBRARY_PATH", raising=False)
    assert "LD_LIBRARY_PATH" not in lammps_env.subprocess_env(1)
    monkeypatch.delenv("CHUTE_SEG_LMP")
    assert lammps_env.subprocess_env(1)["LD_LIBRARY_PATH"] == str(lammps_env.mpi_library_dir())
    monkeypatch.setenv("CHUTE_SEG_LMP", str(lammps_env.wheel_lmp()))
    monkeypatch.setenv("LD_LIBRARY_PATH", str(lammps_env.mpi_library_dir()))  # as a site module would set it
    assert run(Launch(mpi=2), tmp_path) == 2


def test_a_missing_site_lammps_is_named(monkeypatch):
    monkeypatch.setenv("CHUTE_SEG_LMP", "/nowhere/lmp")
    with pytest.raises(lammps_env.LammpsNotFound, match="CHUTE_SEG_LMP='/nowhere/lmp'"):
        lammps_env.lmp_binary()
