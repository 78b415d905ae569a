#!/usr/bin/env bash
# A single-node SLURM cluster on this machine, for the tests (tests/test_slurm.py).
#
#   tests/slurm/cluster.sh up      install (apt) if needed, write the config, start
#                                  munged, slurmctld and slurmd; wait until the node is idle
#   tests/slurm/cluster.sh down    stop the daemons this script started, by their PID files
#   tests/slurm/cluster.sh status  print the PID of each daemon this script runs
#   tests/slurm/cluster.sh env     print the environment a client needs (SLURM_CONF=...)
#
# Everything lives in $QS_SLURM_DIR (default /tmp/quietstance-slurm; created mode 700, and
# refused if another user owns it or others can write it): slurm.conf, the
# munge key and socket, spool, state, logs and PID files. The one thing outside it is
# /etc/slurm/slurm.conf, a symlink to our slurm.conf, made only where no slurm.conf is
# there and removed by `down`: commands inside a job (srun) read the default path,
# because snakemake-executor-plugin-slurm-jobstep removes SLURM_CONF from the job's
# environment.
# `up` and `down` are idempotent: `up` leaves running daemons alone (and resumes a node an
# earlier run left drained); `down` cancels the cluster's jobs, then stops only processes
# whose PID file is in that folder, whose process name is the daemon's and whose command
# line names that folder (a reused PID is never killed), and never kills by name.
#
# Known to work: Debian 12, slurm-wlm 22.05.8, munge 0.5.15, as root, without systemd or
# cgroups (ProctrackType=proctrack/linuxproc, TaskPlugin=task/none). No accounting
# database: clients query job status with squeue, so MinJobAge is kept long (1 h) for
# finished jobs to stay visible; slurmctld's log records every job for the test.
set -euo pipefail
# The daemons (munged, slurmctld, slurmd) are in /usr/sbin, which a non-login PATH may lack.
export PATH="$PATH:/usr/sbin:/sbin"

DIR="${QS_SLURM_DIR:-/tmp/quietstance-slurm}"
CONF="$DIR/slurm.conf"
ETC_CONF=/etc/slurm/slurm.conf
CTLD_PORT="${QS_SLURM_CTLD_PORT:-16817}"
SLURMD_PORT="${QS_SLURM_SLURMD_PORT:-16818}"
DAEMONS=(munged slurmctld slurmd)

die() {
    echo "cluster.sh: $*" >&2
    exit 1
}

pidfile() { echo "$DIR/run/$1.pid"; }

# PID of a daemon we started, if it is alive and really that daemon; else nothing:
# its process name must be the daemon's and its command line must name our folder.
running_pid() {
    local name=$1 file pid
    file=$(pidfile "$name")
    [[ -s $file ]] || return 0
    pid=$(tr -dc '0-9' <"$file")
    [[ -n $pid && -r /proc/$pid/comm ]] || return 0
    [[ $(cat "/proc/$pid/comm" 2>/dev/null) == "$name" ]] || return 0
    if grep -qF -- "$DIR" "/proc/$pid/cmdline" 2>/dev/null; then
        echo "$pid"
    fi
}

