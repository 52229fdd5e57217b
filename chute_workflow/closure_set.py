"""The packaged closure set `calibrated` (continuum/closure_sets/calibrated.yaml): the same
mapping as a calibration file, with the file it was copied from."""
from __future__ import annotations

import yaml


def closure_set_text(calibration_text: str, source: str) -> str:
    data = yaml.safe_load(calibration_text)
    return (f"# The closure set 'calibrated' (continuum/parameters.py), the default of every model run.\n"
            f"# Copied by the workflow's rule package_closure_set from {source};\n"
            f"# do not edit: the validation campaign (workflow/config/validation.yaml) rewrites both.\n"
            + yaml.safe_dump({"calibration": source, **data}, sort_keys=False))
