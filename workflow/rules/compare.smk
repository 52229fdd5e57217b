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
        unpack(model_band_input),
    output:
        **figure_outputs(FIGURES),
    params:
        figure_times=config["figure_times"],
    wildcard_constraints:
        scene=alternatives(set(SCENES) - set(SINGLE_SPECIES_SCENES)),
    log:
        f"{RESULTS}/{{scene}}/logs/figures.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/figures.py"


# One species: no f_L and no species-ycom figure (a line at 0, a single centre of mass).
use rule figures as figures_single_species with:
    output:
        **figure_outputs(SINGLE_SPECIES_FIGURES),
    wildcard_constraints:
        scene=alternatives(SINGLE_SPECIES_SCENES),


# Lateral structure (dem.lateral_every): maps of f_L across and along the flow at early times,
# and the lateral-structure index against time.
rule lateral_figures:
    input:
        maps=lambda wildcards: dem_file(wildcards.scene, "lateral.csv"),
        index=lambda wildcards: dem_file(wildcards.scene, "lateral_index.csv"),
        run=lambda wildcards: dem_file(wildcards.scene, "run.json"),
    output:
        **figure_outputs(LATERAL_FIGURES),
    wildcard_constraints:
        scene=alternatives(LATERAL_SCENES),
    log:
        f"{RESULTS}/{{scene}}/logs/lateral_figures.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/lateral_figures.py"
