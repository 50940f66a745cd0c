#!/usr/bin/env bash
# Cold builds of the main job's CLI, one after the other on the idle 2-core AMD EPYC at commit
# a62a16a: release (what scripts/demo.sh builds) against the dev profile; then the main job's
# quick suite (test split, 20 trials, 2 workers) with the release binary. The dev binary's
# suite run was stopped: its build being the slower, it was moot. Outputs: *.txt beside this.
# The 200 release-binary records equal docs/records/board-quick's (start, final IoU, every action).
set -u
cd /work/main
R=/var/tmp/demo-ab; mkdir -p $R
rm -rf /var/tmp/cold-rel /var/tmp/cold-dev
{ /usr/bin/time -f "release build %e s" env CARGO_TARGET_DIR=/var/tmp/cold-rel cargo build --release --quiet --no-default-features --bin drape; } > $R/build-release.txt 2>&1
{ /usr/bin/time -f "dev build %e s" env CARGO_TARGET_DIR=/var/tmp/cold-dev cargo build --quiet --no-default-features --bin drape; } > $R/build-dev.txt 2>&1
rm -rf $R/q-dev $R/q-rel
{ /usr/bin/time -f "dev bench %e s" /var/tmp/cold-dev/debug/drape bench --suite quick --split test --trials 20 --workers 2 --out $R/q-dev; } > $R/bench-dev.txt 2>&1
{ /usr/bin/time -f "release bench %e s" /var/tmp/cold-rel/release/drape bench --suite quick --split test --trials 20 --workers 2 --out $R/q-rel; } > $R/bench-release.txt 2>&1
echo done > $R/done
