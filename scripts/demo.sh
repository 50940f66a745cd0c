#!/usr/bin/env bash
# Sets up what is missing, then runs the main job: lists the environments, plays a random
# episode of FlattenRope and of SmoothCloth (GIF, PNG strip, summary.json under out/demo/) and
# measures environment throughput.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cargo run --release --quiet -- envs
cargo run --release --quiet -- rollout --env drape/FlattenRope-v0 --agent random --seed 0 --out out/demo/rope
cargo run --release --quiet -- rollout --env drape/SmoothCloth-v0 --agent random --seed 0 --out out/demo/cloth
cargo run --release --quiet -- perf env --actions 20
echo "pictures: out/demo/rope/episode.gif, out/demo/cloth/episode.gif (and frames.png beside them)"
