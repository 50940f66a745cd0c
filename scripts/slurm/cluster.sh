#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, in one folder, for trying the Slurm recipes of
# docs/benchmark.md and docs/dataset-format.md on a real scheduler (scripts/slurm/test.sh).
#
#   bash scripts/slurm/cluster.sh start  DIR   write DIR/slurm.conf and a munge key, start munged,
#                                              slurmctld and slurmd, wait until the node is idle
#   bash scripts/slurm/cluster.sh status DIR   which daemons run; the node as sinfo sees it
#   bash scripts/slurm/cluster.sh stop   DIR   cancel the jobs, stop the daemons (TERM, then KILL)
#
# Then point the clients at it: `export SLURM_CONF=DIR/slurm.conf` (sbatch, squeue, sinfo, ...).
# Needs root (the daemons run as root; there is no slurm user) and Debian's slurmctld, slurmd,
# slurm-client and munge (`bash scripts/setup.sh --slurm`). No systemd: the daemons run in the
# foreground as background processes of this script, with their pids in DIR/pids. They speak
# only over 127.0.0.1, on ports DRAPE_SLURM_PORT and DRAPE_SLURM_PORT + 1 (default 6817, 6818:
# Slurm's own); munge uses a socket in DIR/munge, not the system's.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
say() { printf '[slurm] %s\n' "$*"; }
die() { printf '[slurm] error: %s\n' "$*" >&2; exit 1; }

