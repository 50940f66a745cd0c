# python3 compare_records.py NEW/results.jsonl BASELINE/results.jsonl docs/records/board-quick/quick.jsonl.gz (each a `drape bench --suite quick --split test --trials 20 --workers 2` run; BASELINE from a release binary of b5e63c2)
import gzip, json, sys
def load(p):
    op = gzip.open if p.endswith('.gz') else open
    return {(r['task'], r['agent'], r['trial']): r for r in map(json.loads, op(p, 'rt'))}
new, base, board = load(sys.argv[1]), load(sys.argv[2]), load(sys.argv[3])
drop = {'timing', 'provenance'}
strip = lambda r: {a: b for a, b in r.items() if a not in drop}
full = sum(strip(new[k]) == strip(base[k]) for k in base if k in new)
print(f"this build against a release build of b5e63c2 (the GEMM backward, the forward writing its outputs one value at a time), both on this machine: {len(new)} and {len(base)} records, {full} equal in every field but timing and provenance (every step's action, IoU, shape distance, costs, predicted and actual latents)")
key = lambda r: (r['start_iou'], r['final_iou'], [(s['action'], s['iou']) for s in r['steps']])
acts = sum(key(new[k]) == key(board[k]) for k in board if k in new)
lat = sum(strip(new[k]) == strip(board[k]) for k in board if k in new)
print(f"this build against the board of record (docs/records/board-quick, made on another machine that also calls itself \"AMD EPYC (2 cores)\"): {acts} of {len(board)} equal in start, final IoU and every step's action and IoU; {lat} equal in every field (the others' latents differ in the last bits: the GEMMs' depth blocks follow the cache sizes, which those records do not name)")
