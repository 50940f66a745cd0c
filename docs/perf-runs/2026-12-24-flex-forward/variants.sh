#!/usr/bin/env bash
# (kept as the record of how variants.txt was made: the environment hooks are not in the tree)
# A/B of the implicit-GEMM forward's two settings, in turn, round after round
#   bash docs/perf-runs/2026-12-24-flex-forward/variants.sh BASELINE_DRAPE_BINARY
BASE=${1:?usage: variants.sh BASELINE_DRAPE_BINARY (a drape release binary of 3640d23)}
cd "$(dirname "${BASH_SOURCE[0]}")/../../.."
T=$(mktemp -d)
variants=("64 128" "100000 128" "100000 100000" "64 100000")
for size in "--channels 3 --batch 32 --width 0.5 --steps 6" "--channels 4 --batch 64 --width 1.0 --steps 3"; do
  name=$(echo $size | cut -d' ' -f2)
  for r in 1 2 3 4 5; do
    for v in "${variants[@]}"; do
      set -- $v
      DRAPE_MAXC=$1 DRAPE_PASS=$2 ./target/release/drape perf model $size --json $T/c$name-m$1-p$2-$r.json > /dev/null 2>&1
    done
    "$BASE" perf model $size --json $T/c$name-base-$r.json > /dev/null 2>&1
  done
done
python3 - "$T" <<'PY'
import json, statistics as st, sys
T=sys.argv[1]
for c in ('3','4'):
    base=[json.load(open(f'{T}/c{c}-base-{r}.json')) for r in range(1,6)]
    print(f'channels {c}: baseline {st.median(b["samples_per_s"] for b in base):.1f} samples/s, encode {st.median(b["encode_ms"] for b in base):.2f} ms')
    for v in ("m64-p128","m100000-p128","m100000-p100000","m64-p100000"):
        runs=[json.load(open(f'{T}/c{c}-{v}-{r}.json')) for r in range(1,6)]
        tr=st.median(a["samples_per_s"]/b["samples_per_s"] for a,b in zip(runs,base))
        en=st.median(b["encode_ms"]/a["encode_ms"] for a,b in zip(runs,base))
        print(f'  {v:18} {st.median(a["samples_per_s"] for a in runs):7.1f} samples/s  train x{tr:.2f}  encode {st.median(a["encode_ms"] for a in runs):6.2f} ms x{en:.2f}')
PY
