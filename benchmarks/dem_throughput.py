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
LAMMPS loop time, minus one; cpu_cost_vs_bare does the same with CPU seconds (LAMMPS
plus this Python process), and modify_output_share is the share of LAMMPS's own loop time
spent in fixes and output (the binning fixes live there). The cores here are shared, so the variants run interleaved
--repeats times and the fastest run of each counts (rows marked `fastest`); the 1-minute
load average before each run is recorded. Writes results/benchmarks/dem_throughput.csv.

    python -m benchmarks.dem_throughput [--time 20] [--parallel]
"""
from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import tempfile
import time
from pathlib import Path

import pandas as pd

from chute_core.scene import load_scene
from lammps_inputs import generate, run_scene
from lammps_inputs.runner import LOGS, loop_totals

RESULTS = Path(__file__).resolve().parents[1] / "results" / "benchmarks" / "dem_throughput.csv"


def bench_scene(flow_time: float, **dem) -> dict:
    return {"name": "bench-r2-10x10", "size_ratio": 2.0, "f_large": 0.5, "angle_deg": 25,
            "layer_height": 22, "initial": "lnb", "t_end": flow_time, "output_every": 2,
            "dem": {"box": [10, 10], "seed": 1, "t_settle": 30, "restart_every": flow_time / 2, **dem}}


def cpu_seconds(before: resource.struct_rusage, after: resource.struct_rusage) -> float:
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def section_times(log: Path) -> dict[str, float]:
    """LAMMPS's own timing breakdown (average seconds per section) summed over the invocations."""
    totals: dict[str, float] = {}
    for name, avg in re.findall(r"^(\w+)\s+\|\s*\S+\s*\|\s*(\S+)\s*\|", log.read_text(), re.M):
        totals[name] = totals.get(name, 0.0) + float(avg)
    return {"Modify": totals.get("Modify", 0.0), "Output": totals.get("Output", 0.0)}


def measure(name: str, scene: dict, work: Path, settled: Path, cores: int, repeat: int, **launch) -> dict:
    out = work / f"{name}-{repeat}"
    setup = generate(load_scene(scene), out)
    for artefact in ("settled.restart", "log.settle.lammps"):
        shutil.copy(settled / artefact, out / artefact)
    load_before = os.getloadavg()[0]  # the cores are shared: say how busy they were
    own_before, lammps_before = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    record = run_scene(scene, out, progress=lambda _text: None, **launch)
    wall = time.perf_counter() - started
    own_after, lammps_after = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    loop_s, atom_steps = loop_totals([out / LOGS[1]])
    sections = section_times(out / LOGS[1])
    return {"variant": name, "repeat": repeat, "contact": scene["dem"].get("contact", "granular"),
            "diagnostics": scene["dem"].get("diagnostics", True), "mpi": launch.get("mpi", 1),
            "threads": launch.get("threads", 1), "cores": cores, "atoms": setup["n_atoms"],
            "dt": setup["schedule"]["dt"], "steps": setup["schedule"]["end_steps"],
            "lammps_loop_s": round(loop_s, 3), "wall_s": round(wall, 3),
            "atom_steps_per_s_per_core": round(atom_steps / loop_s / cores),
            "atom_steps_per_s_wall": round(atom_steps / wall),
            "lammps_cpu_s": round(cpu_seconds(lammps_before, lammps_after), 3),
            "python_cpu_s": round(cpu_seconds(own_before, own_after), 3),
            "modify_output_share": round((sections["Modify"] + sections["Output"]) / loop_s, 4),
            "load_avg_1min": round(load_before, 2),
            "status": record["status"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time", type=float, default=20.0, help="flow time per variant (time units)")
    parser.add_argument("--parallel", action="store_true", help="also 2 MPI ranks and 2 OpenMP threads")
    parser.add_argument("--repeats", type=int, default=3, help="interleaved repeats; the fastest counts")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="dem_bench_") as tmp:
        work = Path(tmp)
        settled = work / "settle"
        run_scene(bench_scene(args.time), settled, raw_only=True, progress=lambda _text: None)
        variants = [("generated", {}, 1, {}), ("bare", {"diagnostics": False}, 1, {}),
                    ("hooke", {"contact": "hooke_history"}, 1, {})]
        if args.parallel:
            variants += [("generated-mpi2", {}, 2, {"mpi": 2}), ("generated-omp2", {}, 2, {"threads": 2})]
        # interleaved, so a burst of load from other users hits every variant alike
        rows = [measure(name, bench_scene(args.time, **dem), work, settled, cores, k, **launch)
                for k in range(args.repeats) for name, dem, cores, launch in variants]
    table = pd.DataFrame(rows)
    fastest = table.loc[table.groupby("variant")["lammps_loop_s"].idxmin()].set_index("variant")
    table["cost_vs_bare"] = (table["wall_s"] / fastest.loc["bare", "lammps_loop_s"] - 1.0).round(3)
    # CPU seconds are far less sensitive to other users' load than wall seconds
    bare_cpu = table[table["variant"] == "bare"]["lammps_cpu_s"].median()
    table["cpu_cost_vs_bare"] = ((table["lammps_cpu_s"] + table["python_cpu_s"]) / bare_cpu - 1.0).round(3)
    table["fastest"] = table.index.isin(table.groupby("variant")["lammps_loop_s"].idxmin())
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(RESULTS, index=False)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
