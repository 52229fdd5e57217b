"""Running a scene: settle, flow to t_end, resume from the last restart, watch and record.

One LAMMPS subprocess per stage invocation. Its screen output is read live: thermo
lines give progress (simulated time, rate, ETA) and are checked for NaN energies,
lost atoms and a layer that does not flow; LAMMPS ERROR lines are reported with the
stage and time. run.json says "running" while LAMMPS works, "failed" with the reason,
and "complete" only once the contract CSVs (or, with raw_only, the raw files) are final.
"""
from __future__ import annotations

import ctypes
import math
import os
import re
import resource
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from chute_core.contract import read_json_state, write_run_json
from chute_core.layer import layer_height
from chute_core.scene import Scene, load_scene
from chute_core.steady import steady_state

from .binning import bin_outputs, slip, write_contract
from .generate import INPUT_FILES, SETUP_FILE, generate, scene_fingerprint
from .lateral import write_lateral_tables
from .lammps_env import lmp_binary, mpi_launch, subprocess_env
from .price import free_space_check
from .settings import DemSettings, load_dem_settings, scene_price

RESTARTS_KEPT = 2
PROGRESS_EVERY_S = 10.0
THERMO_LINE = re.compile(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(?:(\S+)\s+)?(\d+)\s+(\S+)\s*$")
LOOP_LINE = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
VERSION_LINE = re.compile(r"^LAMMPS \((.+)\)")


class DemRunError(RuntimeError):
    """A DEM run failed; the message says what went wrong, in which stage and at what time."""


@dataclass
class Launch:
    """How LAMMPS is started: serial, OpenMP threads, or MPI ranks (x and y cut only)."""
    threads: int = 1
    mpi: int = 1

    def command(self, *args: str) -> list[str]:
        cmd = [str(lmp_binary()), *args]
        if self.threads > 1:
            cmd += ["-sf", "omp", "-pk", "omp", str(self.threads)]
        if self.mpi > 1:
            cmd = [*mpi_launch(self.mpi), *cmd]
        return cmd


@dataclass
class StageWatch:
    """Live checks and progress for one LAMMPS stage."""
    stage: str
    t_end: float
    n_atoms: int
    progress: Callable[[str], None]
    flow_check: tuple[float, float] | None = None  # (time, minimum v_avg)
    started: float = field(default_factory=time.monotonic)
    last_report: float = 0.0
    first_time: float | None = None
    last_time: float | None = None
    in_thermo: bool = False
    errors: list[str] = field(default_factory=list)

    def begin_invocation(self) -> None:
        self.errors, self.in_thermo, self.last_time = [], False, None

    def line(self, text: str) -> str | None:
        """Process one screen line; return a failure message to stop the run, or None."""
        if text.startswith("ERROR"):
            where = f" (last thermo output at t = {self.last_time:g})" if self.last_time is not None else ""
            self.errors.append(text.strip() + where)
            return None
        if text.split()[:2] == ["Step", "Time"]:
            self.in_thermo = True
            return None
        if text.startswith("Loop time"):
            self.in_thermo = False
        match = THERMO_LINE.match(text) if self.in_thermo else None
        if not match:
            return None
        step, t, ke, v_avg, atoms = (match.group(1), float(match.group(2)), match.group(3),
                                     match.group(4), int(match.group(5)))
        if not math.isfinite(float(ke)):
            return f"{self.stage}: kinetic energy is {ke} at t = {t:g} (step {step}); the run blew up"
        if atoms != self.n_atoms:
            return f"{self.stage}: lost atoms at t = {t:g} (step {step}): {atoms} of {self.n_atoms} left"
        if v_avg is not None and not math.isfinite(float(v_avg)):
            return f"{self.stage}: mean velocity is {v_avg} at t = {t:g} (step {step})"
        if self.flow_check and v_avg is not None and t >= self.flow_check[0] and float(v_avg) < self.flow_check[1]:
            return (f"{self.stage}: the layer does not flow: v_avg = {float(v_avg):.3g} < dem.min_flow_velocity = "
                    f"{self.flow_check[1]:g} at t = {t:g} (check time dem.flow_check_time = {self.flow_check[0]:g}); "
                    "is the angle below the yield angle?")
        if self.first_time is None:
            self.first_time = t
        self.last_time = t
        now = time.monotonic()
        if now - self.last_report >= PROGRESS_EVERY_S or t >= self.t_end:
            self.last_report = now
            self.progress(self.status(t, now))
        return None

    def status(self, t: float, now: float) -> str:
        elapsed = now - self.started
        done = t - (self.first_time or 0.0)
        rate = done / elapsed if elapsed > 0 else 0.0
        eta = (self.t_end - t) / rate if rate > 0 else math.inf
        eta_text = time.strftime("%H:%M:%S", time.gmtime(eta)) if math.isfinite(eta) and eta < 86400 * 30 else "?"
        return (f"[{self.stage}] t = {t:.6g} / {self.t_end:g} ({100 * t / self.t_end:.1f}%), "
                f"{rate:.3g} time units/s, ETA {eta_text}")


LAMMPS_GROUP_FILE = "lammps.pgid"  # the process group of the LAMMPS now running, while it runs


def _die_with_parent() -> None:
    """In the LAMMPS child before exec: SIGKILL it when the runner dies, even by SIGKILL (Linux
    prctl PR_SET_PDEATHSIG; elsewhere the next attempt ends the stray by its recorded group)."""
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    except OSError:
        pass


def end_stray_lammps(out: Path, progress: Callable[[str], None]) -> None:
    """A LAMMPS left running by a runner that was killed outright (its group recorded in out):
    ended before a new attempt touches the same restart files."""
    recorded = out / LAMMPS_GROUP_FILE
    if not recorded.is_file():
        return
    try:
        group = int(recorded.read_text().strip())
        # the group's leader must still be LAMMPS or its launcher: a reused pid is left alone
        command = Path(f"/proc/{group}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        if "lmp" in command or "mpiexec" in command:
            os.killpg(group, signal.SIGKILL)
            progress(f"[runner] ended a stray LAMMPS (process group {group}) left by a killed attempt")
    except (ValueError, OSError):
        pass
    recorded.unlink(missing_ok=True)


def run_lammps(out: Path, launch: Launch, args: list[str], watch: StageWatch, log_name: str) -> None:
    """Run one LAMMPS stage in out; raise DemRunError with the reason if it fails."""
    cmd = launch.command("-in", args[0], "-log", log_name, "-nocite", *args[1:])
    where = out / log_name if log_name != "none" else out
    # own process group: a failure, Ctrl-C or SIGTERM of the runner stops mpiexec and its ranks
    # too; and it dies with the runner, whose SIGKILL no handler sees
    proc = subprocess.Popen(cmd, cwd=out, env=subprocess_env(launch.threads), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, bufsize=1, start_new_session=True,
                            preexec_fn=_die_with_parent)
    (out / LAMMPS_GROUP_FILE).write_text(f"{proc.pid}\n")
    failure = None
    try:
        assert proc.stdout is not None
        for text in proc.stdout:
            failure = watch.line(text)
            if failure:
                break
        if failure:
            os.killpg(proc.pid, signal.SIGKILL)
    except BaseException:
        os.killpg(proc.pid, signal.SIGKILL)
        raise
    finally:
        proc.wait()
        (out / LAMMPS_GROUP_FILE).unlink(missing_ok=True)
    if failure:
        raise DemRunError(failure)
    if proc.returncode != 0 or watch.errors:
        detail = "; ".join(watch.errors) or f"exit status {proc.returncode}"
        raise DemRunError(f"{watch.stage}: LAMMPS failed ({detail}); see the log in {where}")


def restart_step(path: Path) -> int:
    return int(path.name.split(".")[1])


def flow_restarts(out: Path) -> list[Path]:
    """Flow restart files, oldest first."""
    return sorted(out.glob("flow.*.restart"), key=restart_step)


def prune_restarts(out: Path) -> None:
    for old in flow_restarts(out)[:-RESTARTS_KEPT]:
        old.unlink(missing_ok=True)


LOGS = ("log.settle.lammps", "log.flow.lammps")


def loop_totals(logs: list[Path]) -> tuple[float, int]:
    """(seconds in LAMMPS run loops, atom-steps) over the given logs."""
    seconds, atom_steps = 0.0, 0
    for log in filter(Path.is_file, logs):
        for match in LOOP_LINE.finditer(log.read_text(errors="replace")):
            seconds += float(match.group(1))
            atom_steps += int(match.group(3)) * int(match.group(4))
    return seconds, atom_steps


def lammps_version(out: Path) -> str | None:
    log = out / "log.settle.lammps"  # the flow stage opens its log after the banner
    if log.is_file():
        for text in log.read_text(errors="replace").splitlines()[:3]:
            if match := VERSION_LINE.match(text):
                return match.group(1)
    return None


def settled_layer_height(out: Path) -> float | None:
    log = out / "log.settle.lammps"
    if log.is_file():
        found = re.findall(r"^SETTLED layer_height (\S+)", log.read_text(errors="replace"), re.M)
        if found:
            return float(found[-1])
    return None


def ensure_generated(scene: Scene, out: Path, progress: Callable[[str], None]) -> dict:
    """Inputs for the scene in out: reused where they were generated for this very scene (an
    unreadable setup is set aside and the inputs are generated again)."""
    if all((out / f).is_file() for f in INPUT_FILES):
        setup = read_json_state(out / SETUP_FILE, progress)
        if setup is not None and setup.get("scene_fingerprint") == scene_fingerprint(scene):
            return setup
    return generate(scene, out, say=progress)


def settle(out: Path, setup: dict, launch: Launch, progress: Callable[[str], None]) -> None:
    """Settle the layer at theta = 0 into settled.restart (t = 0 of the flow), unless done."""
    if (out / "settled.restart").is_file():
        return
    steps = setup["schedule"]["settle_steps"]
    watch = StageWatch("settle", steps * setup["schedule"]["dt"], setup["n_atoms"], progress)
    run_lammps(out, launch, ["in.settle"], watch, "log.settle.lammps")
    (out / "settled.partial.restart").replace(out / "settled.restart")


def flow(out: Path, setup: dict, settings: DemSettings, launch: Launch, progress: Callable[[str], None],
         checkpoint: Callable[[], None]) -> bool:
    """Run the flow stage to t_end, one LAMMPS invocation per restart interval, each starting
    from the latest restart file; `checkpoint` is called after each. Returns whether it resumed
    an earlier, interrupted run. A restart file LAMMPS cannot read (cut short by a kill) is
    removed and the one before it used."""
    schedule = setup["schedule"]
    end, every, dt = schedule["end_steps"], schedule["restart_steps"], schedule["dt"]
    watch = StageWatch("flow", end * dt, setup["n_atoms"], progress,
                       flow_check=(settings.flow_check_time, settings.min_flow_velocity)
                       if settings.min_flow_velocity > 0 else None)
    resumed = bool(flow_restarts(out))
    if resumed:
        progress(f"[flow] resuming from {flow_restarts(out)[-1].name} "
                 f"(t = {restart_step(flow_restarts(out)[-1]) * dt:g})")
    while True:
        restarts = flow_restarts(out)
        current = restart_step(restarts[-1]) if restarts else 0
        if current >= end:
            return resumed
        start = restarts[-1] if restarts else out / "settled.restart"
        stop = min(end, (current // every + 1) * every)
        watch.begin_invocation()
        try:
            run_lammps(out, launch, ["in.chute", "-var", "restart_file", start.name, "-var", "stop", str(stop)],
                       watch, "none")
        except DemRunError as err:
            unreadable = any("restart" in e.lower() for e in watch.errors) and watch.last_time is None
            if not unreadable:
                raise
            set_aside(start)
            if restarts:
                progress(f"[flow] {start.name} is unreadable ({err}); set aside, falling back to the one before")
            else:  # the settled state itself: settle again (deterministic, so the run is the same)
                progress(f"[flow] {start.name} is unreadable ({err}); set aside, settling again")
                settle(out, setup, launch, progress)
            continue
        finally:
            prune_restarts(out)
        checkpoint()


def set_aside(path: Path) -> Path:
    """Keep a corrupt state file for inspection, out of the runner's way: <name>.corrupt."""
    aside = path.with_name(path.name + ".corrupt")
    os.replace(path, aside)
    return aside


def read_record(out: Path, progress: Callable[[str], None] | None = None) -> dict:
    return read_json_state(out / "run.json", progress) or {}


COSTS_FILE = "costs.json"
COST_KEYS = ("wall_s", "cpu_s", "restarts_used")


def read_costs(out: Path, record: dict, progress: Callable[[str], None] | None = None) -> dict:
    """Costs of earlier attempts: from run.json, else from the costs ledger (Snakemake deletes
    a job's outputs, run.json among them, before it reruns the job)."""
    if all(key in record for key in COST_KEYS):
        return {key: record[key] for key in COST_KEYS}
    return read_json_state(out / COSTS_FILE, progress) or {}


def write_record(record: dict, out: Path) -> None:
    """run.json, and the ledger of its costs beside it."""
    write_run_json(record, out / "run.json")
    write_run_json({key: record[key] for key in COST_KEYS if key in record}, out / COSTS_FILE)


def _alive(pid) -> bool:
    """Whether a process of this pid runs on this machine (a record's writer, say)."""
    if not isinstance(pid, int) or pid <= 0 or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def provenance(scene: Scene, setup: dict, settings: DemSettings, out: Path, launch: Launch) -> dict:
    species = setup["species"]
    return {
        "scene": scene.name, "source": "dem", "input_files": setup["input_files"] + [SETUP_FILE],
        "lammps_version": lammps_version(out), "seed": settings.seed,
        "n_small": species.get("S", {}).get("count", 0), "n_large": species.get("L", {}).get("count", 0),
        "n_base": setup["n_base"], "f_large_target": scene.f_large,
        "f_large_achieved": setup["f_large_achieved"], "box": setup["box"],
        "solid_volume_per_area": setup["solid_volume_per_area"],
        "layer_height_settled": settled_layer_height(out), "base_reference_z": setup["base_reference_z"],
        "dt": setup["schedule"]["dt"], "averaging_window": setup["schedule"]["window"],
        "contact": settings.contact, "threads": launch.threads, "mpi": launch.mpi,
        "settings": settings.as_record(), "t_end": scene.t_end, "output_every": scene.output_every,
    }


def run_scene(scene_source, out_dir: str | Path, threads: int = 1, mpi: int = 1, raw_only: bool = False,
              progress: Callable[[str], None] | None = None) -> dict:
    """Generate (if needed), settle, flow to t_end (resuming), bin, record. Returns run.json's record."""
    progress = progress or (lambda text: print(text, file=sys.stderr, flush=True))
    scene = load_scene(scene_source) if not isinstance(scene_source, Scene) else scene_source
    settings = load_dem_settings(scene)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    launch = Launch(threads=threads, mpi=mpi)
    previous = read_record(out, progress)
    if previous.get("status") == "complete" and (raw_only or (out / "profiles.csv").is_file()):
        progress(f"[{scene.name}] already complete in {out}")
        return previous
    if previous.get("status") == "running" and _alive(previous.get("pid")):
        raise DemRunError(f"another runner (pid {previous['pid']}) is working in {out}; two would corrupt "
                          "each other's restarts (stop it, or wait for it)")
    if previous.get("status") == "running":
        progress(f"[{scene.name}] the attempt of pid {previous.get('pid')} ended without a word (killed); "
                 "resuming from its last restart")
        write_record({**previous, "status": "interrupted",
                      "error": "killed: the process ended without recording why"}, out)
    end_stray_lammps(out, progress)
    free_space_check(out, scene_price(scene, settings))
    ledger = read_costs(out, previous, progress)
    earlier_wall = ledger.get("wall_s", 0.0)
    earlier_cpu = ledger.get("cpu_s", 0.0)
    started = time.monotonic()
    cpu_before = resource.getrusage(resource.RUSAGE_CHILDREN)
    setup = ensure_generated(scene, out, progress)
    record = provenance(scene, setup, settings, out, launch)
    record["restarts_used"] = ledger.get("restarts_used", 0)
    record["pid"] = os.getpid()
    for stale in ("profiles.csv", "timeseries.csv", "diffusion.csv", "lateral.csv", "lateral_index.csv"):
        (out / stale).unlink(missing_ok=True)

    def costs() -> dict:
        cpu_now = resource.getrusage(resource.RUSAGE_CHILDREN)
        wall = time.monotonic() - started
        loop_s, atom_steps = loop_totals([out / name for name in LOGS])
        return {"wall_s": earlier_wall + wall,
                "cpu_s": earlier_cpu + (cpu_now.ru_utime - cpu_before.ru_utime) + (cpu_now.ru_stime - cpu_before.ru_stime),
                "lammps_loop_s": loop_s, "atom_steps": atom_steps,
                "atom_steps_per_s": atom_steps / loop_s if loop_s > 0 else None}

    def checkpoint() -> None:  # costs so far, in case the run is killed outright
        write_record({**record, "status": "running", **costs()}, out)

    checkpoint()
    try:
        settle(out, setup, launch, progress)
        record["layer_height_settled"] = settled_layer_height(out)
        record["lammps_version"] = lammps_version(out)
        if flow(out, setup, settings, launch, progress, checkpoint):
            record["restarts_used"] += 1
        if settings.diagnostics:
            # binned either way, for the slip in run.json; written only when asked for
            profiles, series = bin_outputs(out)
            first = profiles[profiles["t"] == profiles["t"].min()]
            top_edge = float(first["y"].max() + setup["bins"]["width"] / 2.0)  # the free surface
            record.update(slip(profiles), layer_height_first_window=top_edge)
            height = layer_height(profiles["t"], profiles["y"], profiles["phi"])
            record["steady_state"] = steady_state(series["t"], series["ycom_L"], series["ycom_S"], height)
            if not raw_only:
                write_contract(out, profiles, series)
        if settings.lateral_every is not None and not raw_only:
            write_lateral_tables(out)
    except BaseException as err:  # SIGTERM and Ctrl-C too: never left looking complete
        status = "interrupted" if isinstance(err, (KeyboardInterrupt, SystemExit)) else "failed"
        write_record({**record, "status": status, "error": str(err) or type(err).__name__, **costs()}, out)
        raise
    record.update(status="complete", outputs="raw" if raw_only or not settings.diagnostics else "contract",
                  **costs())
    write_record(record, out)
    return record
