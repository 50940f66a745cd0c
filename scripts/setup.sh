#!/usr/bin/env bash
# Sets up everything drape needs on a fresh Debian machine; safe to run again (idempotent).
#   - Debian packages: python3-venv (only if Python cannot make a venv); OpenCV and clang for
#     the real-robot crate's perception (libopencv-dev clang libclang-dev, only if missing);
#     chromium, in which the tests load the leaderboard page (only if missing)
#   - the project venv .venv with the MuJoCo 3.17.0 wheel (it carries libmujoco.so.3.17.0)
#   - .venv/mujoco-lib/libmujoco.so for linking (.cargo/config.toml points mujoco-rs there)
#   - a copy of that library in /usr/local/lib/drape-mujoco-3.17.0, told to the dynamic loader
#     (/etc/ld.so.conf.d/drape-mujoco-3.17.0.conf): one for every checkout of this version, so
#     deleting one clone never leaves another's binaries unable to load it, and plain
#     `cargo build/test/run` and the built binaries work with no exported variables.
#   - the Python side: gymnasium, maturin and pytest (pinned) in .venv, and the `drape` Python
#     package (python/) built with maturin and installed into .venv, rebuilt only when its
#     sources (or those of the crates it wraps) changed.
#
# The main job (scripts/demo.sh) needs less:
#   --bench-only  only what `drape bench` and `drape leaderboard` need: the venv with the MuJoCo
#               wheel and the loader registration; no OpenCV, clang, Chromium, rosbags or Python
#               package (the real-robot crate, the tests and the Python side need those;
#               `bash scripts/test.sh` runs the whole set-up itself)
#
# Optional CPU training backends (see docs/performance.md; measured side by side in
#   docs/experiments/2026-12-17-training-backends.md):
#   --torch     the `torch` 2.9.0 wheel (the libtorch that burn's `tch` backend links against,
#               about 6.7 GB with its CUDA libraries) into .venv and .venv/libtorch pointing
#               at it; then build with
#               `--features libtorch` and train with `--device libtorch`
#   --openblas  Debian's libopenblas-dev for `--features ndarray` (`--device ndarray`)
#
# Optional RL library (python/examples/sb3_ppo.py, python/tests/test_sb3.py):
#   --rl        stable-baselines3 2.9.2 with the torch wheel --torch installs (one torch for
#               both, about 6.7 GB with its CUDA libraries; training runs on the CPU)
#
# Optional fan-out engine for the Python harness (python/examples/ray_bench.py,
# python/tests/test_ray.py):
#   --ray       Ray 2.61.0 (its local cluster runs the shards of a Python agent's trials)
#
# Optional MuJoCo line:
#   --mujoco4   the library of the mujoco-core 4.2.0 wheel in .venv/mujoco4-lib (and a copy for
#               the dynamic loader, as for 3.17), which scripts/build-mujoco4.sh links a drape
#               binary against: it runs the -v5 previews (MuJoCo 4.2's dynamics), not v0-v4
#
# Optional test tools:
#   --slurm     Debian's slurmctld, slurmd, slurm-client and munge (only if missing), for
#               scripts/slurm/test.sh, which runs the Slurm recipes of docs/benchmark.md on a
#               one-node cluster on this machine (DRAPE_TEST_SLURM=1 bash scripts/test.sh)
set -euo pipefail
WITH_TORCH=0
WITH_OPENBLAS=0
WITH_SLURM=0
WITH_RL=0
WITH_RAY=0
WITH_MUJOCO4=0
BENCH_ONLY=0
for arg in "$@"; do
  case "$arg" in
    --torch) WITH_TORCH=1 ;;
    --openblas) WITH_OPENBLAS=1 ;;
    --slurm) WITH_SLURM=1 ;;
    --rl) WITH_RL=1 ;;
    --ray) WITH_RAY=1 ;;
    --mujoco4) WITH_MUJOCO4=1 ;;
    --bench-only) BENCH_ONLY=1 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "[setup] unknown option '$arg'; allowed: --bench-only, --torch, --openblas, --rl, --ray, --mujoco4, --slurm, --help" >&2; exit 2 ;;
  esac
