#!/usr/bin/env bash
# The default backend's training and encode speed after the forward's weight packing and the
# NCHW/NHWC copies were made cache-friendly (vendor/burn-flex/src/ops/conv_implicit_gemm.rs,
# transpose_tiles.rs), against a release binary of the commit before (BASELINE) and PyTorch
# 2.9.0, at the two sizes of docs/performance.md, ROUNDS rounds of the three in turn; then one
# profiled round. Output: run.txt beside this file.
#
#   bash docs/perf-runs/2026-12-25-flex-pack/measure.sh BASELINE_DRAPE_BINARY [ROUNDS]
set -euo pipefail
BASE=${1:?usage: measure.sh BASELINE_DRAPE_BINARY [ROUNDS]}
ROUNDS=${2:-5}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
{
  echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (uncommitted changes)') on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; baseline $BASE ($("$BASE" --version))"
  for profile in "" "--profile"; do
    for size in "--channels 3 --batch 32 --width 0.5 --steps 6" "--channels 4 --batch 64 --width 1.0 --steps 3"; do
      rounds="--rounds $ROUNDS"
      [ -z "$profile" ] || rounds=""
      echo; echo "== bash benchmarks/cfm_vs_pytorch.sh $size $rounds $profile --baseline BASELINE"
      # shellcheck disable=SC2086
      bash benchmarks/cfm_vs_pytorch.sh $size $rounds $profile --baseline "$BASE" 2>&1 | grep -v '^{' | grep -v '^\[bench\]'
    done
  done
} > "$HERE/run.txt"
