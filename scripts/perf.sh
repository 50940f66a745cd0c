#!/usr/bin/env bash
# The performance suite in one run, every comparison measured side by side on this machine:
#   env throughput vs raw MuJoCo stepping   (drape perf env)
#   candidate cloth dynamics vs -v0         (drape perf dynamics: each change alone)
#   the v1 cloth's fidelity, short          (drape perf stability, 400 pick-pulls; the gate
#                                            run is 10,000: see docs/performance.md)
#   vector-env scaling, 1 → N threads       (drape perf vector)
#   latent-MPC planning latency, k = 8…64   (drape perf planner)
#   training throughput vs PyTorch          (benchmarks/cfm_vs_pytorch.sh: burn's flex and
#                                            libtorch backends; only with --with-torch, which
#                                            installs torch 2.9.0 into .venv)
#   Python binding overhead                 (python/benchmarks/step_loop.py)
# JSON of each part and a Markdown summary land in out/perf/ (summary.md); copy the summary
# into docs/performance.md with the machine it came from.
#
#   bash scripts/perf.sh [--with-torch]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh >/dev/null
OUT=out/perf
mkdir -p "$OUT"
cargo build --release --quiet --bin drape
BIN="${CARGO_TARGET_DIR:-target}/release/drape"
"$BIN" perf env --actions 40 --json "$OUT/env.json"
"$BIN" perf dynamics --states 20 --fold-seeds 2 --json "$OUT/dynamics.json"
rm -f "$OUT/stability-v1-short.jsonl"
"$BIN" perf stability --env drape/SmoothCloth-v1 --actions 400 --out "$OUT/stability-v1-short.jsonl" | tee "$OUT/stability-v1-short.txt"
"$BIN" perf vector --json "$OUT/vector.json"
"$BIN" perf planner --json "$OUT/planner.json"
.venv/bin/python python/benchmarks/step_loop.py --json "$OUT/python.json"
if [ "${1:-}" = "--with-torch" ]; then
  # burn's flex and libtorch backends and PyTorch, one process each (that script builds its
  # own release binary with the libtorch feature and installs torch 2.9.0 into .venv)
  bash benchmarks/cfm_vs_pytorch.sh --backends cpu,libtorch --channels 3 --batch 32 --width 0.5
  cp out/bench/burn-cpu.json "$OUT/burn.json"
  cp out/bench/burn-libtorch.json "$OUT/burn-libtorch.json"
  cp out/bench/pytorch.json "$OUT/pytorch.json"
fi
.venv/bin/python - "$OUT" <<'PY'
import json, os, platform, sys
out = sys.argv[1]
load = lambda n: json.load(open(os.path.join(out, n))) if os.path.exists(os.path.join(out, n)) else None
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
lines = [f"Machine: {cpu}, {os.cpu_count()} cores; load average at the end {os.getloadavg()[0]:.1f}.", "",
         "| comparison | measured | ratio |", "|---|---|---|"]
for r in load("env.json") or []:
    lines.append(f"| {r['scene']}-{r.get('dynamics', 'v0')}: env pick-pull loop vs raw `mj_step` of the same steps | {r['pulls_per_s']:.1f} pulls/s, {r['env_physics_steps_per_s']:.0f} vs {r['mj_step_per_s_same_steps']:.0f} steps/s | overhead {r['env_overhead']:.3f}× |")
d = load("dynamics.json")
num = lambda x, f: "n/a (diverged)" if x is None else format(x, f)
for r in (d or {}).get("variants", [])[1:]:
    lines.append(f"| {d['scene']} dynamics `{r['variant']}` vs -v0, same states and pulls | {num(r['pulls_per_s'], '.2f')} pulls/s, mask IoU to -v0 {num(r['mean_mask_iou_to_v0'], '.3f')} | {num(r['speedup_vs_v0'], '.2f')}× |")
st = os.path.join(out, "stability-v1-short.jsonl")
if os.path.exists(st):
    eps = [json.loads(l) for l in open(st) if l.strip()]
    n = sum(e["actions"] for e in eps)
    lines.append(f"| v1 cloth, random pick-pulls: divergences, pulls after which a layer passed through another | {n} pulls: {sum(e['diverged'] for e in eps)} divergences, {sum(e['actions_with_layer_crossings'] for e in eps)} layer crossings | – |")
v = load("vector.json")
if v:
    lines.append(f"| vector env, {v['env']}: the same {v['threads']} trajectories one after another vs on {v['threads']} threads | {v['one_per_s']:.1f} vs {v['many_per_s']:.1f} pulls/s | scaling {v['scaling']:.2f}× (synchronous-step bound {v['sync_bound']:.2f}×) |")
p = load("planner.json")
if p:
    cells = ", ".join(f"k={r['k']}: {r['plan_ms']:.2f} ms" for r in p["rows"])
    lines.append(f"| latent MPC step, {p['candidates']} candidates (target ≤ 5 ms) | {cells} | encode {p['rows'][0]['encode_ms']:.1f} ms |")
for r in load("python.json") or []:
    lines.append(f"| Python vs Rust step loop, {r['env']} ({r['actions']}) | {r['python_cpu_ms_per_step']:.3f} vs {r['rust_cpu_ms_per_step']:.3f} ms/step CPU | {r['cpu_ratio']:.3f} |")
t = load("pytorch.json")
for b in [x for x in (load("burn.json"), load("burn-libtorch.json")) if x and t]:
    lines.append(f"| training, {b.get('framework', 'burn-flex')} vs PyTorch (batch {b['batch']}, width {b['width']}) | {b['samples_per_s']:.1f} vs {t['samples_per_s']:.1f} samples/s | {b['samples_per_s']/t['samples_per_s']:.2f} |")
open(os.path.join(out, "summary.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
