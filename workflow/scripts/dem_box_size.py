"""Rule dem_box_size: the DEM box-size table and figure (chute_workflow.box_size)."""
import logging

from chute_core.contract import write_text_atomically
from chute_core.yamlfile import load_yaml
from chute_workflow.box_size import (figure, model_settling_time, study, with_cost_to_steady, with_error_uncertainty,
                                     with_recommendation)

if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    inputs, params = snakemake.input, snakemake.params
    scenes = list(params.study["boxes"])
    replicas = list(params.replica_of)
    boxes = []
    for i, scene in enumerate(scenes):
        replica = None
        if scene in params.replica_of:
            j = replicas.index(scene)
            replica = {"profiles": inputs.replica_profiles[j], "timeseries": inputs.replica_timeseries[j]}
        boxes.append(dict(scene=scene, box=float(params.study["boxes"][scene]), profiles=inputs.profiles[i],
                          timeseries=inputs.timeseries[i], run=inputs.runs[i], replica=replica))
    table = study(boxes, params.study["reference"], float(params.study["t_max"]))
    table, why = with_recommendation(table)
    logging.info("recommended box: %s (%s)", table.loc[table["recommended"], "box"].tolist(), why)
    t_steady, closures = model_settling_time(load_yaml(inputs.reference_scene))
    logging.info("model settles the reference scene at t = %.0f (closure set %s, form %s)", t_steady,
                 closures.get("set"), closures.get("form"))
    table = with_error_uncertainty(with_cost_to_steady(table, t_steady))
    write_text_atomically(snakemake.output.table, table.to_csv(index=False, float_format="%.6g"))
    figure(table, snakemake.output.figure)
