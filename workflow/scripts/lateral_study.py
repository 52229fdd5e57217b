"""Rule lateral_study: the lateral index and the arrival of small spheres at the base, per run
with a lateral dump (chute_workflow.lateral_study)."""
from chute_core.contract import write_text_atomically
from chute_workflow.lateral_study import study

if __name__ == "__main__":
    inputs, params = snakemake.input, snakemake.params
    runs = [dict(scene=scene, size_ratio=params.size_ratios[k], f_large=params.f_large[k], box=params.boxes[k],
                 initial=params.initial[k], profiles=inputs.profiles[k], lateral_index=inputs.index[k])
            for k, scene in enumerate(params.scenes)]
    write_text_atomically(snakemake.output[0], study(runs).to_csv(index=False, float_format="%.4g"))
