#!/bin/bash
# Session 25 A/B: 1ff9214's dem_bench ("base": a parallel region per step) against the
# persistent region ("new": up to 64 steps a region, the step's end on the master while the
# other thread starts the next contact pass), alternated; core_handoff before and after each
# group. The state hashes must match between the two and across thread counts.
# Usage: ab.sh BASE_BIN NEW_BIN HANDOFF_BIN [ROUNDS]
cd "$(dirname "$0")/../../.."
BASE=$1 NEW=$2 HOFF=$3 R=${4:-3}
H() { "$HOFF" | tail -1; }
run() {  # label binary args...
  local label=$1 bin=$2; shift 2
  "$bin" "$@" | grep ^RUN | sed -E 's/.* N=([0-9]+) model=([a-z_]+) threads=([0-9]+) .*wall_s=([0-9.]+) .*state=([0-9a-f]+)( phases_us=(.*))?/\1 \2 threads=\3 wall_s=\4 state=\5 phases_us=\7/' | sed "s/^/$label /"
}
H
for r in $(seq $R); do for b in base new; do bin=$BASE; [ $b = new ] && bin=$NEW
  run $b $bin --pack bench/data/pack5k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 10000; done; done
H
for r in $(seq $R); do for b in base new; do bin=$BASE; [ $b = new ] && bin=$NEW
  run $b $bin --pack bench/data/pack20k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 2500; done; done
H
for r in $(seq 2); do for b in base new; do bin=$BASE; [ $b = new ] && bin=$NEW
  run $b $bin --pack bench/data/pack5k.txt --models linear_pbond --threads 1,2 --reps 1 --sort morton --steps 5000; done; done
H
