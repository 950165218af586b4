# slurm-one-node.sh - sourced by tests: a one-node Slurm cluster (Debian's slurm-wlm and
# munge) on loopback inside the caller's private network namespace, all state under DIR.
#
#   slurm_start DIR     # writes DIR/slurm.conf, starts munged, slurmctld, slurmd; exports
#                       # SLURM_CONF; returns 1 (with the logs printed) if the node is not up
#   slurm_stop          # stops the three daemons by their pid files, removes the socket dir
#
# SlurmUser=root, proctrack/linuxproc and task/none (no cgroups), select/cons_tres, the
# munge key the package created (/etc/munge/munge.key, copied), a munge socket of its own.  glibc's
# getaddrinfo(AI_ADDRCONFIG), which Slurm uses, finds no IPv4 when 127.0.0.1 is the only
# address, so a second loopback address (127.0.0.2) is added to lo.
slurm_start() {
  SLURM_DIR="$1"
  local d="$SLURM_DIR" host
  host="$(hostname -s)"
  mkdir -p "$d/state" "$d/spool" "$d/log"
  # munged wants every directory above its socket searchable by all; the scratch dir is 0700
  SLURM_SOCK_DIR="$(mktemp -d /tmp/epi-munge.XXXXXX)" && chmod 755 "$SLURM_SOCK_DIR" || return 1
  ip link set lo up
  ip addr add 127.0.0.2/8 dev lo 2>/dev/null
  cat >"$d/slurm.conf" <<EOC
ClusterName=epitest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SLURM_SOCK_DIR/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=sched_min_interval=0,batch_sched_delay=0
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOC
  export SLURM_CONF="$d/slurm.conf"
  # a root-owned copy: munged running as root refuses a key owned by the munge user
  install -m 0600 /etc/munge/munge.key "$d/munge.key" || return 1
  munged --socket="$SLURM_SOCK_DIR/munge.sock" --pid-file="$d/munged.pid" --log-file="$d/log/munged.log" \
    --seed-file="$d/munge.seed" --key-file="$d/munge.key" || { cat "$d/log/munged.log"; return 1; }
  slurmctld -f "$SLURM_CONF" && slurmd -f "$SLURM_CONF" || { tail -n 20 "$d"/log/*.log; return 1; }
  for _ in $(seq 100); do
    sinfo -h -o %T 2>/dev/null | grep -q idle && return 0
    sleep 0.1
  done
  echo "slurm_start: the node did not come up"; sinfo; tail -n 20 "$d"/log/*.log
  return 1
}
slurm_stop() {
  local p
  for p in slurmd slurmctld munged; do
    [ -s "$SLURM_DIR/$p.pid" ] && kill "$(cat "$SLURM_DIR/$p.pid")" 2>/dev/null
  done
  for _ in $(seq 50); do # they remove their pid files / exit; wait so the scratch dir can go
    local alive=0
    for p in slurmd slurmctld munged; do
      [ -s "$SLURM_DIR/$p.pid" ] && kill -0 "$(cat "$SLURM_DIR/$p.pid")" 2>/dev/null && alive=1
    done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  rm -rf "$SLURM_SOCK_DIR"
}
