"""Rule model_band: the model's ycom band from the jackknife of its fitted constants
(chute_workflow.model_band)."""
import logging

from chute_core.contract import write_text_atomically
from chute_workflow.model_band import ycom_band

if __name__ == "__main__":
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
    band = ycom_band(snakemake.input.scene, snakemake.input.calibration)
    logging.info("ycom band over %d output times", len(band))
    write_text_atomically(snakemake.output[0], band.to_csv(index=False, float_format="%.8g"))
