#!/usr/bin/env bash
# Sets up what is missing, then runs the main job: a quick leaderboard — random vs latent MPC
# (as the thesis, and with small candidate pulls) vs the coarse-to-fine hybrid, with the
# shipped models, 3 trials each on FlattenRope and SmoothCloth — and prints the ranked table
# and each agent against mpc:8 on the same starts. Results, rollout GIFs and the HTML page land in
# out/quick/ (open out/quick/leaderboard/index.html). Run it again to continue an interrupted
# run; DRAPE_TRIALS and DRAPE_WORKERS change the size.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cargo run --release --quiet --bin drape -- bench --suite quick --trials "${DRAPE_TRIALS:-3}" --workers "${DRAPE_WORKERS:-2}" --out out/quick
cargo run --release --quiet --bin drape -- leaderboard out/quick --against mpc:8 --out out/quick/leaderboard
