"""Write the scene the continuum model runs, its initial profile and its alignment with DEM
(rule continuum_scene; the preparation itself: chute_workflow.model_scene)."""
import logging
from pathlib import Path

import yaml

from chute_workflow.comparison import write_alignment
from chute_workflow.model_scene import prepare, write_scene

if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    calibration = snakemake.input.get("calibration")
    calibrated = yaml.safe_load(Path(calibration).read_text())["params"] if calibration else None
    raw, alignment = prepare(snakemake.input.scene, snakemake.output.initial, snakemake.input.get("dem_profiles"),
                             snakemake.input.get("dem_run"), calibrated)
    write_alignment(alignment, snakemake.output.alignment)
    write_scene(raw, snakemake.output.scene)
