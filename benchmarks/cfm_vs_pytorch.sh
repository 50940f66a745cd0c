#!/usr/bin/env bash
# Training samples/s, single-image encode latency and peak memory of the CFM encoder + forward
# model on burn's CPU backends (`drape perf model --device ...`), side by side with the PyTorch
# reference (benchmarks/cfm_pytorch.py): same architecture, batch and thread count, same
# machine, one process per backend, one after the other.
#
#   bash benchmarks/cfm_vs_pytorch.sh [--backends cpu,libtorch,ndarray] [--channels 4] \
#        [--batch 64] [--width 1.0] [--steps 5] [--profile] [--allocator keep|default] [--rounds 1] \
#        [--baseline BINARY]
#
# --backends: the `--device` names to measure (default: cpu, burn's flex). `libtorch` and
# `ndarray` are crate features; the script runs the set-up they need (`scripts/setup.sh --torch`,
# `--openblas`) and builds `drape` in release with them. The other options go to both sides.
#
# --rounds N: run every backend and PyTorch in turn, N rounds; each figure is then the median
# over the rounds and each ratio the median of the per-round ratios, so that a host whose speed
# drifts from minute to minute (a shared machine) moves both sides of a ratio alike.
#
# --baseline BINARY: also run another `drape` binary (an earlier build, on flex) in every round
# and print this build's speed over it, the same medians: how much a change to the backend moved
# training, measured side by side.
#
# --allocator: `keep` (default) is how `drape` runs: it tells glibc to keep freed memory for
# reuse (src/allocator.rs), and PyTorch gets the same setting through GLIBC_TUNABLES, so the
# ratios compare kernels, not allocators. `default` runs both sides on glibc's defaults, which
# fault in every large tensor afresh on every step (docs/performance.md).
#
# PyTorch is not a dependency of the project or its tests: the reference runs on the torch
# 2.9.0 wheel that `scripts/setup.sh --torch` installs into .venv (the libtorch of the
# `libtorch` backend, so that backend and the reference run the same kernels). The Linux wheel
# brings its CUDA libraries, several GB, and runs on the CPU where there is no GPU.
#
# A loaded machine slows PyTorch's multi-threaded kernels far more than burn's, so a loaded
# run overstates burn. The script measures how busy the CPUs are (2 s of /proc/stat) and the
# load average just before and just after the runs, prints both with the ratios, writes them
# to out/bench/load.json, and marks the run LOADED when other work kept more than 10 % of the
# CPUs busy before it started or load stayed high after it.
set -euo pipefail
cd "$(dirname "$0")/.."
backends=cpu
allocator=keep
rounds=1
baseline=""
pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --backends) backends="${2:?--backends needs a list such as cpu,libtorch,ndarray}"; shift 2 ;;
    --backends=*) backends="${1#--backends=}"; shift ;;
    --allocator) allocator="${2:?--allocator needs keep or default}"; shift 2 ;;
    --rounds) rounds="${2:?--rounds needs a count such as 5}"; shift 2 ;;
    --baseline) baseline="${2:?--baseline needs the path of a drape binary}"; shift 2 ;;
    *) pass+=("$1"); shift ;;
  esac
done
# The same values src/allocator.rs sets with mallopt; glibc.malloc.mmap_max=65536 is glibc's
# default, and naming it makes drape leave the allocator alone.
case "$rounds" in
  ''|*[!0-9]*|0) echo "--rounds must be a whole number of at least 1, not '$rounds'" >&2; exit 2 ;;
esac
if [ -n "$baseline" ] && ! "$baseline" --version >/dev/null 2>&1; then
  echo "--baseline '$baseline' is not a drape binary that runs here (try: a copy of target/release/drape from an earlier commit)" >&2; exit 2
fi
case "$allocator" in
  keep) burn_tunables=""; torch_tunables="glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=2147483647" ;;
  default) burn_tunables="glibc.malloc.mmap_max=65536"; torch_tunables="" ;;
  *) echo "unknown --allocator '$allocator'; allowed: keep (drape's setting on both sides), default (glibc's on both)" >&2; exit 2 ;;
esac
setup=(--torch)
features=()
IFS=, read -ra devices <<< "$backends"
for d in "${devices[@]}"; do
  case "$d" in
    cpu) ;;
    libtorch) features+=(libtorch) ;;
    ndarray) features+=(ndarray); setup+=(--openblas) ;;
    *) echo "unknown backend '$d'; allowed: cpu, libtorch, ndarray" >&2; exit 2 ;;
  esac
