"""Write the one-way coupled scene: the two-way scene with the velocity field prescribed
from DEM (no momentum equation is solved; the segregation equation uses DEM's v_x(y, t))."""
import logging
import os
from pathlib import Path

import yaml


def main(scene_path, dem_profiles, out_scene):
    raw = yaml.safe_load(Path(scene_path).read_text())
    raw["continuum"] = dict(raw.get("continuum") or {})
    new_dir = Path(out_scene).parent
    raw["continuum"]["prescribed_velocity"] = os.path.relpath(dem_profiles, new_dir)
    initial = raw.get("initial")
    if isinstance(initial, dict) and "profile_csv" in initial:  # paths stay relative to the scene file
        raw["initial"] = {"profile_csv": os.path.relpath(Path(scene_path).parent / initial["profile_csv"], new_dir)}
    new_dir.mkdir(parents=True, exist_ok=True)
    Path(out_scene).write_text(yaml.safe_dump(raw, sort_keys=False))
    logging.info("one-way scene: velocity from %s", dem_profiles)


if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    main(snakemake.input.scene, snakemake.input.dem_profiles, snakemake.output.scene)
