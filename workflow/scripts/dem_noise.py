"""Seed-to-seed DEM noise (results/validation/dem_noise.csv): two DEM runs of one scene that
differ only in their seed, compared in the norms of the model errors (chute_workflow.comparison).

For each quantity q the two runs A (reference) and B (replica) give the RMS difference
Delta_q = RMS(q_B - q_A) in compare.errors's norm (f_L profile: RMS over (t, y) bins;
v_x profile: RMS over (t, y) / max v_x,A; ycom_L, ycom_S: RMS over t / layer height h_A;
v_avg: RMS over t / max v_avg,A). With independent runs of equal noise sigma_q,
<(q_B - q_A)^2> = 2 sigma_q^2, so the noise of one run is

    sigma_q = Delta_q / sqrt(2).

Unlike the window-to-window estimate of one run (compare.window_noise, written beside it as
`window_noise`), this holds every fluctuation that outlives a window, up to the whole run:
it is the scatter a model error should be compared with. A pair whose replica DEM is not in
this run (dem_archive_only without an archived replica) gets empty values and the reason.
"""
import logging
import math

import pandas as pd

from chute_workflow import comparison as compare

# The four DEM files of a pair, as the rule names its inputs (one list per key, pair order).
PAIR_FILES = ("reference_profiles", "reference_timeseries", "replica_profiles", "replica_timeseries")


def seed_noise(reference_profiles, reference_series, replica_profiles, replica_series) -> dict:
    """Per quantity: (one-run noise sigma_q = Delta_q / sqrt(2), Delta_q, the reference's
    window noise, points compared); the replica is scored as compare.errors scores a model."""
    found = compare.errors(replica_profiles, replica_series, reference_profiles, reference_series,
                           compare.layer_height(reference_profiles))
    return {quantity: (difference / math.sqrt(2.0), difference, window, points)
            for quantity, (difference, window, points) in found.items()}


def noise_rows(reference: str, replica: str, found: dict | None, note: str = "") -> list:
    """Table rows of one pair; found None: the pair was not measured (note says why)."""
    rows = []
    for quantity in compare.QUANTITIES:
        noise, difference, window, points = (found or {}).get(quantity, (math.nan, math.nan, math.nan, 0))
        rows.append(dict(reference=reference, replica=replica, quantity=quantity, norm=compare.NORMS[quantity],
                         dem_noise=noise, rms_difference=difference, window_noise=window, points=points,
                         note=note))
    return rows


def main(pairs, files, missing, out_csv):
    rows = []
    for (replica, reference), paths in zip(pairs.items(), files):
        found = seed_noise(*(pd.read_csv(paths[key]) for key in PAIR_FILES))
        logging.info("%s against %s: %s", replica, reference,
                     ", ".join(f"{q} {v[0]:.4g}" for q, v in found.items()))
        rows += noise_rows(reference, replica, found)
    for replica, (reference, reason) in missing.items():
        logging.warning("%s against %s: not measured: %s", replica, reference, reason)
        rows += noise_rows(reference, replica, None, reason)
    pd.DataFrame(rows).to_csv(out_csv, index=False, float_format="%.6g")


if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    files = [{key: snakemake.input[key][i] for key in PAIR_FILES} for i in range(len(snakemake.params.pairs))]
    main(snakemake.params.pairs, files, snakemake.params.missing, snakemake.output[0])
