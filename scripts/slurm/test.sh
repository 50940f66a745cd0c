#!/usr/bin/env bash
# Runs the documented Slurm recipes on a real scheduler: a one-node Slurm cluster on this machine
# (scripts/slurm/cluster.sh), shrunk workloads, and a check that what the job arrays make is what
# one process makes.
#
#   bash scripts/slurm/test.sh            (as root; `bash scripts/setup.sh --slurm` first)
#
#   1. docs/benchmark.md, "Splitting a run over machines": the Slurm array batch script (the
#      block after "Slurm array (one shard per array task ...") and the block after it (the
#      `sbatch --wait` and `drape leaderboard` lines). The test reads both blocks from the doc and
#      shrinks only the workload, so the doc cannot drift from what is tested; then it checks that
#      the shards in the one shared folder hold every trial exactly once, that every record
#      equals the one-process run's in every field but `timing` and `provenance`, and that the
#      merged leaderboard and rollout GIFs equal the one-process run's. (At present those blocks
#      are docs/benchmark.md lines 483-486 and 494-495; the log names the lines it read.)
#   2. docs/dataset-format.md, "Collecting across machines": the `drape collect --part` line of
#      the batch script and the `drape collect-merge` line, read from the doc the same way; then
#      every part holds only its shards, and the merged manifest (every shard's sha256, seed,
#      split) and every file equal a one-process collect of the same seed. (At present
#      docs/dataset-format.md lines 115 and 123.)
#
# Bounded: the cluster start waits at most 60 s, each job array and each one-process run at most
# DRAPE_SLURM_JOB_LIMIT_S (240 s); a whole pass takes under a minute on two cores. The cluster is
# stopped on any exit. DRAPE_SLURM_KEEP=1 keeps the work folder (printed) for a look afterwards;
# a failed run keeps it anyway.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
T0=$SECONDS
WORK=""
# the work folder is written as $WORK, so a kept log names no temporary path
say() {
  local m="$*"
  [ -z "$WORK" ] || m="${m//"$WORK"/\$WORK}"
  printf '[slurm-test] %s after %d s: %s\n' "$(date -u +%H:%M:%S)" "$((SECONDS - T0))" "$m"
}
fail() { printf '[slurm-test] FAILED: %s\n' "$*" >&2; exit 1; }
JOB_LIMIT_S="${DRAPE_SLURM_JOB_LIMIT_S:-240}"
PY="$ROOT/.venv/bin/python"
[ -x "$PY" ] || PY=python3

# the CLI that scripts/test.sh's `cargo test --workspace` built (a separate `cargo build` would
# resolve other features and rebuild much of the workspace), wherever CARGO_TARGET_DIR puts it;
# built only when missing (at the lowest priority, since the machine is shared)
BIN="${CARGO_TARGET_DIR:-$ROOT/target}/debug"
if [ ! -x "$BIN/drape" ]; then
  say "building the drape CLI (debug)"
  nice -n 19 cargo build --quiet --bin drape
fi
[ -x "$BIN/drape" ] || fail "no drape binary at $BIN/drape after cargo build"
export PATH="$BIN:$PATH"
# errors of the CLI in one line, not with a backtrace
unset RUST_BACKTRACE RUST_LIB_BACKTRACE

