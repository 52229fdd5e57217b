# DEM stage: generate the LAMMPS input, run it (resumable), bin its raw output into the contract CSVs.


# The DEM rules take the scene's DEM definition as a parameter, not the scene file as an
# input: editing a model-only key (continuum, params) must not rerun hours of DEM, while a
# changed DEM key reruns it through Snakemake's params trigger.


rule dem_generate:
    output:
        f"{RESULTS}/{{scene}}/dem/in.chute",
    params:
        scene=scene_file,
        definition=lambda wildcards: SCENES[wildcards.scene]["dem_definition"],
        out=lambda wildcards: f"{scene_dir(wildcards)}/dem",
    log:
        f"{RESULTS}/{{scene}}/logs/dem_generate.log",
    conda:
        "../../envs/dem.yaml"
    shell:
        "python -m lammps_inputs generate {params.scene} --out {params.out} > {log} 2>&1"


# OpenMP threads per MPI rank: `dem.threads` for the hooke_history contact only, whose pair
# style has an OpenMP version; `pair granular` (the default) has none, and threads given to it
# sat idle (lammps_inputs/README.md, throughput table), so it gets one and reserves no more.
DEM_THREADS = lambda wildcards: (
    config["dem"]["threads"]
    if (SCENES[wildcards.scene]["dem_definition"]["dem"] or {}).get("contact") == "hooke_history"
    else 1
)


# MPI ranks as the SLURM executor plugin documents them: `tasks` and an `mpi` resource. With
# `mpi` set the plugin submits `--ntasks=N` and runs the job script as it is, without wrapping it
# in a one-task `srun -n1` step (inside which mpiexec would wait for CPUs forever). The runner
# starts the ranks with `mpiexec -n N` (the wheel's MPICH; inside an allocation it starts them
# through srun on the job's CPUs) or with $CHUTE_SEG_MPIEXEC (e.g. "srun --mpi=pmi2"). The
# plugin refuses `mpi` with one task, so a serial run declares none.
DEM_MPI = {"mpi": "mpiexec"} if config["dem"]["mpi"] > 1 else {}


rule dem_run:
    input:
        lammps_input=rules.dem_generate.output[0],
    output:
        f"{RESULTS}/{{scene}}/dem/run.json",
    params:
        scene=scene_file,
        out=lambda wildcards: f"{scene_dir(wildcards)}/dem",
        console=CONSOLE,
    log:
        f"{RESULTS}/{{scene}}/logs/dem_run.log",
    benchmark:
        f"{RESULTS}/{{scene}}/benchmarks/dem_run.tsv"
    threads: lambda wildcards: DEM_THREADS(wildcards) * config["dem"]["mpi"]
    resources:
        mem_mb=config["dem"]["mem_mb"],
        runtime=config["dem"]["runtime_min"],
        tasks=config["dem"]["mpi"],
        cpus_per_task=DEM_THREADS,
        **DEM_MPI,
    conda:
        "../../envs/dem.yaml"
    shell:
        # Restart files stay in the output folder, so a killed run resumes when rerun. The log
        # gets all of the runner's output, the console a progress line every 10 s.
        "python -m lammps_inputs run {params.scene} --out {params.out} --raw-only"
        " --threads {resources.cpus_per_task} --mpi {resources.tasks} 2>&1"
        " | python {params.console} progress --label '{wildcards.scene} DEM' --log {log}"


rule dem_bin:
    input:
        run=rules.dem_run.output[0],
    output:
        profiles=f"{RESULTS}/{{scene}}/dem/profiles.csv",
        timeseries=f"{RESULTS}/{{scene}}/dem/timeseries.csv",
    params:
        out=lambda wildcards: f"{scene_dir(wildcards)}/dem",
    wildcard_constraints:
        scene=_alternatives(set(DEM_SCENES) - set(DIFFUSION_SCENES)),
    log:
        f"{RESULTS}/{{scene}}/logs/dem_bin.log",
    conda:
        "../../envs/dem.yaml"
    shell:
        "python -m lammps_inputs bin {params.out} > {log} 2>&1"


