#!/usr/bin/env bash
# burn-flex with its convolution backward of GEMMs (vendor/burn-flex) against the unpatched
# flex of an earlier release binary and against PyTorch 2.9.0 (benchmarks/cfm_pytorch.py), at
# the two sizes of docs/performance.md. This machine's speed drifts by up to 1.7× from minute to
# minute (a shared host), so the three run in turn, round after round, and the table gives each
# one's median and the median of the per-round ratios. Then `bash benchmarks/cfm_vs_pytorch.sh`
# once per size with --profile, for the per-layer times. Output: run.txt beside this file.
#
#   bash docs/perf-runs/2026-12-24-flex-backward/measure.sh BASELINE_DRAPE_BINARY [ROUNDS]
set -u
BASE=${1:?usage: measure.sh BASELINE_DRAPE_BINARY [ROUNDS] (a drape release binary built without the patch)}
ROUNDS=${2:-5}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
cargo build --release --quiet --no-default-features --bin drape
T=$(mktemp -d)
sizes=("--channels 3 --batch 32 --width 0.5 --steps 6" "--channels 4 --batch 64 --width 1.0 --steps 3")
names=(cpu full)
tunables="glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=2147483647"
{
  echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (uncommitted changes)') on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg); baseline $BASE"
  for i in 0 1; do
    size=${sizes[$i]}
    for r in $(seq 1 "$ROUNDS"); do
      # shellcheck disable=SC2086
      ./target/release/drape perf model $size --json "$T/${names[$i]}-new-$r.json" >/dev/null 2>&1
      # shellcheck disable=SC2086
      "$BASE" perf model $size --json "$T/${names[$i]}-base-$r.json" >/dev/null 2>&1
      # shellcheck disable=SC2086
      GLIBC_TUNABLES="$tunables" .venv/bin/python benchmarks/cfm_pytorch.py $size --threads "$(nproc)" > "$T/${names[$i]}-torch-$r.json"
      echo "size ${names[$i]} ($size), round $r done, load $(cut -d' ' -f1 /proc/loadavg)"
    done
  done
  .venv/bin/python - "$T" "$ROUNDS" <<'PY'
import json, statistics as st, sys
t, rounds = sys.argv[1], int(sys.argv[2])
print("\ntrain samples/s (encode ms), median over rounds; ratios: median of the per-round ratios")
print(f"{'size':6}{'patched flex':>16}{'unpatched flex':>18}{'PyTorch':>16}{'patched/unpatched':>19}{'patched/PyTorch':>17}{'encode vs PyTorch':>19}")
for size in ("cpu", "full"):
    r = {w: [json.load(open(f"{t}/{size}-{w}-{i}.json")) for i in range(1, rounds + 1)] for w in ("new", "base", "torch")}
    med = lambda w, k: st.median(x[k] for x in r[w])
    ratio = lambda a, b, k: st.median(x[k] / y[k] for x, y in zip(r[a], r[b]))
    print(f"{size:6}{med('new','samples_per_s'):9.1f} ({med('new','encode_ms'):5.2f}){med('base','samples_per_s'):11.1f} ({med('base','encode_ms'):5.2f}){med('torch','samples_per_s'):9.1f} ({med('torch','encode_ms'):5.2f})"
          f"{ratio('new','base','samples_per_s'):19.2f}{ratio('new','torch','samples_per_s'):17.2f}{ratio('torch','new','encode_ms'):19.2f}")
    for i in range(rounds):
        n, b, p = r["new"][i]["samples_per_s"], r["base"][i]["samples_per_s"], r["torch"][i]["samples_per_s"]
        print(f"   round {i + 1}: {n:.1f} {b:.1f} {p:.1f} samples/s")
PY
  for size in "${sizes[@]}"; do
    echo; echo "== bash benchmarks/cfm_vs_pytorch.sh $size --profile"
    # shellcheck disable=SC2086
    bash benchmarks/cfm_vs_pytorch.sh $size --profile 2>&1 | grep -v '^{' | grep -v '^[^a-z(=]'
  done
  echo; echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$HERE/run.txt"
rm -rf "$T"
