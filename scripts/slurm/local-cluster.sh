#!/usr/bin/env bash
# A real single-node Slurm cluster (Debian 12's slurmctld/slurmd 22.05 and munge), started without
# systemd and kept entirely under DIR: config, state, spool, logs, pid files, munge key and socket.
#
#   scripts/slurm/local-cluster.sh start DIR    # writes DIR/etc/slurm.conf, starts the daemons,
#                                                # waits until sinfo shows the node idle
#   scripts/slurm/local-cluster.sh status DIR   # daemons, sinfo, squeue
#   scripts/slurm/local-cluster.sh stop DIR     # cancels its jobs, stops everything it started
#
# Then point Slurm's commands at it:  . DIR/env   (exports SLURM_CONF=DIR/etc/slurm.conf)
#
# Run as root (slurmd launches jobs as their submitting user; munged is run as the munge user).
# Environment: LOCAL_CLUSTER_AUTH=munge (default) or none (AuthType=auth/none, no munged);
# LOCAL_CLUSTER_TIMEOUT=seconds to wait for the node to come up (default 30).
# Ports: two free TCP ports picked at start (not Slurm's 6817/6818), written into slurm.conf.
# The node is "localhost" (127.0.0.1) with CPUs=2, whatever the machine's hostname is.
set -euo pipefail

usage() { echo "usage: $0 start|stop|status DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
cmd=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)
conf=$dir/etc/slurm.conf
export SLURM_CONF=$conf
# Every process this script starts carries this marker in its environment, and so do the
# slurmstepd processes slurmd forks; stop uses it to find stragglers.
marker="POLYVIEW_LOCAL_CLUSTER=$dir"
timeout=${LOCAL_CLUSTER_TIMEOUT:-30}

die() { echo "local-cluster: $*" >&2; exit 1; }

show_logs() {
  local f
  for f in "$dir"/log/*.log; do
    [ -f "$f" ] || continue
    echo "----- $f (last 40 lines) -----" >&2
    tail -n 40 "$f" >&2
  done
}

# pid from a pid file if that process is alive and is the named program.
live_pid() {
  local file=$1 name=$2 pid
  [ -f "$file" ] || return 1
  pid=$(cat "$file" 2>/dev/null) || return 1
  [[ $pid =~ ^[0-9]+$ ]] || return 1
  local argv0
  argv0=$(tr '\0' '\n' <"/proc/$pid/cmdline" 2>/dev/null | head -n 1) || return 1
  [ "${argv0##*/}" = "$name" ] || return 1
  echo "$pid"
}

