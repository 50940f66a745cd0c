#!/usr/bin/env bash
# Sets up what is missing, then runs every test: unit, integration, CLI end-to-end, doc tests,
# examples (compiled), short random-action stability runs, the Python adapter of drape-envs
# (feature `python`) and the Python package's pytest suite; the CUDA type-check and the Slurm
# recipes when asked.
#   DRAPE_ROPE_ACTIONS (default 2000) and DRAPE_CLOTH_ACTIONS (default 60) size the stability
#   runs (each cloth version gets DRAPE_CLOTH_ACTIONS; together about 2.5 minutes on two cores);
#   the long runs behind the numbers in docs/testing.md are `drape perf stability` and the
#   release command given there.
#   DRAPE_CHECK_CUDA=1 adds the type-check of the CUDA feature (8-11 minutes; CI leaves it out).
#   DRAPE_TEST_MUJOCO4=0 leaves out the MuJoCo 4.2 line (the -v5 previews, built against the
#   mujoco-core 4.2 wheel's library in target/mujoco4; about 5 minutes the first time).
#   DRAPE_TEST_SLURM=1 adds the Slurm recipes on a one-node Slurm cluster (scripts/slurm/test.sh,
#   under a minute; needs root) and runs setup.sh with --slurm, which installs Slurm and munge.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
step() { echo "[test] $(date -u +%H:%M:%S) after $((SECONDS / 60)) min: $*"; }
if [[ "${DRAPE_TEST_SLURM:-0}" == 1 ]]; then bash scripts/setup.sh --slurm; else bash scripts/setup.sh; fi
step "unit, integration and CLI tests"
cargo test --workspace --all-targets
step "doc tests"
cargo test --workspace --doc
step "long random runs"
# `--workspace` keeps the features of every dependency as in the builds above (with `-p` cargo
# resolves them for one crate alone and rebuilds the dependencies whose features differ)
DRAPE_ROPE_ACTIONS="${DRAPE_ROPE_ACTIONS:-2000}" DRAPE_CLOTH_ACTIONS="${DRAPE_CLOTH_ACTIONS:-60}" \
  cargo test --workspace --test stability -- --ignored
step "the Python adapter and the Python package"
cargo test --workspace --features drape-envs/python --test python_adapter
if ! .venv/bin/python -c "import stable_baselines3" >/dev/null 2>&1; then
  echo "[test] SKIPPED the Stable-Baselines3 tests (python/tests/test_sb3.py and SB3's env checker): no stable-baselines3 in .venv (run \`bash scripts/setup.sh --rl\` to include them)"
fi
if ! .venv/bin/python -c "import ray" >/dev/null 2>&1; then
  echo "[test] SKIPPED the Ray fan-out test (python/tests/test_ray.py): no ray in .venv (run \`bash scripts/setup.sh --ray\` to include it)"
fi
# -rs lists every skipped test with its reason
.venv/bin/python -m pytest -q -rs python/tests
# The MuJoCo 4.2 line in its own build: the -v5 ids conform (determinism, restore, spaces) and
# pass the cloth's fold and layer gates there, v0-v4 are refused with the build that runs them
if [[ "${DRAPE_TEST_MUJOCO4:-1}" == 1 ]]; then
  step "the MuJoCo 4.2 line (the -v5 previews), target/mujoco4"
  bash scripts/build-mujoco4.sh --test -p drape-envs --test conformance --test deformation
  bash scripts/build-mujoco4.sh --test -p drape-envs --test layer_crossings -- faster_cloth
  bash scripts/build-mujoco4.sh --test -p drape-envs --lib -- mujoco_line:: v5 \
    every_version_names every_task_has_a_mujoco
else
  echo "[test] SKIPPED the MuJoCo 4.2 line (DRAPE_TEST_MUJOCO4=0)"
fi
# burn's libtorch backend (and the libtorch half of vendor/drape.patch) against the f64
# reference, whenever `setup.sh --torch` has put the torch wheel into the venv
if [[ -e .venv/libtorch/lib ]]; then
  echo "[test] libtorch found (.venv/libtorch): running agents/tests/backends.rs with --features libtorch"
  CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}/libtorch" cargo test -p drape-agents --features libtorch --test backends
else
  echo "[test] SKIPPED the libtorch backend tests: no .venv/libtorch (run \`bash scripts/setup.sh --torch\` to include them)"
fi
# Type-check the CUDA backend of the models (no GPU or CUDA toolkit needed), when asked: it checks
# burn's CUDA and CubeCL crates and everything above mujoco-rs again, 8-11 minutes on two cores,
# more than CI's time allows. DOCS_RS=1 makes cubecl's build scripts skip their build-time LLVM
# download, which offline machines cannot reach; it also makes mujoco-rs's build script skip its
# link setup, hence its own target folder (`-p`, not `--workspace`: opencv's build script takes
# DOCS_RS to mean a documentation build).
if [[ "${DRAPE_CHECK_CUDA:-0}" == 1 ]]; then
  step "type-check of the CUDA feature"
  DOCS_RS=1 CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}/check-cuda" \
    cargo check -p drape-agents --features cuda
else
  echo "[test] SKIPPED the type-check of the CUDA feature (8-11 min; run with DRAPE_CHECK_CUDA=1 to include it)"
fi
# The Slurm recipes of docs/benchmark.md and docs/dataset-format.md on a real scheduler, when
# asked: it starts Slurm's daemons as root (loopback only) and needs Debian's Slurm packages.
if [[ "${DRAPE_TEST_SLURM:-0}" == 1 ]]; then
  step "Slurm recipes on a one-node Slurm cluster"
  bash scripts/slurm/test.sh
else
  echo "[test] Slurm recipes: SKIPPED (set DRAPE_TEST_SLURM=1 and run scripts/setup.sh --slurm)"
fi
step "done"
