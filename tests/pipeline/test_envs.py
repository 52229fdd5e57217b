"""The conda environment files pin the same versions as requirements.txt."""
import re

import yaml

from tests.helpers import REPO


def pins(lines):
    found = {}
    for line in lines:
        match = re.match(r"^\s*([A-Za-z0-9_.\-]+)(\[[a-z,]+\])?==([^\s#]+)", line)
        if match:
            found[match.group(1).lower()] = match.group(3)
    return found


def test_conda_envs_match_requirements():
    required = pins((REPO / "requirements.txt").read_text().splitlines())
    assert {"numpy", "scipy", "pandas", "snakemake", "lammps"} <= set(required)
    for env_file in sorted((REPO / "envs").glob("*.yaml")):
        env = yaml.safe_load(env_file.read_text())
        pip_lines = [d for d in env["dependencies"] if isinstance(d, dict)][0]["pip"]
        env_pins = pins(pip_lines)
        assert env_pins, f"{env_file.name} pins nothing"
        for name, version in env_pins.items():
            assert required.get(name) == version, f"{env_file.name}: {name}=={version}, requirements.txt has {required.get(name)}"
