#!/usr/bin/env bash
# Long DEM campaigns in the background: LANES runs side by side, each taking the next scene of
# the queue when it is free (two serial runs on two cores beat one run on two MPI ranks:
# lammps_inputs/README.md, throughput table). Each scene is run to its run.json only (raw
# LAMMPS outputs and restart files, resumable); binning and archiving are separate steps.
#
#   scripts/dem_queue.sh CONFIG LANES SCENE [SCENE ...]
#
# Run it from the repository root (a git worktree of main, so the checkout you edit is not the
# one LAMMPS reads), with nohup: every lane's snakemake log is results-dir/<scene>/logs/. Kill
# it and start it again with the same arguments: unfinished scenes resume from their restarts.
set -euo pipefail
config=$1 lanes=$2
shift 2
queue=$(mktemp -d)/queue
printf '%s\n' "$@" > "$queue"
results=$(python -c "import yaml, sys; print(yaml.safe_load(open(sys.argv[1]))['results'])" "$config")

next_scene() {  # pop the first line of the queue, under a lock shared by the lanes
    flock "$queue.lock" bash -c 'head -n 1 "$0"; sed -i 1d "$0"' "$queue"
}

lane() {
    local scene
    while scene=$(next_scene) && [ -n "$scene" ]; do
        echo "$(date -u +%FT%TZ) lane $1: $scene started"
        # --nolock: the lanes' outputs are disjoint, and Snakemake's directory lock is one per folder
        if snakemake --nolock --cores 1 --configfile "$config" --config dem_archive_only=False \
                --quiet rules -- "$results/$scene/dem/run.json" > "$queue.$scene.log" 2>&1; then
            echo "$(date -u +%FT%TZ) lane $1: $scene complete"
        else
            echo "$(date -u +%FT%TZ) lane $1: $scene FAILED (see $queue.$scene.log)"
        fi
    done
}

for k in $(seq "$lanes"); do lane "$k" & done
wait
