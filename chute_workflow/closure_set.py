"""The packaged closure set `calibrated` (continuum/closure_sets/calibrated.yaml): the same
mapping as a calibration file, with the file it was copied from."""
from __future__ import annotations

import sys
from pathlib import Path

import yaml


def closure_set_text(calibration_text: str, source: str) -> str:
    data = yaml.safe_load(calibration_text)
    return (f"# The closure set 'calibrated' (continuum/parameters.py), the default of every model run.\n"
            f"# Copied by the workflow's rule package_closure_set from {source};\n"
            f"# do not edit: the validation campaign (workflow/config/validation.yaml) rewrites both.\n"
            + yaml.safe_dump({"calibration": source, **data}, sort_keys=False))


def main(argv: list[str]) -> int:
    """python -m chute_workflow.closure_set CALIBRATION PACKAGED: write the packaged copy."""
    from chute_core.contract import write_text_atomically

    calibration, packaged = argv
    write_text_atomically(packaged, closure_set_text(Path(calibration).read_text(), calibration))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
