# What-if sweeps: the model on a grid of scenes (continuum.sweep), one summary table and a
# map per pair of axes. Config: `sweeps: [workflow/sweeps/NAME.yaml, ...]`, each grid read
# strictly, every scene of it checked (continuum.sweep.check_grid) and the grid checked against
# workflow/schemas/sweep.schema.yaml here, when the workflow loads: a bad grid runs no job.
from chute_workflow.check import check_schema
from continuum.sweep import GridError, check_grid

SWEEP_SCHEMA = REPO / "workflow/schemas/sweep.schema.yaml"
SWEEPS = {}
for _grid in config.get("sweeps", []):
    _path = REPO / _grid
    try:
        check_schema(check_grid(_path)[0], SWEEP_SCHEMA, f"sweep grid {str(_path)!r}")
    except (GridError, PlanError) as error:
        raise WorkflowError(f"config 'sweeps': {error}") from None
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
