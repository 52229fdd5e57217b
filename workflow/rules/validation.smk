# Validation stage (issue 5): the DEM's own rheology against the published one.
import os


rule rheology_fit:
    input:
        profiles=[dem_file(name, "profiles.csv") for name in RHEOLOGY_SCENES],
        scenes=[SCENES[name]["path"] for name in RHEOLOGY_SCENES],
        # beside the layer's profiles.csv; layers without dem.diffusion_from have none
        diffusion=[dem_file(name, "diffusion.csv") for name in RHEOLOGY_SCENES if name in DIFFUSION_SCENES],
    output:
        table=f"{RESULTS}/validation/rheology_fit.csv",
        points=f"{RESULTS}/validation/rheology_points.csv",
        diffusion=f"{RESULTS}/validation/diffusion_points.csv",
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


# The closure set `calibrated` (continuum/parameters.py, every model run's default) is the
# packaged copy of the repository's own calibration: the calibration writes it only when its
# results folder is this repository's results/, so a scratch run never changes the defaults.
CLOSURE_SET = os.path.relpath(REPO / "continuum/closure_sets/calibrated.yaml")
WRITES_CLOSURE_SET = Path(RESULTS).resolve() == (REPO / "results").resolve()


rule calibrate:
    input:
        unpack(calibration_inputs),
    output:
        calibration=f"{RESULTS}/validation/calibration.yaml",
        trace=f"{RESULTS}/validation/calibration_trace.csv",
        **({"closure_set": CLOSURE_SET} if WRITES_CLOSURE_SET else {}),
    params:
        rheology_layers=RHEOLOGY_SCENES,
        training=TRAINING_SCENES,
        fit=lambda wildcards: CALIBRATION.get("fit", ["c"]),
        measured=lambda wildcards: frozen_closure_names(),
        max_evaluations=lambda wildcards: CALIBRATION.get("max_evaluations", 60),
    log:
        f"{RESULTS}/validation/logs/calibrate.log",
    benchmark:
        f"{RESULTS}/validation/benchmarks/calibrate.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=120,
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/calibrate.py"


rule validation_table:
    input:
        metrics=rules.collect_metrics.output.metrics,
        dem_noise=[f"{RESULTS}/validation/dem_noise.csv"] if REPLICAS else [],
    output:
        report(
            f"{RESULTS}/validation/validation_metrics.csv",
            caption="../report/validation_metrics.rst",
            category="Validation",
        ),
    params:
        roles=lambda wildcards: {name: scene_role(name) for name in SCENES},
        size_ratios=lambda wildcards: {name: s["size_ratio"] for name, s in SCENES.items()},
    log:
        f"{RESULTS}/validation/logs/validation_table.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/validation_table.py"


rule dem_noise:
    input:
        unpack(seed_pair_inputs),
    output:
        f"{RESULTS}/validation/dem_noise.csv",
    params:
        pairs=SEED_PAIRS,
        missing=lambda wildcards: unmeasured_pairs(),
    log:
        f"{RESULTS}/validation/logs/dem_noise.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/dem_noise.py"


rule solids_fraction_check:
    input:
        profiles=[dem_file(name, "profiles.csv") for name in MIXTURE_DEM_SCENES],
        rheology=f"{RESULTS}/validation/rheology_fit.csv",
    output:
        table=f"{RESULTS}/validation/solids_fraction_check.csv",
        figure=report(
            f"{RESULTS}/validation/solids_fraction_check.png",
            caption="../report/solids_fraction_check.rst",
            category="Validation",
        ),
    params:
        scenes=MIXTURE_DEM_SCENES,
        size_ratios=[SCENES[name]["size_ratio"] for name in MIXTURE_DEM_SCENES],
        late_from=0.6,
        margin_d=4.0,
        margin_large=2.0,
        f_L_bins=10,
    log:
        f"{RESULTS}/validation/logs/solids_fraction_check.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/solids_fraction_check.py"
