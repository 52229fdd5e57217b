"""The validation table (SPEC results/validation/validation_metrics.csv): one row per scene with
its role, the model's errors against DEM, the DEM noise beside them, and both costs.

Roles: `training` (the closures c, k were fitted on it), `held_back` (a mixture scene never
used in any fit: the honest test), `check` (monodisperse: no segregation to predict).
ycom_error is the larger of the two species' ycom errors (RMS over t / layer height), so
neither species can hide behind the other; the goal for held-back scenes with r <= 2 is
ycom_error <= 0.03 (issue 5); larger r is reported as is.
"""
import numpy as np
import pandas as pd

GOAL_YCOM = 0.03


def validation_table(metrics: pd.DataFrame, roles: dict, size_ratios: dict) -> pd.DataFrame:
    compared = metrics[metrics["model"].isin(["continuum", "continuum_oneway"]) & metrics["error"].notna()]
    rows = []
    for scene, group in compared.groupby("scene"):
        def value(model, quantity, column="error"):
            hit = group[(group["model"] == model) & (group["quantity"] == quantity)][column]
            return float(hit.iloc[0]) if len(hit) else np.nan

        two_way = group[group["model"] == "continuum"].iloc[0]
        ycom = np.nanmax([value("continuum", "ycom_L"), value("continuum", "ycom_S")])
        role = roles[scene]
        rows.append(dict(
            scene=scene, role=role, size_ratio=size_ratios[scene],
            ycom_error=ycom, ycom_L_error=value("continuum", "ycom_L"), ycom_S_error=value("continuum", "ycom_S"),
            ycom_dem_noise=np.nanmax([value("continuum", "ycom_L", "dem_noise"),
                                       value("continuum", "ycom_S", "dem_noise")]),
            f_L_profile_error=value("continuum", "f_L_profile"),
            f_L_dem_noise=value("continuum", "f_L_profile", "dem_noise"),
            v_x_profile_error=value("continuum", "v_x_profile"),
            oneway_ycom_error=np.nanmax([value("continuum_oneway", "ycom_L"), value("continuum_oneway", "ycom_S")]),
            oneway_f_L_profile_error=value("continuum_oneway", "f_L_profile"),
            goal=("ycom_error <= 0.03" if role == "held_back" and size_ratios[scene] <= 2 else ""),
            goal_met=(bool(ycom <= GOAL_YCOM) if role == "held_back" and size_ratios[scene] <= 2 else None),
            dem_wall_s=two_way["dem_wall_s"], dem_cpu_s=two_way["dem_cpu_s"], dem_atoms=two_way["dem_atoms"],
            dem_box=two_way["dem_box"], continuum_wall_s=two_way["continuum_wall_s"],
            continuum_cells=two_way["continuum_cells"],
        ))
    order = {"training": 0, "held_back": 1, "check": 2}
    table = pd.DataFrame(rows)
    return table.sort_values(["role", "scene"], key=lambda c: c.map(order) if c.name == "role" else c)


if __name__ == "__main__":
    table = validation_table(pd.read_csv(snakemake.input.metrics), snakemake.params.roles,
                             snakemake.params.size_ratios)
    table.to_csv(snakemake.output[0], index=False, float_format="%.6g")
