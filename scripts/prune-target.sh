#!/usr/bin/env bash
# Deletes test and example executables in a cargo target folder that a newer build of the same
# name has superseded, keeping the newest of each. A long-lived target folder (CI's cache, a
# developer's checkout) otherwise grows by a few GB per rebuild of the test binaries, until the
# linker dies with a bus error on a full disk. Libraries are left alone: an older rlib may still
# serve another feature set, and rebuilding one costs far more than it saves.
#
# usage: bash scripts/prune-target.sh [TARGET_DIR]   (default: $CARGO_TARGET_DIR or ./target)
set -euo pipefail
target="${1:-${CARGO_TARGET_DIR:-target}}"
freed=0
# the profiles' folders, and those of the builds kept beside the default one (libtorch/,
# mujoco4/: scripts/test.sh and scripts/build-mujoco4.sh)
for deps in "$target"/*/deps "$target"/*/examples "$target"/*/*/deps "$target"/*/*/examples; do
  [[ -d "$deps" ]] || continue
  # executables are the files with no extension; group by the name before the hash
  declare -A seen=()
  while IFS= read -r -d '' line; do
    file="${line#* }"
    name="$(basename "$file")"
    stem="${name%-*}"
    if [[ -n "${seen[$stem]:-}" ]]; then
      freed=$((freed + $(stat -c %s "$file")))
      rm -f "$file" "$file.d"
    else
      seen[$stem]=1
    fi
  done < <(find "$deps" -maxdepth 1 -type f -executable ! -name '*.*' -name '*-*' -printf '%T@ %p\0' \
    | sort -z -r -n)
  unset seen
done
echo "[prune-target] $target: removed superseded executables, $((freed / 1000000)) MB freed"
