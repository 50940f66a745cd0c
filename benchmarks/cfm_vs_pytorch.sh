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
#
# A loaded machine slows PyTorch's multi-threaded kernels far more than burn's, so a loaded
# run overstates burn. The script measures how busy the CPUs are (2 s of /proc/stat) and the
# load average just before and just after the runs, prints both with the ratios, writes them
# to out/bench/load.json, and marks the run LOADED when other work kept more than 10 % of the
# CPUs busy before it started or load stayed high after it.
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
# How busy the CPUs are over 2 s (from /proc/stat), and the load averages.
machine_load() {
  .venv/bin/python - "$1" <<'PY'
import json, os, sys, time
def ticks():
    f = [int(x) for x in open("/proc/stat").readline().split()[1:]]
    return f[3] + f[4], sum(f)
i0, t0 = ticks(); time.sleep(2); i1, t1 = ticks()
busy = 1 - (i1 - i0) / max(t1 - t0, 1)
print(json.dumps({"when": sys.argv[1], "busy_cpu_fraction": round(busy, 3), "loadavg": os.getloadavg()}))
PY
}
before=$(machine_load before)
./target/release/drape perf model "$@" --json out/bench/burn.json
.venv/bin/python benchmarks/cfm_pytorch.py "$@" --threads "$threads" | tee out/bench/pytorch.json
after=$(machine_load after)
echo "[$before, $after]" > out/bench/load.json
.venv/bin/python - <<'PY'
import json, os
b = json.load(open("out/bench/burn.json")); t = json.load(open("out/bench/pytorch.json"))
before, after = json.load(open("out/bench/load.json"))
print(f"{'':24}{'burn-flex':>12}{t['framework']:>18}{'ratio':>8}")
print(f"{'train samples/s':24}{b['samples_per_s']:12.1f}{t['samples_per_s']:18.1f}{b['samples_per_s']/t['samples_per_s']:8.2f}")
print(f"{'encode latency (ms)':24}{b['encode_ms']:12.2f}{t['encode_ms']:18.2f}{t['encode_ms']/b['encode_ms']:8.2f}")
print(f"(batch {b['batch']}, {b['channels']} channels, width {b['width']}, {b['threads']} threads; ratio > 1: burn faster)")
cores = os.cpu_count() or 1
for m in (before, after):
    print(f"machine {m['when']}: {100 * m['busy_cpu_fraction']:.0f} % of the CPUs busy, load average {m['loadavg'][0]:.2f} {m['loadavg'][1]:.2f} {m['loadavg'][2]:.2f} on {cores} cores")
# before: nothing else may run; after: the 1-minute average still holds our own run, so only
# a load above the core count says that something else kept running
loaded = before["busy_cpu_fraction"] > 0.10 or after["loadavg"][0] > cores + 0.5
if loaded:
    print("LOADED: other work shared the CPUs, which slows PyTorch far more than burn; these ratios do not count. Rerun on an idle machine.")
else:
    print("idle machine: the ratios count")
PY
