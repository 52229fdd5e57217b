"""Write the scene the continuum model runs, its initial profile and its alignment with DEM
(rule continuum_scene; the preparation itself: chute_workflow.model_scene)."""
import logging

from chute_workflow.comparison import write_alignment
from chute_workflow.model_scene import prepare, write_scene

if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    # where the config calibrates: that calibration file as the closure set, as the job sees it
    # (relative to the working directory, where every job runs)
    raw, alignment = prepare(snakemake.input.scene, snakemake.output.initial, snakemake.input.get("dem_profiles"),
                             snakemake.input.get("dem_run"), closures=snakemake.input.get("calibration"))
    write_alignment(alignment, snakemake.output.alignment)
    write_scene(raw, snakemake.output.scene)
