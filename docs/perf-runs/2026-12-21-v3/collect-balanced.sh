#!/bin/bash
# collection timing with shards that split evenly over the two workers (25 + 25), beside the default (32 + 18)
cd /work/main
for run in "v0 25" "v4 25" "v4 32"; do
  set -- $run
  d=out/collect-bal/$1-s$2; rm -rf $d
  s=$(date +%s.%N)
  target/debug/drape collect --scene cloth --dynamics $1 --samples 550 --workers 2 --shard-size $2 --out $d 2>&1 | grep -v progress | tail -2
  e=$(date +%s.%N)
  echo "$1 shard-size $2: $(echo "$e - $s" | bc) s"
done
echo done
