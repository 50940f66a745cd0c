#!/usr/bin/env bash
# Sets up what is missing, then runs the main job: a quick leaderboard — random vs latent MPC
# (as the thesis, with small candidate pulls, and with its goal critic) vs the coarse-to-fine
# hybrid, with the shipped models, 20 trials each on FlattenRope and SmoothCloth from the test
# split's starts (enough that the best learned agent's gain over the start is told from 0) —
# and prints the ranked table and each agent against mpc:8 on the same starts. Results, rollout GIFs and the HTML page land in
# out/quick-test/ (open out/quick-test/leaderboard/index.html). Run it again to continue an interrupted
# run; DRAPE_TRIALS and DRAPE_WORKERS change the size.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh --bench-only
cargo run --release --quiet --no-default-features --bin drape -- bench --suite quick --split test --trials "${DRAPE_TRIALS:-20}" --workers "${DRAPE_WORKERS:-2}" --out out/quick-test
cargo run --release --quiet --no-default-features --bin drape -- leaderboard out/quick-test --against mpc:8 --out out/quick-test/leaderboard
