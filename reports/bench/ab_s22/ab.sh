#!/bin/bash
# Final A/B: old (1cbbd2a) vs new dem_bench, alternated.
cd /work/main
cp build/release/bin/dem_bench /tmp/db_final
H() { build/release/bin/core_handoff | tail -1; }
H
for r in 1 2 3; do for b in main final; do /tmp/db_$b --pack bench/data/pack5k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 10000 | grep ^RUN | awk -v b=$b '{print "5k", b, $5, $8, $NF}'; done; done
H
for r in 1 2 3; do for b in main final; do /tmp/db_$b --pack bench/data/pack20k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 2500 | grep ^RUN | awk -v b=$b '{print "20k", b, $5, $8, $NF}'; done; done
H
for r in 1 2; do for b in main final; do /tmp/db_$b --pack bench/data/pack5k.txt --models linear_pbond --threads 1,2 --reps 1 --sort morton --steps 5000 | grep ^RUN | awk -v b=$b '{print "5k-pbond", b, $5, $8, $NF}'; done; done
H