done
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
MUJOCO_VERSION=3.17.0
MUJOCO4_VERSION=4.2.0
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

say() { printf '[setup] %s\n' "$*"; }

if ! command -v cargo >/dev/null 2>&1; then
  echo "[setup] cargo is missing: install the Rust toolchain (rustup) first, then run this again" >&2
  exit 1
fi
# OpenCV 4 (with the contrib aruco module) and libclang, which the opencv crate's bindings need
if [ "$BENCH_ONLY" = 1 ]; then
  : # the CLI without the real-robot crate links neither OpenCV nor libclang
elif ! pkg-config --exists opencv4 2>/dev/null || ! command -v clang >/dev/null 2>&1 \
  || ! ls /usr/lib/llvm-*/lib/libclang*.so* >/dev/null 2>&1; then
  say "installing OpenCV and clang (Debian: libopencv-dev clang libclang-dev)"
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends libopencv-dev clang libclang-dev pkg-config
fi
# Chromium: the tests open the leaderboard page in a real headless browser
if [ "$BENCH_ONLY" = 0 ] && ! command -v chromium >/dev/null 2>&1; then
  say "installing Chromium for the page tests (Debian: chromium)"
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends chromium
fi
# Slurm and munge: scripts/slurm/cluster.sh starts their daemons itself (no systemd needed)
if [ "$WITH_SLURM" = 1 ]; then
  for tool in slurmctld slurmd sbatch munged; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      say "installing Slurm and munge for the Slurm recipe tests (Debian: slurmctld slurmd slurm-client munge)"
      $SUDO apt-get update -q
      $SUDO apt-get install -y -q --no-install-recommends slurmctld slurmd slurm-client munge
      break
    fi
  done
fi
PYTHON="${PYTHON:-python3}"
if ! "$PYTHON" -m venv --help >/dev/null 2>&1 || ! "$PYTHON" -c "import ensurepip" >/dev/null 2>&1; then
  say "installing python3-venv (Debian)"
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q python3-venv python3-pip
fi
if [ ! -x .venv/bin/python ]; then
  say "creating the project venv .venv"
  "$PYTHON" -m venv .venv
fi
if ! .venv/bin/python -c "import mujoco, sys; sys.exit(mujoco.__version__ != '$MUJOCO_VERSION')" >/dev/null 2>&1; then
  say "installing mujoco==$MUJOCO_VERSION into .venv"
  .venv/bin/pip install -q --disable-pip-version-check "mujoco==$MUJOCO_VERSION"
fi
# rosbags: the bag tests cross-check drape's ROS 2 bags with an independent reader
ROSBAGS_VERSION=0.11.9
if [ "$BENCH_ONLY" = 0 ] && ! .venv/bin/python -c "import importlib.metadata as m, sys; sys.exit(m.version('rosbags') != '$ROSBAGS_VERSION')" >/dev/null 2>&1; then
  say "installing rosbags==$ROSBAGS_VERSION into .venv"
  .venv/bin/pip install -q --disable-pip-version-check "rosbags==$ROSBAGS_VERSION"
