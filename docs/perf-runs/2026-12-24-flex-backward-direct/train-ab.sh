#!/usr/bin/env bash
# Does the direct backward train to the same held-out loss? The same 3,000-sample rope set and
# flags as docs/experiments/2026-12-24-flex-backward.md, seeds 1-3 on this build and on a
# baseline binary (b5e63c2: the GEMM backward); the held-out rows of metrics.csv at step 300.
# Output: train-ab.txt beside this file. The runs share the cores: their times mean nothing.
#
#   bash docs/perf-runs/2026-12-24-flex-backward-direct/train-ab.sh BASELINE_DRAPE_BINARY [WORK]
set -euo pipefail
BASE=${1:?usage: train-ab.sh BASELINE_DRAPE_BINARY [WORK] (a drape release binary of b5e63c2)}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
WORK=${2:-out/train-ab}
NEW=./target/release/drape
cargo build --release --quiet --no-default-features --bin drape
mkdir -p "$WORK"
[ -f "$WORK/data/manifest.json" ] || "$NEW" collect --scene rope --samples 3000 --workers 1 --seed 5 --out "$WORK/data"
for seed in 1 2 3; do
  for side in new base; do
    bin=$NEW; [ "$side" = base ] && bin=$BASE
    [ -f "$WORK/$side-$seed/metrics.csv" ] && grep -q '^300,test' "$WORK/$side-$seed/metrics.csv" && continue
    "$bin" train --data "$WORK/data" --k 8 --channels 3 --preset cpu --steps 300 --decoder-steps 0 \
      --eval-every 100 --seed "$seed" --out "$WORK/$side-$seed" > "$WORK/$side-$seed.log" 2>&1 &
  done
  wait
done
{
  echo "held-out check of the direct backward: commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (uncommitted changes)') against $BASE ($("$BASE" --version))"
  echo "set: drape collect --scene rope --samples 3000 --workers 1 --seed 5 --out DATA"
  echo "runs: drape train --data DATA --k 8 --channels 3 --preset cpu --steps 300 --decoder-steps 0 --eval-every 100 --seed S --out OUT"
  echo
  echo "build seed metrics.csv rows at step 300 ($(head -1 "$WORK/new-1/metrics.csv"))"
  for side in new base; do
    for seed in 1 2 3; do
      grep '^300,' "$WORK/$side-$seed/metrics.csv" | sed "s/^/$side $seed /"
    done
  done
} > "$HERE/train-ab.txt"
cat "$HERE/train-ab.txt"
