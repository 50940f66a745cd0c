#!/usr/bin/env bash
# Does a change to the default backend train to the same bits? One 300-step run of `drape
# train` (the 3,000-sample rope set it collects first) on this build, on this build with
# BURN_FLEX_AVX512=0 (the AVX2 kernels), and twice on BASELINE (an earlier release build), then
# the sha256 of every file each run wrote but its logs, and where the model files differ (burn
# writes a random id beside each parameter, so two runs of one binary differ in the header).
#
#   bash benchmarks/train_same_bits.sh BASELINE_DRAPE_BINARY OUT_FILE [WORK]
set -euo pipefail
BASE=${1:?usage: train_same_bits.sh BASELINE_DRAPE_BINARY OUT_FILE [WORK]}
OUT=${2:?usage: train_same_bits.sh BASELINE_DRAPE_BINARY OUT_FILE [WORK]}
cd "$(dirname "${BASH_SOURCE[0]}")/.."
WORK=${3:-out/train-ab}
NEW=./target/release/drape
[ -x "$NEW" ] || { echo "build the release binary first: cargo build --release --no-default-features --bin drape" >&2; exit 2; }
[ -f "$WORK/data/manifest.json" ] || "$NEW" collect --scene rope --samples 3000 --workers 1 --seed 5 --out "$WORK/data"
train() {
  rm -rf "$WORK/bits-$1"
  "${@:2}" train --data "$WORK/data" --k 8 --channels 3 --preset cpu --steps 300 --decoder-steps 0 \
    --eval-every 100 --seed 1 --out "$WORK/bits-$1" > "$WORK/bits-$1.log" 2>&1
}
train new "$NEW"
train avx2 env BURN_FLEX_AVX512=0 "$NEW"
train base "$BASE"
train base2 "$BASE"
{
  echo "same bits: commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (uncommitted changes)') on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); baseline $BASE"
  echo "runs: drape train --data DATA --k 8 --channels 3 --preset cpu --steps 300 --decoder-steps 0 --eval-every 100 --seed 1 --out OUT"
  for side in new avx2 base base2; do
    echo; echo "== $side"
    (cd "$WORK/bits-$side" && find . -type f ! -name '*.log' ! -name 'timing*' | sort | xargs sha256sum)
  done
  echo; echo "== bytes of cfm.bpk that differ from the baseline's (count, last position; size $(stat -c %s "$WORK/bits-base/cfm.bpk"))"
  for side in new avx2 base2; do
    echo "$side: $(cmp -l "$WORK/bits-base/cfm.bpk" "$WORK/bits-$side/cfm.bpk" | wc -l) bytes, the last at $(cmp -l "$WORK/bits-base/cfm.bpk" "$WORK/bits-$side/cfm.bpk" | awk '{print $1}' | sort -n | tail -1)"
  done
  echo "the header's last param_id ends at byte $(grep -abo param_id "$WORK/bits-base/cfm.bpk" | tail -1 | cut -d: -f1) + 17"
} > "$OUT"
cat "$OUT"
