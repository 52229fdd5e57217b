"""Rule front_or_percolation: when small spheres reach the base of each LNB mixture, in DEM
and in the models (chute_workflow.percolation)."""
import pandas as pd

from chute_core.contract import write_text_atomically
from chute_workflow.comparison import base_offset, model_in_dem_coordinates
from chute_workflow.percolation import comparison_row

if __name__ == "__main__":
    inputs, params = snakemake.input, snakemake.params
    rows = []
    for k, scene in enumerate(params.scenes):
        models = {"model": model_in_dem_coordinates(pd.read_csv(inputs.model_profiles[k]),
                                                    base_offset(inputs.alignment[k]), ["y"])}
        if params.oneway[k]:
            models["oneway"] = model_in_dem_coordinates(pd.read_csv(params.oneway[k]),
                                                        base_offset(inputs.alignment[k]), ["y"])
        rows.append({"scene": scene, "role": params.roles[k], "size_ratio": params.size_ratios[k],
                     "f_large": params.f_large[k],
                     **comparison_row(pd.read_csv(inputs.dem_profiles[k]), models, params.size_ratios[k])})
    write_text_atomically(snakemake.output[0], pd.DataFrame(rows).to_csv(index=False, float_format="%.4g"))