# A scene with dem.diffusion_from: the same binning also writes diffusion.csv.
use rule dem_bin as dem_bin_diffusion with:
    output:
        **rules.dem_bin.output,
        diffusion=f"{RESULTS}/{{scene}}/dem/diffusion.csv",
    wildcard_constraints:
        scene=_alternatives(DIFFUSION_SCENES),


rule dem_lateral:
    """The lateral-structure maps and index of a scene with dem.lateral_every (lammps_inputs/lateral.py)."""
    input:
        run=rules.dem_run.output[0],
    output:
        maps=f"{RESULTS}/{{scene}}/dem/lateral.csv",
        index=f"{RESULTS}/{{scene}}/dem/lateral_index.csv",
    params:
        out=lambda wildcards: f"{scene_dir(wildcards)}/dem",
    wildcard_constraints:
        scene=_alternatives(LATERAL_SCENES),
    log:
        f"{RESULTS}/{{scene}}/logs/dem_lateral.log",
    benchmark:
        f"{RESULTS}/{{scene}}/benchmarks/dem_lateral.tsv"
    conda:
        "../../envs/dem.yaml"
    shell:
        "python -m lammps_inputs lateral {params.out} > {log} 2>&1"


rule archive_dem:
    """Copy a finished DEM run (contract files, run record, benchmark, generated inputs) into the
    committed archive (config `dem_archive`); the pipeline then reads it and never reruns it."""
    input:
        profiles=rules.dem_bin.output.profiles,
        timeseries=rules.dem_bin.output.timeseries,
        run=rules.dem_run.output[0],
        benchmark=f"{RESULTS}/{{scene}}/benchmarks/dem_run.tsv",
        lammps_input=rules.dem_generate.output[0],
    output:
        **{part.split(".")[0]: f"{ARCHIVE}/{{scene}}/{part}" for part in DEM_PARTS},
        benchmark=f"{ARCHIVE}/{{scene}}/dem_run.tsv",
        lammps_input=f"{ARCHIVE}/{{scene}}/in.chute",
        scene=f"{ARCHIVE}/{{scene}}/scene.yaml",
    params:
        definition=lambda wildcards: SCENES[wildcards.scene]["dem_definition"],
    wildcard_constraints:
        scene=_alternatives(set(TO_ARCHIVE) - set(DIFFUSION_SCENES)),
    log:
        f"{RESULTS}/{{scene}}/logs/archive_dem.log",
    conda:
        "../../envs/continuum.yaml"
    script:
        "../scripts/archive_dem.py"


use rule archive_dem as archive_dem_diffusion with:
    input:
        **rules.archive_dem.input,
        diffusion=rules.dem_bin_diffusion.output.diffusion,
    output:
        **rules.archive_dem.output,
        diffusion=f"{ARCHIVE}/{{scene}}/diffusion.csv",
    wildcard_constraints:
        scene=_alternatives(set(TO_ARCHIVE) & set(DIFFUSION_SCENES)),


# The lateral tables of a run; an archived run of a scene with dem.lateral_every counts as
# archived only with them (chute_workflow.planning.is_archived).
rule archive_dem_lateral:
    input:
        maps=rules.dem_lateral.output.maps,
        index=rules.dem_lateral.output.index,
    output:
        maps=f"{ARCHIVE}/{{scene}}/lateral.csv",
        index=f"{ARCHIVE}/{{scene}}/lateral_index.csv",
    wildcard_constraints:
        scene=_alternatives(set(TO_ARCHIVE) & set(LATERAL_SCENES)),
    log:
        f"{RESULTS}/{{scene}}/logs/archive_dem_lateral.log",
    conda:
        "../../envs/continuum.yaml"
    shell:
        "(cp {input.maps} {output.maps} && cp {input.index} {output.index}) 2> {log}"


rule archive:
    """Target: archive every DEM run of this config that is not archived yet."""
    input:
        expand(f"{ARCHIVE}/{{scene}}/run.json", scene=TO_ARCHIVE),
        [f"{ARCHIVE}/{scene}/{part}" for scene in set(TO_ARCHIVE) & set(LATERAL_SCENES) for part in LATERAL_PARTS],
