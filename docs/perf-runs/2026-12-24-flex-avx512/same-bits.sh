#!/usr/bin/env bash
# Does the FMA block on AVX-512 registers train to the same bits as on AVX2 ones? The 3,000-sample
# rope set of docs/experiments/2026-12-24-flex-backward.md, one 300-step run on this build, on
# this build with BURN_FLEX_AVX512=0, and twice on a baseline binary (f9ce232: the AVX2 block),
# then the sha256 of every file each run wrote but its logs, and where the model files differ. Output: same-bits.txt beside this file.
#
#   bash docs/perf-runs/2026-12-24-flex-avx512/same-bits.sh BASELINE_DRAPE_BINARY [WORK]
set -euo pipefail
BASE=${1:?usage: same-bits.sh BASELINE_DRAPE_BINARY [WORK] (a drape release binary of f9ce232)}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
WORK=${2:-out/train-ab}
NEW=./target/release/drape
[ -f "$WORK/data/manifest.json" ] || "$NEW" collect --scene rope --samples 3000 --workers 1 --seed 5 --out "$WORK/data"
train() {
  rm -rf "$WORK/bits-$1"
  "${@:2}" train --data "$WORK/data" --k 8 --channels 3 --preset cpu --steps 300 --decoder-steps 0 \
    --eval-every 100 --seed 1 --out "$WORK/bits-$1" > "$WORK/bits-$1.log" 2>&1
}
train avx512 "$NEW"
train avx2 env BURN_FLEX_AVX512=0 "$NEW"
train base "$BASE"
train base2 "$BASE"
{
  echo "same bits on both blocks: commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (uncommitted changes)') on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); baseline $BASE"
  echo "runs: drape train --data DATA --k 8 --channels 3 --preset cpu --steps 300 --decoder-steps 0 --eval-every 100 --seed 1 --out OUT"
  for side in avx512 avx2 base base2; do
    echo; echo "== $side"
    (cd "$WORK/bits-$side" && find . -type f ! -name '*.log' ! -name 'timing*' | sort | xargs sha256sum)
  done
  # burn writes a random id beside each parameter, so the model files differ even between two
  # runs of one binary: what counts is where the bytes differ (the ids sit in the header)
  echo; echo "== bytes of cfm.bpk that differ from the baseline's (count, last position; size $(stat -c %s "$WORK/bits-base/cfm.bpk"))"
  for side in avx512 avx2 base2; do
    echo "$side: $(cmp -l "$WORK/bits-base/cfm.bpk" "$WORK/bits-$side/cfm.bpk" | wc -l) bytes, the last at $(cmp -l "$WORK/bits-base/cfm.bpk" "$WORK/bits-$side/cfm.bpk" | awk '{print $1}' | sort -n | tail -1)"
  done
  echo "the header's last param_id ends at byte $(grep -abo param_id "$WORK/bits-base/cfm.bpk" | tail -1 | cut -d: -f1) + 17"
} > "$HERE/same-bits.txt"
cat "$HERE/same-bits.txt"
