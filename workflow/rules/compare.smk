# Comparison stage: per-scene error metrics and figures. Figures are their own rule, so a
# change to a figure never recomputes a model or a metric.


rule compare:
    input:
        unpack(comparison_inputs),
    output:
        metrics=f"{RESULTS}/{{scene}}/comparison/metrics.csv",
    log:
        f"{RESULTS}/{{scene}}/logs/compare.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/compare.py"


rule figures:
    input:
        unpack(comparison_inputs),
        unpack(replica_series_input),
    output:
        **{
            name: report(
                f"{RESULTS}/{{scene}}/figures/{name}.png",
                caption=f"../report/{name}.rst",
                category="Scenes",
                subcategory="{scene}",
                labels={"scene": "{scene}", "figure": name},
            )
            for name in FIGURES
        },
    params:
        figure_times=config["figure_times"],
    log:
        f"{RESULTS}/{{scene}}/logs/figures.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/figures.py"
