#!/usr/bin/env bash
# Sets up what is missing, then runs every test: unit, integration, CLI end-to-end, doc tests,
# examples (compiled), a type-check of the CUDA feature, the long random-action stability runs,
# the Python adapter of drape-envs (feature `python`) and the Python package's pytest suite.
#   DRAPE_ROPE_ACTIONS (default 10000) and DRAPE_CLOTH_ACTIONS (default 300) size the
#   stability runs (each cloth version gets DRAPE_CLOTH_ACTIONS); the cloth runs at about 2-5
#   actions/s on one core, so its default is short (`drape perf stability` is the long cloth run).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cargo test --workspace --all-targets
cargo test --workspace --doc
# Type-check the CUDA backend of the models (no GPU or CUDA toolkit needed). DOCS_RS=1 makes
# cubecl's build scripts skip their build-time LLVM download, which offline machines cannot
# reach; it also makes mujoco-rs's build script skip its link setup, so the check gets its own
# target folder (sharing one would rerun that build script and rebuild every crate above it on
# each switch between this line and the plain builds).
DOCS_RS=1 CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}/check-cuda" cargo check -p drape-agents --features cuda
DRAPE_ROPE_ACTIONS="${DRAPE_ROPE_ACTIONS:-10000}" DRAPE_CLOTH_ACTIONS="${DRAPE_CLOTH_ACTIONS:-300}" \
  cargo test -p drape-envs --test stability -- --ignored
cargo test -p drape-envs --features python --test python_adapter
.venv/bin/python -m pytest -q python/tests
# burn's libtorch backend (and the libtorch half of vendor/drape.patch) against the f64
# reference, whenever `setup.sh --torch` has put the torch wheel into the venv
if [[ -e .venv/libtorch/lib ]]; then
  echo "[test] libtorch found (.venv/libtorch): running agents/tests/backends.rs with --features libtorch"
  CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}/libtorch" cargo test -p drape-agents --features libtorch --test backends
else
  echo "[test] SKIPPED the libtorch backend tests: no .venv/libtorch (run \`bash scripts/setup.sh --torch\` to include them)"
fi