[ $# -eq 2 ] || die "usage: $0 start|stop|status DIR"
CMD="$1"
mkdir -p "$2"
DIR="$(cd "$2" && pwd)"
CONF="$DIR/slurm.conf"
export SLURM_CONF="$CONF"
PORT="${DRAPE_SLURM_PORT:-6817}"
WAIT_S="${DRAPE_SLURM_WAIT_S:-60}"
DAEMONS=(munged slurmctld slurmd)

# the pid recorded for a daemon, if that process is still that daemon (an ended one waiting to
# be reaped has an empty cmdline, so it counts as ended; a reused pid names another program)
alive() {
  local pid
  pid="$(cat "$DIR/pids/$1.pid" 2>/dev/null)" || return 1
  [ -n "$pid" ] && tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline" | grep -q "$1" || return 1
  echo "$pid"
}

write_config() {
  mkdir -p "$DIR"/{munge,state,spool,run,log,pids}
  chmod 700 "$DIR" "$DIR/munge"
  local node
  # the node as slurmd sees this machine (CPUs, sockets, cores, memory), renamed to localhost
  node="$(slurmd -C 2>/dev/null | head -n1 | grep '^NodeName=' | sed 's/^NodeName=[^ ]*/NodeName=localhost/; s/ UpTime=.*//')" \
    || true
  [ -n "$node" ] || node="NodeName=localhost CPUs=$(nproc)"
  node="$node NodeAddr=127.0.0.1 NodeHostname=localhost State=UNKNOWN"
  sed -e "s|@DIR@|$DIR|g" -e "s|@CTLD_PORT@|$PORT|g" -e "s|@SLURMD_PORT@|$((PORT + 1))|g" \
    -e "s|@NODE_LINE@|$node|" "$HERE/slurm.conf.in" >"$CONF"
}

# munge: a fresh key for this cluster only (the daemons and clients here share it)
munge_key() {
  local key="$DIR/munge/munge.key"
  [ -s "$key" ] && return 0
  if ! mungekey --create --keyfile="$key" 2>/dev/null; then
    dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
  fi
  chmod 400 "$key"
}

# run a daemon in the foreground, in the background of this script, in a session of its own
# (so it outlives this script), its output in DIR/log/NAME.out. Returns once the forked shell
# has become the daemon: until its exec the process still shows this script's command line, and
# on a busy machine that lasts long enough for `alive` to call a starting daemon dead.
launch() {
  local name="$1"; shift
  setsid "$@" >"$DIR/log/$name.out" 2>&1 </dev/null &
  local pid=$! i
  echo "$pid" >"$DIR/pids/$name.pid"
  for ((i = 0; i < 100; i++)); do
    alive "$name" >/dev/null && return 0
    [ "$(awk '{print $3}' 2>/dev/null <"/proc/$pid/stat")" = Z ] && return 1
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
  return 1
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

show_logs() {
  local f
  for f in "$DIR"/log/*; do
    [ -s "$f" ] || continue
    echo "----- $f (last 15 lines)" >&2
    tail -n 15 "$f" >&2
  done
}

start_failed() { show_logs; stop; die "$1 ended before it was running (logs above)"; }

start() {
  [ "$(id -u)" -eq 0 ] || die "run as root: the daemons run as root here"
  local tool
  for tool in munged mungekey slurmctld slurmd sinfo sbatch; do
    command -v "$tool" >/dev/null 2>&1 || die "$tool is missing: run \`bash scripts/setup.sh --slurm\`"
  done
  for d in "${DAEMONS[@]}"; do
    if pid="$(alive "$d")"; then die "$d already runs for $DIR (pid $pid): stop it first"; fi
  done
  local p
  for p in "$PORT" "$((PORT + 1))"; do
    port_free "$p" || die "port $p on 127.0.0.1 is taken (another cluster?): set DRAPE_SLURM_PORT to a free pair"
  done
  write_config
  munge_key
  launch munged munged --foreground --force --socket="$DIR/munge/munge.socket" \
    --key-file="$DIR/munge/munge.key" --log-file="$DIR/log/munged.log" \
    --pid-file="$DIR/run/munged.pid" --seed-file="$DIR/munge/munged.seed" || start_failed munged
  local i
  for ((i = 0; i < 20; i++)); do
    munge -n -S "$DIR/munge/munge.socket" 2>/dev/null | unmunge -S "$DIR/munge/munge.socket" >/dev/null 2>&1 && break
    sleep 0.5
  done
  ((i < 20)) || { show_logs; stop; die "munged did not answer within 10 s"; }
  launch slurmctld slurmctld -D -c -f "$CONF" || start_failed slurmctld
  launch slurmd slurmd -D -N localhost -f "$CONF" || start_failed slurmd
  local state=""
  for ((i = 0; i < WAIT_S; i++)); do
    for d in "${DAEMONS[@]}"; do
      alive "$d" >/dev/null || { show_logs; stop; die "$d exited while starting (logs above)"; }
    done
    state="$(timeout 5 sinfo -h -N -n localhost -o %T 2>/dev/null || true)"
    [ "$state" = idle ] && break
    sleep 1
  done
  [ "$state" = idle ] || { show_logs; stop; die "the node was not idle within ${WAIT_S} s (state: '${state:-none}')"; }
  say "cluster up in $DIR after ${i} s: node localhost idle ($(sinfo -h -N -n localhost -o '%c CPUs, partition %P'))"
  say "clients: export SLURM_CONF=$CONF"
}

stop() {
  local d pid i
  if alive slurmctld >/dev/null; then
    timeout 10 scancel --quiet --user=root 2>/dev/null || true
    for ((i = 0; i < 15; i++)); do
      [ -z "$(timeout 5 squeue -h -t RUNNING,COMPLETING,PENDING 2>/dev/null || true)" ] && break
      sleep 1
    done
  fi
  for d in slurmd slurmctld munged; do
    pid="$(alive "$d")" || { rm -f "$DIR/pids/$d.pid"; continue; }
    kill -TERM "$pid" 2>/dev/null || true
    for ((i = 0; i < 30; i++)); do
      alive "$d" >/dev/null || break
      sleep 0.5
    done
    if alive "$d" >/dev/null; then
      say "$d (pid $pid) ignored TERM for 15 s: killing it"
      kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$DIR/pids/$d.pid"
  done
  say "cluster in $DIR stopped"
}

status() {
  local d pid up=0
  for d in "${DAEMONS[@]}"; do
    if pid="$(alive "$d")"; then say "$d: running (pid $pid)"; up=$((up + 1)); else say "$d: not running"; fi
  done
  if alive slurmctld >/dev/null; then timeout 5 sinfo -N -l || true; fi
  [ "$up" -eq "${#DAEMONS[@]}" ]
}

case "$CMD" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) die "unknown command '$CMD'; allowed: start, stop, status" ;;
esac
