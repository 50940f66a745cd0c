#!/usr/bin/env bash
# The main job as a new user runs it: a fresh clone of COMMIT, no venv, an empty target folder,
# an empty cargo home (the crates are downloaded) and no pip cache, on the idle 2-core machine;
# `bash scripts/demo.sh` timed end to end, every output line stamped with the seconds since
# the start so the phases show (set-up, build, trials, leaderboard). Then its records are
# compared with the board of record's. Output: run.txt beside this file.
set -u
COMMIT=${1:?usage: measure.sh COMMIT}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
W=/var/tmp/main-job-cold
rm -rf "$W" && mkdir -p "$W"
git clone -q "$(git -C "$HERE" rev-parse --show-toplevel)" "$W/drape"
git -C "$W/drape" checkout -q "$COMMIT"
cd "$W/drape"
start=$(date +%s.%N)
stamp() { while IFS= read -r line; do printf '%7.1f s  %s\n' "$(echo "$(date +%s.%N) - $start" | bc)" "$line"; done; }
{
  echo "commit $COMMIT on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  env CARGO_HOME="$W/cargo-home" PIP_NO_CACHE_DIR=1 PATH="$HOME/.cargo/bin:$PATH" bash scripts/demo.sh 2>&1
  echo "exit status $?"
} | stamp > "$HERE/run.txt"
echo "main job $(echo "$(date +%s.%N) - $start" | bc) s in all" >> "$HERE/run.txt"
python3 - "$W/drape/out/quick-test/results.jsonl" "$W/drape/docs/records/board-quick/quick.jsonl.gz" >> "$HERE/run.txt" <<'PY'
import gzip, json, sys
def load(p):
    op = gzip.open if p.endswith('.gz') else open
    return {(r['task'], r['agent'], r['env_seed'], r['agent_seed']):
            (r['start_iou'], r['final_iou'], [(s['action'], s['iou']) for s in r['steps']])
            for r in map(json.loads, op(p, 'rt'))}
new, kept = load(sys.argv[1]), load(sys.argv[2])
same = sum(new.get(k) == v for k, v in kept.items())
print(f"records: {len(new)} new, {len(kept)} in the board of record, {same} equal in start, final IoU and every step's action and IoU")
PY
