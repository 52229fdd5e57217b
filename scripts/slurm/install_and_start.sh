#!/usr/bin/env bash
# A one-node SLURM on this machine, for testing the cluster profile (profiles/slurm-test):
# Debian's slurm-wlm (slurmctld + slurmd) and munge, started as plain daemons (no systemd,
# no cgroups), one partition `debug` holding this machine's CPUs. Needs root and apt-get.
#
#   scripts/slurm/install_and_start.sh          # install if missing, write the config, start
#   scripts/slurm/install_and_start.sh stop     # stop the daemons this script started
#
# No accounting database: `sacct` does not answer, so the profile queries job states with
# squeue, and MinJobAge keeps a finished job in squeue long enough for that (the executor
# plugin checks MinJobAge before it trusts squeue). Idempotent: a running, healthy cluster
# is left as it is. Exit status 0 once `sinfo` shows the node up; 2 not root, 3 apt-get failed,
# 1 the daemons did not come up (their logs are in /var/log/slurm-chute).
set -euo pipefail

CONF_DIR=/etc/slurm
STATE=/var/spool/slurm-chute
LOGS=/var/log/slurm-chute
NODE=$(hostname -s)

stop() {
    for daemon in slurmd slurmctld; do
        if [[ -f "$STATE/$daemon.pid" ]]; then
            kill "$(cat "$STATE/$daemon.pid")" 2>/dev/null || true
            rm -f "$STATE/$daemon.pid"
        fi
    done
}

if [[ "${1:-}" == stop ]]; then
    stop
    exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
    echo "install_and_start.sh: needs root (apt-get and the daemons)" >&2
    exit 2
fi

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
    export DEBIAN_FRONTEND=noninteractive
    if ! { apt-get update -q >/dev/null && \
           apt-get install -y -q --no-install-recommends slurm-wlm slurm-client munge >/dev/null; }; then
        echo "install_and_start.sh: apt-get could not install slurm-wlm and munge" >&2
        exit 3
    fi
fi

# munge: the key the package made; munged runs as its own user with its socket in /run/munge.
if [[ ! -s /etc/munge/munge.key ]]; then
    mungekey --create --keyfile /etc/munge/munge.key
fi
chown munge:munge /etc/munge/munge.key
chmod 400 /etc/munge/munge.key
install -d -o munge -g munge -m 0755 /run/munge
install -d -o munge -g munge -m 0700 /var/lib/munge /var/log/munge
if ! munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
    runuser -u munge -- /usr/sbin/munged
    for _ in $(seq 50); do munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
fi

# The node as slurmd sees the hardware (not `nproc`, which follows OMP_NUM_THREADS), with
# 1 GB of memory left to the system so a job's --mem never exceeds the node's.
HARDWARE=$(slurmd -C | head -n 1)
field() { sed -n "s/.*$1=\([0-9]*\).*/\1/p" <<<"$HARDWARE"; }
CPUS=$(field CPUs)
MEM_MB=$(( $(field RealMemory) - 1000 ))
LAYOUT="Boards=$(field Boards) SocketsPerBoard=$(field SocketsPerBoard) CoresPerSocket=$(field CoresPerSocket) ThreadsPerCore=$(field ThreadsPerCore)"
install -d -m 0755 "$CONF_DIR" "$STATE" "$STATE/ctld" "$STATE/d" "$LOGS"
CONF="$CONF_DIR/slurm.conf"
NEW_CONF=$(mktemp)
cat >"$NEW_CONF" <<EOF
# Written by chute-seg scripts/slurm/install_and_start.sh: a one-node test cluster.
ClusterName=chuteseg
SlurmctldHost=$NODE
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$LOGS/slurmctld.log
SlurmdLogFile=$LOGS/slurmd.log
# plain processes: no systemd, no cgroups on this kind of machine
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
# finished jobs stay visible to squeue and scontrol for 2 h: the plugin's squeue status needs
# >= 120 s, and the test reads each job's tasks after the whole run
MinJobAge=7200
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=10
NodeName=$NODE CPUs=$CPUS $LAYOUT RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF

running() { [[ -f "$STATE/$1.pid" ]] && kill -0 "$(cat "$STATE/$1.pid")" 2>/dev/null; }

if ! cmp -s "$NEW_CONF" "$CONF" 2>/dev/null; then
    mv "$NEW_CONF" "$CONF"
    chmod 644 "$CONF"
    stop  # a changed configuration: start afresh
    sleep 1
else
    rm -f "$NEW_CONF"
fi

running slurmctld || slurmctld
for _ in $(seq 100); do scontrol ping >/dev/null 2>&1 && break; sleep 0.2; done
running slurmd || slurmd
# the node comes up idle within seconds; one that was down is brought back
for _ in $(seq 150); do
    state=$(sinfo -h -n "$NODE" -o %T 2>/dev/null || true)
    case "$state" in
        idle|mixed|allocated) echo "slurm: node $NODE $state, $CPUS CPUs, ${MEM_MB} MB"; exit 0 ;;
        down*|drain*) scontrol update nodename="$NODE" state=resume >/dev/null 2>&1 || true ;;
    esac
    sleep 0.2
done
echo "install_and_start.sh: node $NODE did not come up (state '${state:-none}'); see $LOGS" >&2
exit 1
