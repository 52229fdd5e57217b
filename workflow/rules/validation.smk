# Validation stage (issue 5): the DEM's own rheology against the published one.


rule rheology_fit:
    input:
        profiles=expand(f"{RESULTS}/{{scene}}/dem/profiles.csv", scene=RHEOLOGY_SCENES),
        scenes=[SCENES[name]["path"] for name in RHEOLOGY_SCENES],
    output:
        table=f"{RESULTS}/validation/rheology_fit.csv",
        points=f"{RESULTS}/validation/rheology_points.csv",
        figure=report(
            f"{RESULTS}/validation/rheology_fit.png",
            caption="../report/rheology_fit.rst",
            category="Validation",
        ),
    params:
        margin=4.0,
    log:
        f"{RESULTS}/validation/logs/rheology_fit.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/rheology_fit.py"
