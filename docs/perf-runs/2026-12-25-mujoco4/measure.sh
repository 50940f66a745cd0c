#!/usr/bin/env bash
# MuJoCo 3.17 (drape's, in .venv) against 4.2.0 (a separate venv, VENV4) on the same scenes and
# pulls (step_versions.py), alternating, ROUNDS rounds. Output: run.txt beside this file.
#
#   python3 -m venv /tmp/mj4 && /tmp/mj4/bin/pip install mujoco==4.2.0
#   bash docs/perf-runs/2026-12-25-mujoco4/measure.sh /tmp/mj4 [ROUNDS]
set -euo pipefail
VENV4=${1:?usage: measure.sh VENV_WITH_MUJOCO_4 [ROUNDS]}
ROUNDS=${2:-3}
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$HERE/../../.."
TMP=$(mktemp -d)
{
  echo "commit $(git rev-parse --short HEAD) on $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), one thread; python step_versions.py SCENE 20 SEED"
  for id in drape/SmoothCloth-v4 drape/SmoothCloth-v0 drape/FlattenRope-v0; do
    ./target/release/drape envs --mjcf "$id" > "$TMP/scene.xml"
    echo; echo "== $id"
    for round in $(seq 1 "$ROUNDS"); do
      for py in .venv/bin/python "$VENV4/bin/python"; do
        "$py" "$HERE/step_versions.py" "$TMP/scene.xml" 20 "$round"
      done
    done
  done
} > "$HERE/run.txt"
rm -rf "$TMP"
cat "$HERE/run.txt"
