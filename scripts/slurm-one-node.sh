#!/usr/bin/env bash
# slurm-one-node.sh: start a one-node Slurm on this machine (Debian's slurm-wlm and
# munge), for testing `cga sweep slurm` (docs/sweeps.md). Idempotent; run as root.
#   bash scripts/slurm-one-node.sh          install if missing, write the config, start
#   bash scripts/slurm-one-node.sh stop     stop the daemons it started
# One node (this host, its cores), one partition "debug"; no cgroups (proctrack/linuxproc,
# task/none), so it needs no systemd. It says which daemon failed and prints its log.
set -euo pipefail
conf=/etc/slurm/slurm.conf
state=/var/spool/slurmctld spool=/var/spool/slurmd logs=/var/log/slurm
if [ "${1:-}" = stop ]; then
  for p in /run/slurmd.pid /run/slurmctld.pid /run/munge/munged.pid; do
    [ -f "$p" ] && kill "$(cat "$p")" 2>/dev/null || true
  done
  exit 0
fi
if ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge
fi
host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
mkdir -p /etc/slurm "$state" "$spool" "$logs" /run/munge
cat > "$conf" <<CONF
ClusterName=cga
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
StateSaveLocation=$state
SlurmdSpoolDir=$spool
SlurmctldLogFile=$logs/slurmctld.log
SlurmdLogFile=$logs/slurmd.log
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
printf 'CgroupPlugin=autodetect\nIgnoreSystemd=yes\n' > /etc/slurm/cgroup.conf
[ -s /etc/munge/munge.key ] || mungekey --create
chown -R munge:munge /etc/munge /run/munge /var/lib/munge /var/log/munge 2>/dev/null || true
pgrep -x munged >/dev/null || /usr/sbin/munged --force
pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd
for _ in $(seq 30); do
  sinfo -h -o %T 2>/dev/null | grep -Eq '^(idle|mixed|allocated)' && { sinfo; exit 0; }
  sleep 1
done
echo "slurm-one-node: the node did not come up; the daemons' logs:" >&2
pgrep -a slurm >&2 || true
tail -n 20 "$logs"/slurmctld.log "$logs"/slurmd.log >&2 || true
exit 1
