#!/usr/bin/env bash
# Training samples/s and single-image encode latency of the CFM encoder + forward model:
# burn (flex CPU backend, `drape perf model`) side by side with the PyTorch reference
# (benchmarks/cfm_pytorch.py), same architecture, batch and thread count, same machine.
#
#   bash benchmarks/cfm_vs_pytorch.sh [--channels 4] [--batch 64] [--width 1.0] [--steps 5]
#
# PyTorch is not a dependency of the project or its tests: the first run installs the `torch`
# package from PyPI into the project venv (.venv): the Linux wheel brings its CUDA libraries,
# several GB, and runs on the CPU where there is no GPU.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
if ! .venv/bin/python -c "import torch" 2>/dev/null; then
  echo "installing PyTorch into .venv (benchmark only)..."
  .venv/bin/pip install --quiet torch
fi
threads=$(nproc)
mkdir -p out/bench
cargo build --release --quiet
./target/release/drape perf model "$@" --json out/bench/burn.json
.venv/bin/python benchmarks/cfm_pytorch.py "$@" --threads "$threads" | tee out/bench/pytorch.json
.venv/bin/python - <<'PY'
import json
b = json.load(open("out/bench/burn.json")); t = json.load(open("out/bench/pytorch.json"))
print(f"{'':24}{'burn-flex':>12}{t['framework']:>18}{'ratio':>8}")
print(f"{'train samples/s':24}{b['samples_per_s']:12.1f}{t['samples_per_s']:18.1f}{b['samples_per_s']/t['samples_per_s']:8.2f}")
print(f"{'encode latency (ms)':24}{b['encode_ms']:12.2f}{t['encode_ms']:18.2f}{t['encode_ms']/b['encode_ms']:8.2f}")
print(f"(batch {b['batch']}, {b['channels']} channels, width {b['width']}, {b['threads']} threads; ratio > 1: burn faster)")
PY