make_dir() {
    mkdir -p -m 700 "$DIR"
    [[ $(stat -c %u "$DIR") == $(id -u) ]] || die "$DIR belongs to another user: refusing to use it"
    [[ $(($(stat -c '%#a' "$DIR") & 8#022)) == 0 ]] || die "$DIR is writable by others: refusing to use it"
}

install_packages() {
    local tool missing=0
    for tool in munged slurmctld slurmd sinfo squeue sbatch srun; do
        command -v "$tool" >/dev/null || missing=1
    done
    ((missing)) || return 0
    [[ $(id -u) == 0 ]] || die "slurm-wlm/munge are not installed and we are not root"
    command -v apt-get >/dev/null || die "slurm-wlm/munge are not installed and there is no apt-get"
    echo "cluster.sh: installing munge and slurm-wlm (apt)" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -q -o DPkg::Lock::Timeout=300 --no-install-recommends munge slurm-wlm >"$DIR/apt.log" 2>&1 ||
        { apt-get update -q >>"$DIR/apt.log" 2>&1 &&
            apt-get install -y -q -o DPkg::Lock::Timeout=300 --no-install-recommends munge slurm-wlm >>"$DIR/apt.log" 2>&1; } ||
        die "apt-get install munge slurm-wlm failed (see $DIR/apt.log)"
    for tool in munged slurmctld slurmd sinfo squeue sbatch srun; do
        command -v "$tool" >/dev/null || die "$tool is missing after installing munge and slurm-wlm"
    done
}

write_config() {
    local host mem cpus real
    host=$(hostname -s)
    # The node line from slurmd -C, with RealMemory set below what the machine has.
    read -r cpus mem < <(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*RealMemory=\([0-9]*\).*/\1 \2/p') || true
    [[ -n $cpus && -n $mem ]] || die "could not read CPUs and RealMemory from slurmd -C"
    real=$((mem * 8 / 10))
    mkdir -p -m 700 "$DIR"/{run,log,spool/slurmd,state,munge}
    chmod 700 "$DIR/munge"
    if [[ ! -s $DIR/munge/munge.key ]]; then
        dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
        chmod 400 "$DIR/munge/munge.key"
    fi
    cat >"$CONF" <<EOF
# Written by tests/slurm/cluster.sh: a one-node cluster on 127.0.0.1.
ClusterName=quietstance
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/munge/munge.socket
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool/slurmd
SlurmctldPidFile=$(pidfile slurmctld)
SlurmdPidFile=$(pidfile slurmd)
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=3600
DefMemPerCPU=1000
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$real State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

link_etc_conf() {
    if [[ -L $ETC_CONF && $(readlink "$ETC_CONF") == "$CONF" ]]; then return 0; fi
    [[ ! -e $ETC_CONF && ! -L $ETC_CONF ]] ||
        die "$ETC_CONF exists and is not ours: refusing to replace another cluster's config"
    mkdir -p "$(dirname "$ETC_CONF")"
    ln -s "$CONF" "$ETC_CONF"
}

unlink_etc_conf() {
    if [[ -L $ETC_CONF && $(readlink "$ETC_CONF") == "$CONF" ]]; then rm -f "$ETC_CONF"; fi
}

start() {
    local pid
    pid=$(running_pid munged)
    if [[ -z $pid ]]; then
        munged --force --key-file="$DIR/munge/munge.key" --socket="$DIR/munge/munge.socket" \
            --pid-file="$(pidfile munged)" --log-file="$DIR/log/munged.log" \
            --seed-file="$DIR/munge/munged.seed"
    fi
    pid=$(running_pid slurmctld)
    [[ -n $pid ]] || slurmctld -f "$CONF"
    pid=$(running_pid slurmd)
    [[ -n $pid ]] || slurmd -f "$CONF"
}

wait_idle() {
    local i state="" host
    host=$(hostname -s)
    for i in $(seq 1 60); do
        state=$(SLURM_CONF=$CONF sinfo -h -o %t 2>/dev/null | head -n1 || true)
        case $state in
        idle | mix | alloc)
            echo "cluster.sh: node $host is $state after ${i}s" >&2
            return 0
            ;;
        drain* | drng | down*)
            # left drained or down by an earlier run (e.g. a killed slurmd): resume it
            SLURM_CONF=$CONF scontrol update nodename="$host" state=resume >/dev/null 2>&1 || true
            ;;
        esac
        sleep 1
    done
    die "the node did not become idle in 60 s (last state '$state'; see $DIR/log/)"
}

# Cancel every job of this cluster (ours alone: SLURM_CONF is our config), batch
# scripts and steps included, so that nothing keeps running after slurmd stops.
cancel_jobs() {
    [[ -n $(running_pid slurmctld) ]] || return 0
    SLURM_CONF=$CONF scancel --quiet --full --user="$(id -un)" >/dev/null 2>&1 || true
}

stop() {
    local name pid i
    cancel_jobs
    for name in slurmd slurmctld munged; do
        pid=$(running_pid "$name")
        if [[ -n $pid ]]; then
            kill "$pid" 2>/dev/null || true
            for i in $(seq 1 100); do
                [[ -d /proc/$pid ]] || break
                sleep 0.1
            done
            # still there after 10 s, and still our daemon: force it
            if [[ -n $(running_pid "$name") ]]; then kill -9 "$pid" 2>/dev/null || true; fi
        fi
        rm -f "$(pidfile "$name")"
    done
}

case "${1:-}" in
up)
    make_dir
    install_packages
    if [[ -z $(running_pid slurmctld) ]]; then write_config; fi
    link_etc_conf
    start
    wait_idle
    ;;
down)
    stop
    unlink_etc_conf
    ;;
status)
    for name in "${DAEMONS[@]}"; do echo "$name $(running_pid "$name")"; done
    ;;
env)
    echo "SLURM_CONF=$CONF"
    ;;
*)
    die "usage: $0 up|down|status|env"
    ;;
esac
