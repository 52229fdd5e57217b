# DEM box-size study (issue 13; config `box_study`, workflow/config/dem_box_size.yaml): the
# training scene's DEM at several boxes against the largest, with the seed noise beside it, from
# archived runs only. Left out, and named, until every box of the study is in this run.
import sys

BOX_STUDY = config.get("box_study")
BOX_SIZE_OUTPUTS = []
if BOX_STUDY:
    _missing = sorted(set(BOX_STUDY["boxes"]) - set(DEM_SCENES))
    if BOX_STUDY["reference"] not in BOX_STUDY["boxes"]:
        raise WorkflowError(f"config box_study.reference: {BOX_STUDY['reference']!r} must be one of box_study.boxes")
    if _missing:
        print(f"chute-seg: box_study: left out until these boxes have DEM in this run: {', '.join(_missing)}",
              file=sys.stderr)
    else:
        BOX_SIZE_OUTPUTS = [f"{RESULTS}/validation/dem_box_size.csv", f"{RESULTS}/validation/dem_box_size.png"]
        _replica_of = {reference: replica for replica, reference in REPLICAS.items() if replica in DEM_SCENES}

        localrules:
            dem_box_size,

        rule dem_box_size:
            input:
                profiles=[dem_file(s, "profiles.csv") for s in BOX_STUDY["boxes"]],
                timeseries=[dem_file(s, "timeseries.csv") for s in BOX_STUDY["boxes"]],
                runs=[dem_file(s, "run.json") for s in BOX_STUDY["boxes"]],
                replica_profiles=[dem_file(r, "profiles.csv") for r in _replica_of.values()],
                replica_timeseries=[dem_file(r, "timeseries.csv") for r in _replica_of.values()],
                # the model's time to steady state on it, for the cost of the reference box to steady state
                reference_scene=SCENES[BOX_STUDY["reference"]]["path"],
                closures=CLOSURE_SET,
            output:
                table=report(BOX_SIZE_OUTPUTS[0], caption="../report/dem_box_size.rst", category="Validation"),
                figure=report(BOX_SIZE_OUTPUTS[1], caption="../report/dem_box_size.rst", category="Validation"),
            params:
                study=BOX_STUDY,
                replica_of=_replica_of,
            log:
                f"{RESULTS}/validation/logs/dem_box_size.log",
            conda:
                "../../envs/continuum.yaml"
            script:
                "../scripts/dem_box_size.py"
