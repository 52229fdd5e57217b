"""What a person running the pipeline sees on the console (stdlib only, as rules call it).

    JOB 2>&1 | python scripts/console.py progress --label "SCENE dem_run" --log LOG
        copies the job's output into LOG as it comes and puts one progress line per job on
        the console (stderr), the first at once, then at most every 10 s: time reached, speed, ETA. Warnings and
        errors go to the console at once.
    python scripts/console.py summary results/report/metrics.csv [--report PATH] [--wall-s S]
            [--dem-runs RUN.json ...]
        the short table printed when a run ends: per scene its errors and costs, where the
        report is, how long the run took and the DEM speed it reached (atom-steps/s per core).
    python scripts/console.py failure SNAKEMAKE_LOG
        printed when a run fails: each failed job's rule and log, and snakemake's own log.

Progress is read from lines with "t = X / T_END" (the DEM runner's and the model's own
progress output; the model refreshes its line with carriage returns). Speed and ETA are the
DEM runner's where it gives them, else measured here from the job's start.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import re
import sys
import time
from pathlib import Path

EVERY_S = 10.0
# A rate and ETA are shown once the job has run this long and done this share of its time
# (the model's first steps are tiny and its first line would promise days).
ETA_AFTER_S = 5.0
ETA_AFTER_SHARE = 1.0
PROGRESS = re.compile(r"t\s*=\s*([-+0-9.eE]+)\s*/\s*([-+0-9.eE]+)")
STAGE = re.compile(r"^\[(\w+)\]")
LOUD = re.compile(r"^(error|warning|Traceback)|Error\b", re.IGNORECASE)


def clock(seconds: float) -> str:
    if not math.isfinite(seconds) or seconds < 0:
        return "?"
    return time.strftime("%H:%M:%S", time.gmtime(seconds))


class Progress:
    """Turns a job's output into a progress line at most every `every` seconds."""

    def __init__(self, label: str, every: float = EVERY_S, now=time.monotonic):
        self.label, self.every, self.now = label, every, now
        self.started = now()
        self.last_shown = -math.inf  # the first progress line is shown at once
        self.pending: str | None = None  # the latest progress line not shown yet

    def describe(self, text: str) -> str | None:
        match = PROGRESS.search(text)
        if not match:
            return None
        t, t_end = float(match.group(1)), float(match.group(2))
        stage = STAGE.match(text.strip())
        where = f"{self.label} {stage.group(1)}" if stage else self.label
        if "ETA" in text:  # the DEM runner's own rate and ETA, per stage
            return f"{where}: {text.strip()[stage.end():].strip() if stage else text.strip()}"
        elapsed = self.now() - self.started
        share = 100 * t / t_end if t_end else 100.0
        if elapsed < ETA_AFTER_S or share < ETA_AFTER_SHARE:  # a rate from the first step says nothing
            return f"{where}: t = {t:.6g} / {t_end:g} ({share:.1f}%), {elapsed:.1f} s so far"
        rate = t / elapsed
        eta = (t_end - t) / rate if rate > 0 else math.inf
        return (f"{where}: t = {t:.6g} / {t_end:g} ({share:.1f}%), {rate:.3g} time units/s, "
                f"ETA {clock(eta)}, {elapsed:.1f} s so far")

    def feed(self, text: str) -> list[str]:
        """The console lines (possibly none) for one line of the job's output."""
        if LOUD.search(text):
            return [f"{self.label}: {text.strip()}"]
        line = self.describe(text)
        if line is None:
            return []
        self.pending = line
        if self.now() - self.last_shown >= self.every:
            return [self.flush()]
        return []

    def flush(self) -> str:
        line, self.pending = self.pending, None
        self.last_shown = self.now()
        return line

    def close(self) -> list[str]:
        """At the end: the last progress state, if it was not shown."""
        return [self.flush()] if self.pending else []


def split_updates(stream):
    """Lines of a text stream, a carriage return ending a line as a newline does."""
    for raw in stream:
        for part in raw.replace("\r", "\n").splitlines():
            if part.strip():
                yield part


def progress_main(args) -> int:
    watch = Progress(args.label, every=args.every)
    Path(args.log).parent.mkdir(parents=True, exist_ok=True)
    with open(args.log, "w") as log:
        for text in split_updates(sys.stdin):
            log.write(text + "\n")
            log.flush()
            for line in watch.feed(text):
                print(line, file=sys.stderr, flush=True)
        for line in watch.close():
            print(line, file=sys.stderr, flush=True)
    return 0


def summary_rows(metrics_csv: Path) -> list[dict]:
    """One row per scene and model: the ycom errors, DEM noise and costs of metrics.csv."""
    with open(metrics_csv, newline="") as handle:
        rows = list(csv.DictReader(handle))
    table: dict[tuple[str, str], dict] = {}
    for row in rows:
        key = (row["scene"], row.get("model") or "")
        entry = table.setdefault(key, {"scene": row["scene"], "model": row.get("model") or ""})
        if row.get("quantity") in ("ycom_L", "ycom_S", "v_x_profile", "f_L_profile"):
            entry[row["quantity"]] = row.get("error", "")
        for cost in ("dem_wall_s", "continuum_wall_s"):
            if row.get(cost):
                entry[cost] = row[cost]
    return list(table.values())


