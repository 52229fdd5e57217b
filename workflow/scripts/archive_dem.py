"""Copy one finished DEM run into the committed archive (rule archive_dem)."""
import shutil
from pathlib import Path

import yaml


def main(inputs: dict, outputs: dict, definition: dict):
    for key in ("profiles", "timeseries", "run", "benchmark", "lammps_input"):
        Path(outputs[key]).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(inputs[key], outputs[key])
    Path(outputs["scene"]).write_text(yaml.safe_dump(definition, sort_keys=False))


if __name__ == "__main__":
    main(dict(snakemake.input.items()), dict(snakemake.output.items()), snakemake.params.definition)
