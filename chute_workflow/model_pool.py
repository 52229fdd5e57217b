"""Model runs of a calibration on several cores: one training scene per process, each solved
as the pipeline solves it (``continuum.solve`` on the scene mapping; no files are written, as
the fit reads only the time series).

The calibration's least squares asks for every training scene's residuals at once, so those
runs are independent; a pool of processes runs them side by side. Results come back in the
order asked, so the fit, its trace and calibration.yaml are the same on any number of workers.
"""
from __future__ import annotations

import logging
import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import pandas as pd

from continuum import solve


def run_series(raw: dict) -> dict:
    """Solve the model scene `raw`: {status, message, series (the time series, or None)}."""
    solution = solve(raw, warn=logging.warning)
    record = solution.record
    failed = record["status"] == "failed"
    return {"status": record["status"], "message": record.get("message"),
            "series": None if failed else pd.DataFrame({"t": solution.times, **solution.timeseries})}


class ModelPool:
    """`map(scenes)` -> run_series of each, in order; in processes where workers > 1."""

    def __init__(self, workers: int = 1):
        self.workers = max(1, int(workers))
        # forkserver, not fork: forking a process that runs threads (Snakemake's, a BLAS pool)
        # can copy a lock held by another thread and hang the child. The server is started once
        # with the solver preloaded, so each worker still starts without importing it again.
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(["continuum", "chute_workflow.model_pool"])
        self._pool = ProcessPoolExecutor(self.workers, mp_context=context) if self.workers > 1 else None

    def map(self, scenes: list[dict]) -> list[dict]:
        if self._pool is None or len(scenes) < 2:
            return [run_series(scene) for scene in scenes]
        return list(self._pool.map(run_series, scenes))

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        if self._pool is not None:  # on an error, the scenes not yet started are dropped
            self._pool.shutdown(cancel_futures=kind is not None)
