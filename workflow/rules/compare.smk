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