# Processes (other than this shell) whose environment carries the marker.
marked_pids() {
  local f p
  # One grep over every environment (NUL-separated entries, whole-entry match).
  grep -lzxF -- "$marker" /proc/[0-9]*/environ 2>/dev/null | while read -r f; do
    p=${f#/proc/}
    p=${p%/environ}
    [ "$p" = "$$" ] || [ "$p" = "$BASHPID" ] || echo "$p"
  done
  return 0
}

port_free() {
  ! ss -Htln "( sport = :$1 )" 2>/dev/null | grep -q .
}

pick_ports() {
  local base tries=0
  while [ $tries -lt 50 ]; do
    base=$((20000 + RANDOM % 20000))
    if port_free "$base" && port_free $((base + 1)); then
      echo "$base"
      return 0
    fi
    tries=$((tries + 1))
  done
  die "no two free consecutive TCP ports found"
}

write_config() {
  local ctld_port=$1 auth=$2 host
  host=$(hostname -s)
  mkdir -p "$dir/etc" "$dir/state" "$dir/spool/slurmd-localhost" "$dir/log" "$dir/run"
  {
    echo "# Written by scripts/slurm/local-cluster.sh: a single-node cluster under $dir"
    echo "ClusterName=polyview-local"
    # slurmctld only runs on the host named here, so it is this machine's own short hostname.
    echo "SlurmctldHost=$host(127.0.0.1)"
    echo "SlurmctldPort=$ctld_port"
    echo "SlurmdPort=$((ctld_port + 1))"
    echo "SlurmUser=root"
    echo "SlurmdUser=root"
    if [ "$auth" = munge ]; then
      echo "AuthType=auth/munge"
      echo "CredType=cred/munge"
      echo "AuthInfo=socket=$dir/munge/munge.socket"
    else
      echo "AuthType=auth/none"
      echo "CredType=cred/none"
    fi
    echo "StateSaveLocation=$dir/state"
    echo "SlurmdSpoolDir=$dir/spool/slurmd-%n"
    echo "SlurmctldPidFile=$dir/run/slurmctld.pid"
    echo "SlurmdPidFile=$dir/run/slurmd-%n.pid"
    echo "SlurmctldLogFile=$dir/log/slurmctld.log"
    echo "SlurmdLogFile=$dir/log/slurmd.log"
    echo "SlurmctldDebug=info"
    echo "SlurmdDebug=info"
    # No cgroups here (no systemd): plain /proc process tracking, no task binding, no accounting.
    echo "ProctrackType=proctrack/linuxproc"
    echo "TaskPlugin=task/none"
    echo "JobAcctGatherType=jobacct_gather/none"
    echo "AccountingStorageType=accounting_storage/none"
    echo "JobCompType=jobcomp/none"
    echo "SelectType=select/cons_tres"
    echo "SelectTypeParameters=CR_CPU"
    echo "SchedulerType=sched/backfill"
    # Start a batch job as soon as it is submitted (the default waits up to 3 s to batch them).
    echo "SchedulerParameters=batch_sched_delay=0"
    echo "MpiDefault=none"
    echo "MailProg=/bin/true"
    echo "ReturnToService=2"
    echo "SlurmdTimeout=60"
    echo "InactiveLimit=0"
    echo "KillWait=5"
    echo "MinJobAge=300"
    echo "NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN"
    echo "PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP"
  } >"$conf"
  echo "export SLURM_CONF=$conf" >"$dir/env"
}

start_munge() {
  local m=$dir/munge
  mkdir -p "$m"
  # munged runs as the munge user and refuses directories others can write; DIR and its parents
  # must be searchable by munge (mktemp -d makes 0700 folders, so open DIR itself).
  chmod 0755 "$dir"
  if ! runuser -u munge -- test -x "$dir"; then
    die "the munge user cannot reach $dir (a parent folder is not searchable: chmod o+x it), or use LOCAL_CLUSTER_AUTH=none"
  fi
  if [ ! -s "$m/munge.key" ]; then
    dd if=/dev/urandom of="$m/munge.key" bs=1024 count=1 status=none
  fi
  chown -R munge:munge "$m"
  chmod 0755 "$m"   # the socket folder must be searchable by every user
  chmod 0400 "$m/munge.key"
  if ! runuser -u munge -- env "$marker" munged \
      --socket="$m/munge.socket" --key-file="$m/munge.key" --pid-file="$m/munged.pid" \
      --log-file="$m/munged.log" --seed-file="$m/munged.seed" </dev/null >>"$dir/log/munged-start.log" 2>&1; then
    cat "$dir/log/munged-start.log" >&2
    [ -f "$m/munged.log" ] && tail -n 20 "$m/munged.log" >&2
    die "munged did not start"
  fi
  # munged's own log lives beside its socket (munge owns that folder); link it among the logs.
  ln -sf "$m/munged.log" "$dir/log/munged.log"
}

node_state() {
  timeout 5 sinfo -h -N -n localhost -o '%T' 2>/dev/null | head -n 1
}

do_start() {
  command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v sinfo >/dev/null \
    || die "slurmctld, slurmd and slurm-client are not installed (apt-get install slurmctld slurmd slurm-client munge)"
  [ "$(id -u)" -eq 0 ] || die "run as root (slurmd starts jobs as their users)"
  if live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null; then
    die "a cluster is already running under $dir (stop it first)"
  fi
  local auth=${LOCAL_CLUSTER_AUTH:-munge} port
  case $auth in munge | none) ;; *) die "LOCAL_CLUSTER_AUTH must be munge or none" ;; esac
  if [ "$auth" = munge ]; then
    command -v munged >/dev/null || die "munged is not installed (apt-get install munge), or use LOCAL_CLUSTER_AUTH=none"
  fi
  port=$(pick_ports)
  write_config "$port" "$auth"
  : >"$dir/log/slurmctld.log"
  : >"$dir/log/slurmd.log"
  [ "$auth" = munge ] && start_munge

  # -i: ignore state from an earlier run in this folder; both daemonise and write their pid files.
  env "$marker" slurmctld -i -f "$conf" </dev/null >>"$dir/log/slurmctld.log" 2>&1 \
    || { show_logs; die "slurmctld did not start"; }
  env "$marker" slurmd -N localhost -f "$conf" </dev/null >>"$dir/log/slurmd.log" 2>&1 \
    || { show_logs; die "slurmd did not start"; }

  local t0=$SECONDS state=""
  while :; do
    state=$(node_state || true)
    [ "$state" = idle ] && break  # "idle*" would mean slurmd is not responding
    local gone=""
    live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null || gone="slurmctld exited"
    live_pid "$dir/run/slurmd-localhost.pid" slurmd >/dev/null || gone="slurmd exited"
    if [ -n "$gone" ] && [ $((SECONDS - t0)) -ge 2 ]; then
      echo "local-cluster: $gone while waiting for the node (sinfo says: '${state:-nothing}')" >&2
      show_logs
      do_stop >/dev/null 2>&1 || true
      exit 1
    fi
    if [ $((SECONDS - t0)) -ge "$timeout" ]; then
      echo "local-cluster: the node is not idle after ${timeout}s (sinfo says: '${state:-nothing}')" >&2
      sinfo -N -l >&2 || true
      show_logs
      do_stop >/dev/null 2>&1 || true
      exit 1
    fi
    sleep 0.2
  done
  echo "local-cluster: up in $((SECONDS - t0))s under $dir (ports $port, $((port + 1)); auth $auth)"
  echo "local-cluster: . $dir/env   # or: export SLURM_CONF=$conf"
}