WORK="$(mktemp -d "${TMPDIR:-/tmp}/drape-slurm.XXXXXX")"
CLUSTER="$WORK/cluster"
cleanup() {
  local rc=$?
  bash "$ROOT/scripts/slurm/cluster.sh" stop "$CLUSTER" 2>&1 | sed "s#$WORK#\$WORK#g" || true
  if [ "${DRAPE_SLURM_KEEP:-0}" = 1 ] || [ "$rc" -ne 0 ]; then
    printf '[slurm-test] work folder kept: %s\n' "$WORK"
  else
    rm -rf "$WORK"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# the fenced block after the first line matching a pattern: prints "FIRST LAST" (its line numbers)
block_lines() {
  awk -v pat="$2" '
    !found && $0 ~ pat { found = 1; next }
    found && /^```/ { if (!first) { first = NR + 1 } else { print first, NR - 1; exit } }' "$1"
}
# replace a string that must be there (a doc that changed makes the test say so, not drift)
must_sub() { # TEXT FROM TO
  [[ "$1" == *"$2"* ]] || fail "the documented recipe no longer contains '$2': update scripts/slurm/test.sh with it"
  printf '%s' "${1//"$2"/"$3"}"
}
# run a documented command line in the folder the jobs run in
run_line() { (cd "$WORK/jobs" && bash -euo pipefail -c "$1"); }
show_job_logs() {
  local f
  for f in "$WORK"/logs/*; do
    [ -e "$f" ] || continue
    echo "----- $f" >&2
    tail -n 20 "$f" >&2
  done
}
submit() { # SCRIPT NAME SBATCH-LINE
  local line
  line="$(must_sub "$3" "sbatch --wait" "timeout $JOB_LIMIT_S sbatch --wait --output=$WORK/logs/$2-%A_%a.out")"
  local rc=0
  run_line "$line" | tee "$WORK/logs/$2-sbatch.out" || rc=$?
  if [ "$rc" -ne 0 ]; then
    show_job_logs
    [ "$rc" -ne 124 ] || fail "the $2 job array ran past ${JOB_LIMIT_S} s (task logs above)"
    fail "an array task of the $2 job failed (sbatch --wait exited $rc; task logs above)"
  fi
  # what the scheduler says of each array task (job records stay for MinJobAge, 300 s)
  local id
  id="$(grep -o 'Submitted batch job [0-9]*' "$WORK/logs/$2-sbatch.out" | awk '{print $4}')"
  [ -n "$id" ] || fail "sbatch printed no job id for $2"
  scontrol -o show job "$id" | awk '{ s = "[slurm-test]  "
    for (i = 1; i <= NF; i++) if ($i ~ /^(ArrayTaskId|JobState|ExitCode|NodeList|NumCPUs|StartTime|EndTime)=/) s = s " " $i
    print s }'
}

say "work folder \$WORK: a new temporary folder; starting a one-node Slurm cluster in $CLUSTER"
bash scripts/slurm/cluster.sh start "$CLUSTER" 2>&1 | sed "s#$WORK#\$WORK#g"
export SLURM_CONF="$CLUSTER/slurm.conf"
# the daemons listen on the loopback interface only
if command -v ss >/dev/null 2>&1; then
  if ss -ltnpH | grep -E '"(slurmctld|slurmd)"' | awk '{print $4}' | grep -v '^127\.0\.0\.1:'; then
    fail "a Slurm daemon listens beyond 127.0.0.1 (addresses above)"
  fi
fi
# the jobs run in the folder they were submitted from, as from a checkout: models/ read there
mkdir -p "$WORK/jobs" "$WORK/logs"
ln -s "$ROOT/models" "$WORK/jobs/models"

# ---- 1. drape bench --shard over a job array, drape leaderboard over the shared folder ----------
DOC=docs/benchmark.md
read -r A B <<<"$(block_lines "$DOC" '^Slurm array \(one shard per array task')"
read -r C D <<<"$(block_lines "$DOC" '^Submit it from the checkout')"
[[ -n "${A:-}" && -n "${C:-}" ]] || fail "$DOC: the Slurm array recipe (its batch script and the lines after it) was not found"
say "bench: mirroring $DOC lines $A-$B (batch script) and $C-$D (submit and merge)"
SCRIPT="$(sed -n "${A},${B}p" "$DOC")"
# shrunk: 2 array tasks of one CPU each (both run at once on two cores), 4 trials of 3 actions
SCRIPT="$(must_sub "$SCRIPT" "--array=0-7 --cpus-per-task=2" "--array=0-1 --cpus-per-task=1")"
SMALL="--suite quick --tasks FlattenRope --agents random,mpc:8 --trials 4 --max-actions 3 --workers 1"
SCRIPT="$(must_sub "$SCRIPT" "--suite tracking --trials 50 --workers 2" "$SMALL")"
BATCH="$(sed -n "${C},${D}p" "$DOC")"
SBATCH_LINE="$(grep '^sbatch ' <<<"$BATCH")" || fail "$DOC line $C-$D: no sbatch line"
BOARD_LINE="$(grep '^drape leaderboard ' <<<"$BATCH")" || fail "$DOC line $C-$D: no drape leaderboard line"
NAME="$(awk '{print $NF}' <<<"$SBATCH_LINE")"
printf '%s\n' "$SCRIPT" >"$WORK/jobs/$NAME"
say "bench: submitting $NAME (2 array tasks) and waiting for it"
submit "$NAME" bench "$SBATCH_LINE"
say "bench: merging: $BOARD_LINE"
run_line "$BOARD_LINE" >"$WORK/logs/leaderboard.out" || fail "bench: the documented merge failed: $BOARD_LINE"
# the one-process run: the documented command without --shard, into its own folder
ONE="$(sed -e ':a' -e '/\\$/N; s/\\\n//; ta' <<<"$SCRIPT" | grep '^drape bench' \
  | sed -E 's/ +/ /g; s# --shard [^ ]+##; s# --out [^ ]+# --out one/tracking#')"
say "bench: the same run in one process: $ONE"
run_line "timeout $JOB_LIMIT_S $ONE" >"$WORK/logs/bench-one.out" || fail "bench: the one-process run failed"
run_line "drape leaderboard one/tracking --out one/board" >/dev/null || fail "bench: the one-process leaderboard failed"
OUT_DIR="$(grep -o -- '--out [^ ]*' <<<"$SCRIPT" | awk '{print $2}')"
BOARD_DIR="$(grep -o -- '--out [^ ]*' <<<"$BOARD_LINE" | awk '{print $2}')"
"$PY" - "$WORK/jobs/$OUT_DIR" "$WORK/jobs/one/tracking" "$WORK/jobs/$BOARD_DIR" "$WORK/jobs/one/board" <<'EOF'
import hashlib, json, pathlib, sys
shared, one, board, one_board = (pathlib.Path(p) for p in sys.argv[1:])
def fail(msg):
    sys.exit(f"[slurm-test] FAILED: bench: {msg}")
def records(path):
    return [json.loads(l) for l in path.read_text().splitlines() if l.strip()]
def key(r):
    return (r["suite"], r["task"], r["agent"], r["trial"])
files = sorted(p.name for p in shared.glob("*.jsonl"))
if files != ["results-0of2.jsonl", "results-1of2.jsonl"]:
    fail(f"the shared folder {shared} holds {files}, not one results file per array task")
shards = {f: records(shared / f) for f in files}
ones = {key(r): r for r in records(one / "results.jsonl")}
merged = {}
for f, rows in shards.items():
    if not rows:
        fail(f"{f} is empty: that array task ran no trial")
    for r in rows:
        if key(r) in merged:
            fail(f"trial {key(r)} is in more than one shard file")
        merged[key(r)] = r
if set(merged) != set(ones):
    fail(f"the shards hold trials {sorted(set(merged) ^ set(ones))} that the one-process run has not, or lack them")
skip = {"timing", "provenance"}
for k, r in sorted(merged.items()):
    a = {f: v for f, v in r.items() if f not in skip}
    b = {f: v for f, v in ones[k].items() if f not in skip}
    if a != b:
        diff = sorted(f for f in set(a) | set(b) if a.get(f) != b.get(f))
        fail(f"trial {k} differs from the one-process run's in the fields {diff}")
for name in ("leaderboard.csv", "leaderboard.md"):
    if (board / name).read_bytes() != (one_board / name).read_bytes():
        fail(f"{board / name} differs from the one-process run's {one_board / name}")
gifs = lambda d: {p.relative_to(d).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
                  for p in sorted(d.glob("rollouts/**/*.gif"))}
g, h = gifs(shared), gifs(one)
if not g or g != h:
    fail(f"the rollout GIFs differ from the one-process run's: {sorted(set(g.items()) ^ set(h.items()))}")
print(f"[slurm-test] bench: {len(merged)} trials in {len(files)} shard files "
      f"({', '.join(f'{f}: {len(r)}' for f, r in shards.items())}), every record equal to the "
      f"one-process run's but timing and provenance; leaderboard.csv, leaderboard.md and "
      f"{len(g)} rollout GIFs identical")
EOF

# ---- 2. drape collect --part over a job array, drape collect-merge ------------------------------
DOC=docs/dataset-format.md
read -r A B <<<"$(block_lines "$DOC" '^With a Slurm array of')"
read -r C D <<<"$(block_lines "$DOC" 'and a Kubernetes indexed Job')"
[[ -n "${A:-}" && -n "${C:-}" ]] || fail "$DOC: the Slurm collect recipe (the collect line and the merge line) was not found"
say "collect: mirroring $DOC lines $A-$B (the batch script's line) and $C-$D (the merge)"
LINE="$(sed -n "${A},${B}p" "$DOC")"
# shrunk: the rope (one dynamics only), 14 trajectories of 2 pulls in 4 shards, one worker
LINE="$(must_sub "$LINE" "--scene cloth --dynamics v4 --samples 200000" \
  "--scene rope --samples 40 --traj-len 2 --shard-size 4 --workers 1")"
grep -q -- '--part ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}' <<<"$LINE" \
  || fail "$DOC line $A: the collect line has no --part \${SLURM_ARRAY_TASK_ID}/\${SLURM_ARRAY_TASK_COUNT}"
# the doc gives the batch script's one line; the array header is the test's (2 tasks, one CPU each)
printf '#!/bin/bash\n#SBATCH --array=0-1 --cpus-per-task=1 --time=00:10:00\n%s\n' "$LINE" >"$WORK/jobs/collect.sh"
say "collect: submitting collect.sh (2 array tasks) and waiting for it"
submit collect.sh collect "sbatch --wait collect.sh"
MERGE="$(sed -n "${C},${D}p" "$DOC")"
# the doc lists the part folders one by one and says `parts/*` does the same in a shell
MERGE="$(must_sub "$MERGE" "parts/0 parts/1 parts/2 parts/3" "parts/*")"
say "collect: merging: $MERGE"
run_line "$MERGE" >"$WORK/logs/collect-merge.out" || fail "collect: the documented merge failed: $MERGE"
ONE="$(sed -E 's# --part [^ ]+##; s# --out [^ ]+# --out one/data#' <<<"$LINE")"
say "collect: the same dataset in one process: $ONE"
run_line "timeout $JOB_LIMIT_S $ONE" >"$WORK/logs/collect-one.out" 2>&1 \
  || { tail -n 20 "$WORK/logs/collect-one.out" >&2; fail "collect: the one-process collect failed"; }
MERGED="$(grep -o -- '--out [^ ]*' <<<"$MERGE" | awk '{print $2}')"
"$PY" - "$WORK/jobs/$MERGED" "$WORK/jobs/one/data" "$WORK/jobs/parts" <<'EOF'
import hashlib, json, pathlib, sys
merged, one, parts = (pathlib.Path(p) for p in sys.argv[1:])
def fail(msg):
    sys.exit(f"[slurm-test] FAILED: collect: {msg}")
def manifest(d):
    return json.loads((d / "manifest.json").read_text())
def sha(p):
    return hashlib.sha256(p.read_bytes()).hexdigest()
m, o = manifest(merged), manifest(one)
n = len(list(parts.iterdir()))
if n != 2:
    fail(f"{parts} holds {n} part folders, not one per array task")
for i in range(n):
    held = sorted(s["index"] for s in manifest(parts / str(i))["shards"])
    want = list(range(i, o["shards_total"], n))
    if held != want:
        fail(f"part {i} holds the shards {held}, not {want}")
if m["shards_total"] != len(m["shards"]) or o["shards_total"] != len(o["shards"]):
    fail("a dataset is unfinished")
by = lambda man: {s["index"]: s for s in man["shards"]}
ms, os_ = by(m), by(o)
if sorted(ms) != sorted(os_):
    fail(f"the merged dataset has shards {sorted(ms)}, the one-process one {sorted(os_)}")
files = 0
for i in sorted(ms):
    if ms[i] != os_[i]:
        fail(f"shard {i} differs from the one-process run's (seed, files or sha256 in the manifest)")
    for name, f in ms[i]["files"].items():
        got, want = sha(merged / f["file"]), sha(one / f["file"])
        if not got == want == f["sha256"]:
            fail(f"{f['file']}: sha256 {got[:12]} merged, {want[:12]} in one process, {f['sha256'][:12]} in the manifest")
        files += 1
if m != o:
    diff = sorted(k for k in set(m) | set(o) if m.get(k) != o.get(k))
    fail(f"the merged manifest differs from the one-process run's in {diff}")
print(f"[slurm-test] collect: {len(ms)} shards ({files} files) from {n} parts, every sha256 and the "
      f"whole manifest equal to the one-process collect's")
EOF

say "PASSED: both Slurm recipes ran on a real scheduler and matched one process"