def number(text: str | None, digits: int) -> str:
    try:
        value = float(text)
    except (TypeError, ValueError):
        return "-"
    return "-" if not math.isfinite(value) else f"{value:.{digits}f}"


def dem_speed(run_files: list[Path]) -> tuple[float, int] | None:
    """(atom-steps per second per core over the LAMMPS loops, runs) of the DEM run records
    given, or None where none records it: the speed another machine scales a DEM time by."""
    steps = seconds = 0.0
    runs = 0
    for path in run_files:
        try:
            record = json.loads(Path(path).read_text())
        except (OSError, ValueError):
            continue
        if record.get("atom_steps") and record.get("lammps_loop_s"):
            cores = int(record.get("mpi") or 1) * int(record.get("threads") or 1)
            steps += float(record["atom_steps"])
            seconds += float(record["lammps_loop_s"]) * cores
            runs += 1
    return (steps / seconds, runs) if runs else None


def cost_line(wall_s: float | None, run_files: list[Path]) -> str | None:
    """The run's wall time and the DEM speed it reached, for the end of the console."""
    parts = []
    if wall_s is not None:
        parts.append(f"this run took {clock(wall_s)} wall")
    speed = dem_speed(run_files)
    if speed is not None:
        parts.append(f"DEM ran at {speed[0] / 1e6:.2f} M atom-steps/s per core ({speed[1]} run(s); "
                     "scale DEM times by it on another machine)")
    return "; ".join(parts) if parts else None


def summary_text(metrics_csv: Path, report: Path | None, wall_s: float | None = None,
                 dem_runs: list[Path] | None = None) -> str:
    rows = summary_rows(metrics_csv)
    header = ("scene", "model", "ycom_L err", "ycom_S err", "f_L err", "v_x err", "DEM s", "model s")
    body = [(r["scene"], r["model"] or "-", number(r.get("ycom_L"), 3), number(r.get("ycom_S"), 3),
             number(r.get("f_L_profile"), 3), number(r.get("v_x_profile"), 3),
             number(r.get("dem_wall_s"), 0), number(r.get("continuum_wall_s"), 1)) for r in rows]
    widths = [max(len(str(cell)) for cell in column) for column in zip(header, *body)]
    lines = ["  ".join(str(cell).ljust(width) for cell, width in zip(line, widths)) for line in (header, *body)]
    lines.insert(1, "  ".join("-" * width for width in widths))
    notes = ["errors against DEM: ycom RMS over time / layer height; f_L, v_x RMS over DEM bins "
             "(v_x / largest DEM v_x); costs are wall seconds", f"all metrics: {metrics_csv}"]
    if report is not None and report.is_file():
        notes.append(f"report: {report.resolve()}")
    cost = cost_line(wall_s, dem_runs or [])
    if cost:
        notes.append(cost)
    return "\n".join(lines + notes)


FAILED_RULE = re.compile(r"^Error in rule (\S+?):")
JOB_LOG = re.compile(r"^\s+log:\s*(.+?)(?:\s+\(check log file\(s\) for error details\))?\s*$")


def failed_jobs(snakemake_log: Path) -> list[tuple[str, str]]:
    """(rule, its log or '') of each `Error in rule` block of a snakemake log."""
    try:
        lines = Path(snakemake_log).read_text(errors="replace").splitlines()
    except OSError:
        return []
    failed, rule = [], None
    for line in lines:
        match = FAILED_RULE.match(line)
        if match:
            rule = match.group(1)
            failed.append((rule, ""))
        elif rule is not None and line.startswith((" ", "\t")):
            log = JOB_LOG.match(line)
            if log:
                failed[-1] = (rule, log.group(1))
        else:
            rule = None
    return failed


def failure_text(snakemake_logs: list[Path]) -> str:
    jobs = [job for path in snakemake_logs for job in failed_jobs(path)]
    lines = ["chute-seg: the run failed" + ("; the failed job's log:" if jobs else "")]
    lines += [f"  {rule}: {log or '(no log: see the error above)'}" for rule, log in jobs]
    lines += [f"snakemake's log: {path}" for path in snakemake_logs]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python scripts/console.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    progress = commands.add_parser("progress", help="copy a job's output to a log, progress lines to the console")
    progress.add_argument("--label", required=True, help="what the job is, e.g. 'SCENE dem_run'")
    progress.add_argument("--log", required=True, help="the job's log file (written as the output comes)")
    progress.add_argument("--every", type=float, default=EVERY_S, help="seconds between progress lines")
    summary = commands.add_parser("summary", help="per scene: errors and costs from metrics.csv")
    summary.add_argument("metrics", type=Path)
    summary.add_argument("--report", type=Path)
    summary.add_argument("--wall-s", type=float, help="the run's wall time, seconds")
    summary.add_argument("--dem-runs", type=Path, nargs="*", default=[], help="the run's DEM run.json files")
    failure = commands.add_parser("failure", help="a failed run: each failed job's log")
    failure.add_argument("logs", type=Path, nargs="*", help="snakemake's log of the run")
    args = parser.parse_args(argv)
    if args.command == "progress":
        if not args.every > 0:
            parser.error(f"--every must be > 0 seconds, got {args.every}")
        return progress_main(args)
    if args.command == "failure":
        print(failure_text(args.logs), file=sys.stderr)
        return 0
    print(summary_text(args.metrics, args.report, args.wall_s, args.dem_runs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
