"""DEM throughput of the generated chute: atom-steps per second per core, side by side.

Variants, all from one settled state of the same system (r = 2, f_L = 0.5, 10 d x 10 d,
22 d layer, about 1600 atoms, dt 2e-4), each flowing for --time time units:
    generated   pair granular (restitution 0.88 for every pair), in-LAMMPS binning,
                run by lammps_inputs.run_scene (restart chunks, live checks, binning to CSV)
    bare        the same inputs with dem.diagnostics false: no binning fixes, no stress/atom
    hooke       gran/hooke/history instead of granular, with the binning
and with --parallel, the generated chute on 2 MPI ranks and on 2 OpenMP threads.

The cost of diagnostics plus Python orchestration is the generated variant's wall time
(LAMMPS startups, restarts, live parsing, binning included) over the bare variant's
LAMMPS loop time, minus one. Writes results/benchmarks/dem_throughput.csv.

    python benchmarks/dem_throughput.py [--time 20] [--parallel]
"""
from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

import pandas as pd

from continuum.scene import load_scene
from lammps_inputs import generate, run_scene
from lammps_inputs.runner import LOGS, loop_totals

RESULTS = Path(__file__).resolve().parents[1] / "results" / "benchmarks" / "dem_throughput.csv"


def bench_scene(flow_time: float, **dem) -> dict:
    return {"name": "bench-r2-10x10", "size_ratio": 2.0, "f_large": 0.5, "angle_deg": 25,
            "layer_height": 22, "initial": "lnb", "t_end": flow_time, "output_every": 2,
            "dem": {"box": [10, 10], "seed": 1, "restart_every": flow_time / 2, **dem}}


def measure(name: str, scene: dict, work: Path, settled: Path, cores: int, **launch) -> dict:
    out = work / name
    setup = generate(load_scene(scene), out)
    for artefact in ("settled.restart", "log.settle.lammps"):
        shutil.copy(settled / artefact, out / artefact)
    settle_loop_s, settle_atom_steps = loop_totals([out / "log.settle.lammps"])
    started = time.perf_counter()
    record = run_scene(scene, out, progress=lambda _text: None, **launch)
    wall = time.perf_counter() - started
    loop_s, atom_steps = loop_totals([out / LOGS[1]])
    return {"variant": name, "contact": scene["dem"].get("contact", "granular"),
            "diagnostics": scene["dem"].get("diagnostics", True), "mpi": launch.get("mpi", 1),
            "threads": launch.get("threads", 1), "cores": cores, "atoms": setup["n_atoms"],
            "dt": setup["schedule"]["dt"], "steps": setup["schedule"]["end_steps"],
            "lammps_loop_s": round(loop_s, 3), "wall_s": round(wall, 3),
            "atom_steps_per_s_per_core": round(atom_steps / loop_s / cores),
            "atom_steps_per_s_wall": round(atom_steps / wall), "status": record["status"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time", type=float, default=20.0, help="flow time per variant (time units)")
    parser.add_argument("--parallel", action="store_true", help="also 2 MPI ranks and 2 OpenMP threads")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="dem_bench_") as tmp:
        work = Path(tmp)
        settled = work / "settle"
        run_scene(bench_scene(args.time), settled, raw_only=True, progress=lambda _text: None)
        rows = [measure("generated", bench_scene(args.time), work, settled, 1),
                measure("bare", bench_scene(args.time, diagnostics=False), work, settled, 1),
                measure("hooke", bench_scene(args.time, contact="hooke_history"), work, settled, 1)]
        if args.parallel:
            rows.append(measure("generated-mpi2", bench_scene(args.time), work, settled, 2, mpi=2))
            rows.append(measure("generated-omp2", bench_scene(args.time), work, settled, 2, threads=2))
    table = pd.DataFrame(rows)
    bare_loop = table.set_index("variant").loc["bare", "lammps_loop_s"]
    table["cost_vs_bare"] = (table["wall_s"] / bare_loop - 1.0).round(3)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(RESULTS, index=False)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
