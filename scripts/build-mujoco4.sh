#!/usr/bin/env bash
# Builds the drape CLI against MuJoCo 4.2 and prints the binary's path.
#
# That binary runs the -v5 ids (the -v4 cloth's and the rope's settings on MuJoCo 4.2, a
# preview: `drape envs --all` lists them) and refuses v0-v4, whose dynamics are MuJoCo 3.17's;
# the default build does the opposite. It has its own target folder (target/mujoco4), so the
# default build's stays as it is; the first build is a cold one (about 12 min on two cores).
# The binary links /usr/local/lib/drape-mujoco-4.2.0/libmujoco.so.4.2.0 (set up here).
#   bash scripts/build-mujoco4.sh             # release build of the CLI
#   bash scripts/build-mujoco4.sh --test ARGS # instead: `cargo test ARGS` on MuJoCo 4.2
# e.g. `$(bash scripts/build-mujoco4.sh | tail -n 1) collect --scene cloth --dynamics v5 ...`
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/setup.sh --bench-only --mujoco4 >&2
# vendor/mujoco-rs picks the 4.2 bindings from the library this folder holds
export MUJOCO_DYNAMIC_LINK_DIR="$ROOT/.venv/mujoco4-lib"
# its own folder beside the default build's (CARGO_TARGET_DIR/mujoco4 when that is set)
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}/mujoco4"
if [ "${1:-}" = "--test" ]; then
  shift
  exec cargo test "$@"
fi
cargo build --release --no-default-features --bin drape >&2
echo "$CARGO_TARGET_DIR/release/drape"
