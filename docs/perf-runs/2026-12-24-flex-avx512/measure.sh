#!/usr/bin/env bash
# The default backend's training and encode speed with the FMA block on AVX-512 registers
# (vendor/burn-flex/src/ops/fma_block.rs), against a release binary of f9ce232 (the same
# convolutions on AVX2 registers) and PyTorch 2.9.0, at the two sizes
# of docs/performance.md: the three in turn, round after round, medians (this host's speed
# drifts). Output: run.txt beside this file.
#
#   bash docs/perf-runs/2026-12-24-flex-avx512/measure.sh BASELINE_DRAPE_BINARY [ROUNDS]
set -euo pipefail
BASE=${1:?usage: measure.sh BASELINE_DRAPE_BINARY [ROUNDS] (a drape release binary of f9ce232)}
ROUNDS=${2:-3}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
{
  echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (uncommitted changes)') on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; baseline $BASE ($("$BASE" --version))"
  for size in "--channels 3 --batch 32 --width 0.5 --steps 6" "--channels 4 --batch 64 --width 1.0 --steps 3"; do
    echo; echo "== bash benchmarks/cfm_vs_pytorch.sh $size --rounds $ROUNDS --baseline BASELINE"
    # shellcheck disable=SC2086
    bash benchmarks/cfm_vs_pytorch.sh $size --rounds "$ROUNDS" --baseline "$BASE" 2>&1 | grep -v '^{' | grep -v '^\[bench\]'
  done
  for size in "--channels 3 --batch 32 --width 0.5 --steps 6" "--channels 4 --batch 64 --width 1.0 --steps 3"; do
    echo; echo "== bash benchmarks/cfm_vs_pytorch.sh $size --profile --baseline BASELINE"
    # shellcheck disable=SC2086
    bash benchmarks/cfm_vs_pytorch.sh $size --profile --baseline "$BASE" 2>&1 | grep -v '^{' | grep -v '^\[bench\]'
  done
} > "$HERE/run.txt"