# Sends a signal to a pid list, waits up to $3 seconds for them to go.
kill_wait() {
  local sig=$1 wait_s=$2
  shift 2
  [ $# -gt 0 ] || return 0
  kill "-$sig" "$@" 2>/dev/null || true
  local i=0 alive
  while [ $i -lt $((wait_s * 10)) ]; do
    alive=()
    for p in "$@"; do [ -d "/proc/$p" ] && alive+=("$p"); done
    [ ${#alive[@]} -eq 0 ] && return 0
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}

do_stop() {
  [ -f "$conf" ] || { echo "local-cluster: nothing to stop under $dir"; return 0; }
  if live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null; then
    # Cancel this cluster's jobs first, so slurmd ends their steps itself.
    timeout 10 scancel --quiet --full --partition=local 2>/dev/null || true
    local i=0
    while [ $i -lt 50 ] && [ -n "$(timeout 5 squeue -h -o %i 2>/dev/null)" ]; do
      sleep 0.2
      i=$((i + 1))
    done
  fi
  local pids=() p
  p=$(live_pid "$dir/run/slurmd-localhost.pid" slurmd) && pids+=("$p")
  p=$(live_pid "$dir/run/slurmctld.pid" slurmctld) && pids+=("$p")
  kill_wait TERM 10 "${pids[@]}" || kill_wait KILL 2 "${pids[@]}" || true
  p=$(live_pid "$dir/munge/munged.pid" munged) && { kill_wait TERM 5 "$p" || kill_wait KILL 2 "$p" || true; }
  # Anything left that we started (slurmstepd, job scripts that ignored the cancel).
  mapfile -t pids < <(marked_pids)
  if [ ${#pids[@]} -gt 0 ]; then
    echo "local-cluster: killing leftover processes ${pids[*]}" >&2
    kill_wait TERM 3 "${pids[@]}" || kill_wait KILL 2 "${pids[@]}" || true
  fi
  rm -f "$dir/run/"*.pid
  echo "local-cluster: stopped ($dir)"
}

do_status() {
  [ -f "$conf" ] || { echo "local-cluster: no cluster configured under $dir"; return 3; }
  local rc=0 p
  for d in "slurmctld:$dir/run/slurmctld.pid" "slurmd:$dir/run/slurmd-localhost.pid" "munged:$dir/munge/munged.pid"; do
    if p=$(live_pid "${d#*:}" "${d%%:*}"); then
      echo "${d%%:*}: running (pid $p)"
    elif [ "${d%%:*}" = munged ] && ! grep -q auth/munge "$conf"; then
      :
    else
      echo "${d%%:*}: not running"
      rc=3
    fi
  done
  echo "SLURM_CONF=$conf"
  if [ $rc -eq 0 ]; then
    sinfo -N -l || rc=3
    squeue || rc=3
  fi
  return $rc
}

case $cmd in
  start) do_start ;;
  stop) do_stop ;;
  status) do_status ;;
  *) usage ;;
esac
