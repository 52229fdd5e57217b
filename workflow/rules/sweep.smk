# What-if sweeps: the model on a grid of scenes (continuum.sweep), one summary table and a
# map per pair of axes. Config: `sweeps: [workflow/sweeps/NAME.yaml, ...]`, each grid checked
# against workflow/schemas/sweep.schema.yaml here and every scene of it by the sweep itself.
import yaml

SWEEP_SCHEMA = REPO / "workflow/schemas/sweep.schema.yaml"
SWEEPS = {}
for _grid in config.get("sweeps", []):
    _path = REPO / _grid
    if not _path.is_file():
        raise WorkflowError(f"config: sweeps: {_grid}: no such file")
    validate(yaml.safe_load(_path.read_text()), SWEEP_SCHEMA)
    SWEEPS[_path.stem] = _path
SWEEP_OUTPUTS = [f"{RESULTS}/sweeps/{name}/summary.csv" for name in SWEEPS]


rule sweep:
    input:
        grid=lambda wildcards: SWEEPS[wildcards.sweep],
    output:
        summary=f"{RESULTS}/sweeps/{{sweep}}/summary.csv",
        record=f"{RESULTS}/sweeps/{{sweep}}/sweep.json",
    params:
        out=lambda wildcards: f"{RESULTS}/sweeps/{wildcards.sweep}",
    log:
        f"{RESULTS}/sweeps/{{sweep}}/sweep.log",
    benchmark:
        f"{RESULTS}/sweeps/{{sweep}}/benchmark.tsv"
    # not workflow.cores: a cluster profile gives no --cores, and reading it then fails the
    # whole workflow at load; Snakemake caps a rule's threads at --cores where it runs locally
    threads: 2
    resources:
        mem_mb=2000,
        runtime=60,
    conda:
        "../../envs/continuum.yaml"
    shell:
        "python -m continuum.sweep {input.grid} --out {params.out} --cores {threads} --quiet > {log} 2>&1"
