"""Shared test helpers: the repository root, workflow scripts as modules, and a runner for
Snakemake in a scratch folder."""
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def workflow_script(name: str):
    """A workflow script (workflow/scripts/NAME.py) imported as a module, for its functions."""
    spec = importlib.util.spec_from_file_location(name, REPO / "workflow/scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_snakemake(*args, workdir: Path | None = None, check=True, timeout=900):
    """Run this repository's Snakefile; outputs go to workdir (a scratch folder) when given."""
    command = [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), *args]
    if workdir is not None:
        command += ["--directory", str(workdir)]
    # Jobs call `python -m ...`: the interpreter running the tests, as in an activated venv.
    env = dict(os.environ, PATH=os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")]))
    done = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=timeout, env=env)
    if check and done.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}")
    return done
