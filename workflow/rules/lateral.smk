# Lateral structure (config `lateral_study: true`, workflow/config/dem_lateral.yaml): per run with
# a lateral dump, its index and when small spheres reached the base, from archived runs only.
# Left out, and named, until every such run of the config is in this run.
LATERAL_STUDY_OUTPUTS = []
if config.get("lateral_study") and LATERAL_SCENES:
    LATERAL_STUDY_OUTPUTS = [f"{RESULTS}/validation/lateral_study.csv"]

    localrules:
        lateral_study,

    rule lateral_study:
        input:
            profiles=[dem_file(n, "profiles.csv") for n in LATERAL_SCENES],
            index=[dem_file(n, "lateral_index.csv") for n in LATERAL_SCENES],
        output:
            LATERAL_STUDY_OUTPUTS[0],
        params:
            scenes=LATERAL_SCENES,
            size_ratios=[SCENES[n]["size_ratio"] for n in LATERAL_SCENES],
            f_large=[SCENES[n]["dem_definition"]["f_large"] for n in LATERAL_SCENES],
            boxes=[SCENES[n]["dem_definition"]["dem"]["box"][0] for n in LATERAL_SCENES],
            initial=[SCENES[n]["dem_definition"]["initial"] for n in LATERAL_SCENES],
        log:
            f"{RESULTS}/validation/logs/lateral_study.log",
        conda:
            "../../envs/continuum.yaml"
        script:
            "../scripts/lateral_study.py"