fi
SITE="$(.venv/bin/python -c 'import mujoco, os; print(os.path.dirname(mujoco.__file__))')"
LIB="$SITE/libmujoco.so.$MUJOCO_VERSION"
[ -f "$LIB" ] || { echo "[setup] $LIB not found in the mujoco wheel" >&2; exit 1; }
mkdir -p .venv/mujoco-lib
ln -sfn "$LIB" .venv/mujoco-lib/libmujoco.so
ln -sfn "$LIB" ".venv/mujoco-lib/libmujoco.so.$MUJOCO_VERSION"
# The loader finds libmujoco through one copy per MuJoCo version outside every checkout: the
# wheel's file is the same in every checkout of this version, and a loader entry that points
# into a checkout breaks the binaries of every other one once that checkout is deleted (the
# loader's cache hands out its first entry for a library name, even when that file is gone).
# Entries of earlier set-ups that point into checkouts, or at folders that are gone, are removed.
# The two lines' libraries have their own names (libmujoco.so.3.17.0, .4.2.0), so both can be
# registered at once.
register_with_loader() { # LIB VERSION
  local lib="$1" version="$2"
  local shared="/usr/local/lib/drape-mujoco-$version"
  if ! cmp -s "$lib" "$shared/libmujoco.so.$version"; then
    say "copying libmujoco $version to $shared for the dynamic loader"
    $SUDO mkdir -p "$shared"
    $SUDO cp "$lib" "$shared/libmujoco.so.$version.tmp"
    $SUDO mv -f "$shared/libmujoco.so.$version.tmp" "$shared/libmujoco.so.$version"
  fi
  local conf="/etc/ld.so.conf.d/drape-mujoco-$version.conf"
  if [ "$(cat "$conf" 2>/dev/null)" != "$shared" ]; then
    say "registering $shared with the dynamic loader ($conf)"
    echo "$shared" | $SUDO tee "$conf" >/dev/null
  fi
}
for old_conf in /etc/ld.so.conf.d/drape-mujoco*.conf; do
  [ -f "$old_conf" ] || continue
  case "$(head -n 1 "$old_conf")" in
    /usr/local/lib/drape-mujoco-*) [ -d "$(head -n 1 "$old_conf")" ] && continue ;;
  esac
  say "removing $old_conf (it points into a checkout or at a folder that is gone)"
  $SUDO rm -f "$old_conf"
done
register_with_loader "$LIB" "$MUJOCO_VERSION"
# MuJoCo 4.2 for scripts/build-mujoco4.sh: its library only (the mujoco-core wheel, unpacked
# by Python's zipfile), since one venv cannot hold two versions of the mujoco package
if [ "$WITH_MUJOCO4" = 1 ]; then
  LIB4_DIR=.venv/mujoco4-lib
  LIB4="$LIB4_DIR/libmujoco.so.$MUJOCO4_VERSION"
  if [ ! -f "$LIB4" ]; then
    say "fetching libmujoco $MUJOCO4_VERSION (the mujoco-core==$MUJOCO4_VERSION wheel) into $LIB4_DIR"
    WHEELS="$(mktemp -d)"
    .venv/bin/pip download -q --disable-pip-version-check --no-deps --only-binary=:all: \
      -d "$WHEELS" "mujoco-core==$MUJOCO4_VERSION"
    mkdir -p "$LIB4_DIR"
    .venv/bin/python - "$WHEELS" "$LIB4" "$MUJOCO4_VERSION" <<'PY'
import glob, os, sys, zipfile
wheels, target, version = sys.argv[1:]
(wheel,) = glob.glob(os.path.join(wheels, "mujoco_core-*.whl"))
with zipfile.ZipFile(wheel) as z:
    data = z.read(f"mujoco/libmujoco.so.{version}")
with open(target + ".tmp", "wb") as f:
    f.write(data)
os.chmod(target + ".tmp", 0o755)
os.replace(target + ".tmp", target)
PY
    rm -rf "$WHEELS"
  fi
  ln -sfn "libmujoco.so.$MUJOCO4_VERSION" "$LIB4_DIR/libmujoco.so"
  register_with_loader "$LIB4" "$MUJOCO4_VERSION"
fi
$SUDO ldconfig
if [ "$BENCH_ONLY" = 1 ]; then
  say "ready for the benchmark: MuJoCo $MUJOCO_VERSION at $LIB (run without --bench-only for the tests and the Python side)"
  exit 0
fi

