#!/usr/bin/env bash
# Does the FMA block on AVX-512 registers train to the same bits as on AVX2 ones? The 3,000-sample
# rope set of docs/experiments/2026-12-24-flex-backward.md, one 300-step run on this build, on
# this build with BURN_FLEX_AVX512=0, and twice on a baseline binary (f9ce232: the AVX2 block),
# then the sha256 of every file each run wrote but its logs, and where the model files differ.
# Output: same-bits.txt beside this file. The steps that ran here are now
# benchmarks/train_same_bits.sh, which this calls (its side `new` was called `avx512` here).
#
#   bash docs/perf-runs/2026-12-24-flex-avx512/same-bits.sh BASELINE_DRAPE_BINARY [WORK]
set -euo pipefail
BASE=${1:?usage: same-bits.sh BASELINE_DRAPE_BINARY [WORK] (a drape release binary of f9ce232)}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec bash "$HERE/../../../benchmarks/train_same_bits.sh" "$BASE" "$HERE/same-bits.txt" "${2:-out/train-ab}"
