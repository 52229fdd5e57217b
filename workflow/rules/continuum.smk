# Continuum stage: the scene the model runs (initial profile and amount of material from DEM
# where the scene has DEM), then the solver, two-way coupled and, on DEM scenes, one-way.


rule continuum_scene:
    input:
        # DEM's files where the scene has DEM, and the file of the closure set the model runs on
        # (the packaged `calibrated` set by default, the config's calibration where it calibrates;
        # none for `paper`): a new calibration reruns the model (Plan.closure_file)
        unpack(continuum_scene_inputs),
        scene=scene_file,
    output:
        scene=f"{RESULTS}/{{scene}}/continuum/scene.yaml",
        initial=f"{RESULTS}/{{scene}}/continuum/initial_fit.csv",
        alignment=f"{RESULTS}/{{scene}}/continuum/alignment.json",
    log:
        f"{RESULTS}/{{scene}}/logs/continuum_scene.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/continuum_scene.py"


rule continuum_oneway_scene:
    input:
        scene=rules.continuum_scene.output.scene,
        alignment=rules.continuum_scene.output.alignment,
        dem_profiles=lambda wildcards: dem_file(wildcards.scene, "profiles.csv"),
    output:
        scene=f"{RESULTS}/{{scene}}/continuum_oneway/scene.yaml",
        velocity=f"{RESULTS}/{{scene}}/continuum_oneway/prescribed_velocity.csv",
    log:
        f"{RESULTS}/{{scene}}/logs/continuum_oneway_scene.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/oneway_scene.py"


rule continuum_run:
    input:
        scene=f"{RESULTS}/{{scene}}/{{model}}/scene.yaml",
    output:
        profiles=f"{RESULTS}/{{scene}}/{{model}}/profiles.csv",
        timeseries=f"{RESULTS}/{{scene}}/{{model}}/timeseries.csv",
        run=f"{RESULTS}/{{scene}}/{{model}}/run.json",
    params:
        out=lambda wildcards: f"{scene_dir(wildcards)}/{wildcards.model}",
        console=CONSOLE,
    wildcard_constraints:
        model="continuum|continuum_oneway",
    log:
        f"{RESULTS}/{{scene}}/logs/{{model}}_run.log",
    benchmark:
        f"{RESULTS}/{{scene}}/benchmarks/{{model}}_run.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    conda:
        "../../envs/continuum.yaml"
    shell:
        # the log gets all of the solver's output, the console a progress line every 10 s
        "python -m continuum {input.scene} --out {params.out} 2>&1"
        " | python {params.console} progress --label '{wildcards.scene} {wildcards.model}' --log {log}"
