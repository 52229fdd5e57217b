"""chute-seg workflow library: what the Snakemake rules and scripts share.

    chute_workflow.planning    the plan of a run (scenes checked, roles, replicas, archive)
    chute_workflow.comparison  model against DEM: base alignment, norms, DEM noise

It sits above both engines (it may import continuum and lammps_inputs); the engines never
import it.
"""
