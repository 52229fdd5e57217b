"""Model runs of a calibration on several cores: one training scene per process, each run as the
pipeline runs it (``continuum.run_scene`` on a scene file), in a scratch folder removed after.

The calibration's least squares asks for every training scene's residuals at once, so those
runs are independent; a pool of processes runs them side by side. Results come back in the
order asked, so the fit, its trace and calibration.yaml are the same on any number of workers.
"""
from __future__ import annotations

import logging
import multiprocessing
import shutil
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pandas as pd
import yaml

from continuum import run_scene


def run_series(job: tuple[dict, Path]) -> dict:
    """Run the model scene `raw` in `folder`: {status, message, series (timeseries or None)}."""
    raw, folder = job
    folder = Path(folder)
    folder.mkdir(parents=True)
    try:
        (folder / "scene.yaml").write_text(yaml.safe_dump(raw, sort_keys=False))
        record = run_scene(folder / "scene.yaml", folder / "run", warn=logging.warning)
        failed = record["status"] == "failed"
        return {"status": record["status"], "message": record.get("message"),
                "series": None if failed else pd.read_csv(folder / "run" / "timeseries.csv")}
    finally:
        shutil.rmtree(folder, ignore_errors=True)


class ModelPool:
    """`map(jobs)` -> run_series of each, in order; in processes where workers > 1."""

    def __init__(self, workers: int = 1):
        self.workers = max(1, int(workers))
        # fork: the workers inherit the imported solver, and nothing is pickled but the jobs
        self._pool = (ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("fork"))
                      if self.workers > 1 else None)

    def map(self, jobs: list) -> list[dict]:
        if self._pool is None or len(jobs) < 2:
            return [run_series(job) for job in jobs]
        return list(self._pool.map(run_series, jobs))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self._pool is not None:
            self._pool.shutdown()