PY_PINS=(gymnasium==1.4.0 maturin==1.16.0 pytest==9.2.0)
if ! .venv/bin/python -c 'import importlib.metadata as m, sys
sys.exit(any(m.version(n) != v for n, v in (p.split("==") for p in sys.argv[1:])))' "${PY_PINS[@]}" >/dev/null 2>&1; then
  say "installing ${PY_PINS[*]} into .venv"
  .venv/bin/pip install -q --disable-pip-version-check "${PY_PINS[@]}"
fi
# libtorch for burn's `tch` backend: the one inside the torch wheel of the version tch pins
# (.cargo/config.toml sets LIBTORCH to .venv/libtorch, so nothing is downloaded at build time)
TORCH_VERSION=2.9.0
SB3_VERSION=2.9.2
RAY_VERSION=2.61.0
if [ "$WITH_RAY" = 1 ] && ! .venv/bin/python -c "import importlib.metadata as m, sys
sys.exit(m.version('ray') != '$RAY_VERSION')" >/dev/null 2>&1; then
  say "installing ray==$RAY_VERSION into .venv"
  .venv/bin/pip install -q --disable-pip-version-check "ray==$RAY_VERSION"
fi
if [ "$WITH_RL" = 1 ] && ! .venv/bin/python -c "import importlib.metadata as m, sys
sys.exit(m.version('stable-baselines3') != '$SB3_VERSION' or m.version('torch').split('+')[0] != '$TORCH_VERSION')" >/dev/null 2>&1; then
  say "installing stable-baselines3==$SB3_VERSION and torch==$TORCH_VERSION into .venv (about 6.7 GB)"
  .venv/bin/pip install -q --disable-pip-version-check "stable-baselines3==$SB3_VERSION" "torch==$TORCH_VERSION"
fi
if [ "$WITH_TORCH" = 1 ]; then
  if ! .venv/bin/python -c "import torch, sys; sys.exit(torch.__version__.split('+')[0] != '$TORCH_VERSION')" >/dev/null 2>&1; then
    say "installing torch==$TORCH_VERSION into .venv (about 6.7 GB with its CUDA libraries)"
    .venv/bin/pip install -q --disable-pip-version-check "torch==$TORCH_VERSION"
  fi
  TORCH_DIR="$(.venv/bin/python -c 'import torch, os; print(os.path.dirname(torch.__file__))')"
  # linked binaries find it through their rpath (agents/build.rs), not the system loader:
  # torch's lib folder carries its own libgomp.so.1, which must not shadow the system's
  ln -sfn "$TORCH_DIR" .venv/libtorch
fi
if [ "$WITH_OPENBLAS" = 1 ] && ! ls /usr/lib/*/libopenblas.so >/dev/null 2>&1; then
  say "installing OpenBLAS for the ndarray backend (Debian: libopenblas-dev)"
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends libopenblas-dev
fi
# the drape Python package: rebuilt when the hash of everything it is built from changes
STAMP=.venv/drape-python.stamp
HASH="$(find Cargo.toml Cargo.lock python/Cargo.toml python/pyproject.toml python/build.rs \
  python/src python/drape envs/Cargo.toml envs/src oracle/Cargo.toml oracle/src vendor/mujoco-rs \
  -type f ! -name '*.pyc' ! -name '*.so' -print0 | sort -z | xargs -0 sha256sum | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$STAMP" 2>/dev/null)" != "$HASH" ] || ! (cd / && "$ROOT/.venv/bin/python" -c "import drape") >/dev/null 2>&1; then
  say "building the drape Python package (maturin, release) into .venv"
  rm -rf target/wheels/drape
  .venv/bin/maturin build --quiet --release -m python/Cargo.toml -i "$ROOT/.venv/bin/python" \
    -o target/wheels/drape
  .venv/bin/pip install -q --disable-pip-version-check --no-deps --force-reinstall target/wheels/drape/drape-*.whl
  echo "$HASH" > "$STAMP"
fi
say "ready: MuJoCo $MUJOCO_VERSION at $LIB; Python package drape in .venv"
