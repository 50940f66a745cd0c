#!/usr/bin/env bash
# The shipped collection recipe on the current -v4 cloth (the default build, MuJoCo 3.17)
# against the -v5 preview (the same settings on MuJoCo 4.2, scripts/build-mujoco4.sh's
# binary), the two in turn, ROUNDS rounds, each run into a fresh folder. Output: run.txt here.
#
#   cargo build --release --no-default-features --bin drape && bash scripts/build-mujoco4.sh
#   bash docs/perf-runs/2026-12-25-collect-v5/measure.sh [ROUNDS]
set -euo pipefail
ROUNDS=${1:-3}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
TMP=$(mktemp -d)
RECIPE=(--scene cloth --samples 550 --workers 2 --shard-size 25 --traj-len 10 --flat-starts 0.2
  --demo-starts 0.1 --small-pulls 0.3 --hard-negatives 3 --seed 12)
{
  echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- . ':!docs' || echo ' (dirty)') on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores"
  echo "drape collect ${RECIPE[*]} --dynamics V"
  for round in $(seq 1 "$ROUNDS"); do
    for run in "v4 target/release/drape" "v5 target/mujoco4/release/drape"; do
      set -- $run
      line=$("$2" collect "${RECIPE[@]}" --dynamics "$1" --out "$TMP/$1-$round" 2>/dev/null | tail -n 1)
      seconds=$(sed -E 's/.* in ([0-9.]+) s;.*/\1/' <<< "$line")
      echo "round $round $1: 550 samples in $seconds s = $(python3 -c "print(f'{550 / $seconds:.2f}')") samples/s"
    done
  done
} > "$HERE/run.txt"
rm -rf "$TMP"
cat "$HERE/run.txt"
