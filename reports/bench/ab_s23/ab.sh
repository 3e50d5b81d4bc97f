#!/bin/bash
# Session 23 A/B: d521ccb's dem_bench ("base": session 22's owned step) against a newer one
# ("new": round1.txt a9b84e0, split blocks formed in order, no stored wall hits, the
# phase-aware balance; round2.txt e57663c, + the halo in streaming stores),
# alternated; core_handoff before and after each group.
# Usage: ab.sh BASE_BIN NEW_BIN
cd "$(dirname "$0")/../../.."
BASE=$1 NEW=$2
H() { build/release/bin/core_handoff | tail -1; }
run() {  # label binary args...
  local label=$1 bin=$2; shift 2
  "$bin" "$@" | grep ^RUN | sed -E 's/.* N=([0-9]+) model=([a-z_]+) threads=([0-9]+) .*wall_s=([0-9.]+) .*state=([0-9a-f]+) phases_us=(.*)/\1 \2 threads=\3 wall_s=\4 state=\5 phases_us=\6/' | sed "s/^/$label /"
}
H
for r in 1 2 3; do for b in base new; do bin=$BASE; [ $b = new ] && bin=$NEW
  run $b $bin --pack bench/data/pack5k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 10000; done; done
H
for r in 1 2 3; do for b in base new; do bin=$BASE; [ $b = new ] && bin=$NEW
  run $b $bin --pack bench/data/pack20k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 2500; done; done
H
for r in 1 2; do for b in base new; do bin=$BASE; [ $b = new ] && bin=$NEW
  run $b $bin --pack bench/data/pack5k.txt --models linear_pbond --threads 1,2 --reps 1 --sort morton --steps 5000; done; done
H