done
bash scripts/setup.sh "${setup[@]}" >/dev/null
threads=$(nproc)
mkdir -p out/bench
feature_list=$(IFS=,; echo "${features[*]:-}")
# the robot crate (OpenCV, ROS 2) plays no part here: build without it
cargo build --release --quiet --no-default-features ${feature_list:+--features "$feature_list"} --bin drape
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
rm -f out/bench/burn-*.json out/bench/pytorch*.json out/bench/baseline-*.json
for r in $(seq 1 "$rounds"); do
  [ "$rounds" -gt 1 ] && echo "[bench] round $r of $rounds"
  for d in "${devices[@]}"; do
    GLIBC_TUNABLES="$burn_tunables" ./target/release/drape perf model "${pass[@]}" --device "$d" --json "out/bench/burn-$d-$r.json"
  done
  if [ -n "$baseline" ]; then
    GLIBC_TUNABLES="$burn_tunables" "$baseline" perf model "${pass[@]}" --device cpu --json "out/bench/baseline-$r.json"
  fi
  GLIBC_TUNABLES="$torch_tunables" .venv/bin/python benchmarks/cfm_pytorch.py "${pass[@]}" --threads "$threads" | tee "out/bench/pytorch-$r.json"
done
# the first round also under the names scripts/perf.sh reads
for d in "${devices[@]}"; do cp "out/bench/burn-$d-1.json" "out/bench/burn-$d.json"; done
cp out/bench/pytorch-1.json out/bench/pytorch.json
after=$(machine_load after)
echo "[$before, $after]" > out/bench/load.json
.venv/bin/python - "$allocator" "$rounds" "$baseline" "${devices[@]}" <<'PY'
import json, os, statistics, sys
allocator, rounds, baseline = sys.argv[1], int(sys.argv[2]), sys.argv[3]
del sys.argv[3]
before, after = json.load(open("out/bench/load.json"))
# every round of every side; the first round's files also keep their per-layer profiles
runs = {d: [json.load(open(f"out/bench/burn-{d}-{i}.json")) for i in range(1, rounds + 1)] for d in sys.argv[3:]}
if baseline:
    runs["baseline"] = [json.load(open(f"out/bench/baseline-{i}.json")) for i in range(1, rounds + 1)]
    for r in runs["baseline"]:
        r["framework"] += " (baseline)"
runs["pytorch"] = [json.load(open(f"out/bench/pytorch-{i}.json")) for i in range(1, rounds + 1)]
torch_runs = runs["pytorch"]
med = statistics.median
b0 = runs[sys.argv[3]][0]
over = f"medians of {rounds} rounds, ratios the median of the per-round ratios; " if rounds > 1 else ""
print(f"\n(batch {b0['batch']}, {b0['channels']} channels, width {b0['width']}, {b0['threads']} threads, allocator {allocator}; {over}ratio > 1: burn faster)")
print(f"{'backend':24}{'train samples/s':>16}{'ratio':>7}{'encode ms':>11}{'ratio':>7}{'peak MB':>9}")
for side in runs.values():
    sps = med(r["samples_per_s"] for r in side)
    enc = med(r["encode_ms"] for r in side)
    train_ratio = med(r["samples_per_s"] / t["samples_per_s"] for r, t in zip(side, torch_runs))
    encode_ratio = med(t["encode_ms"] / r["encode_ms"] for r, t in zip(side, torch_runs))
    peak = max((r.get("peak_rss_mb") or float("nan")) for r in side)
    print(f"{side[0]['framework']:24}{sps:16.1f}{train_ratio:7.2f}{enc:11.2f}{encode_ratio:7.2f}{peak:9.0f}")
if baseline:
    new, old = runs[sys.argv[3]], runs["baseline"]
    train = med(a["samples_per_s"] / b["samples_per_s"] for a, b in zip(new, old))
    encode = med(b["encode_ms"] / a["encode_ms"] for a, b in zip(new, old))
    print(f"this build over the baseline ({baseline}): train {train:.2f}x, encode {encode:.2f}x")
profiled = [side[0] for side in runs.values() if (side[0].get("profile") or {}).get("layers")]
if profiled:
    print("\nper convolution at the step's shapes, ms (forward | forward + backward):")
    print(f"{'layer':8}" + "".join(f"{r['framework']:>26}" for r in profiled))
    for i, layer in enumerate(profiled[0]["profile"]["layers"]):
        cells = [r["profile"]["layers"][i] for r in profiled]
        print(f"{layer['layer']:8}" + "".join(
            f"{1e3 * c['forward_s']:>12.1f} | {1e3 * c['forward_backward_s']:>10.1f}" for c in cells))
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
