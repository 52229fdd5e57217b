"""Copy one finished DEM run into the committed archive (rule archive_dem)."""
import shutil
from pathlib import Path

import yaml


def main(inputs: dict, outputs: dict, definition: dict):
    """Copy each input to the output of the same name (diffusion.csv too, where the scene makes
    it), and write the DEM definition the archive stands for."""
    for key, source in inputs.items():
        Path(outputs[key]).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, outputs[key])
    Path(outputs["scene"]).write_text(yaml.safe_dump(definition, sort_keys=False))


if __name__ == "__main__":
    main(dict(snakemake.input.items()), dict(snakemake.output.items()), snakemake.params.definition)
