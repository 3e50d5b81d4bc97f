#!/bin/bash
# Session 23 A/B, round 3: d521ccb's dem_bench (/tmp/db_base) against 401b55b's (/tmp/db_final), 5k only, alternated.
cd /work/main
H() { build/release/bin/core_handoff | tail -1; }
H
for r in 1 2 3; do for b in base final; do /tmp/db_$b --pack bench/data/pack5k.txt --models linear --threads 1,2 --reps 1 --sort morton --steps 10000 | grep ^RUN | sed -E 's/.* N=([0-9]+) model=([a-z_]+) threads=([0-9]+) .*wall_s=([0-9.]+) .*state=([0-9a-f]+)( phases_us=(.*))?/\1 \2 threads=\3 wall_s=\4 state=\5 phases_us=\7/' | sed "s/^/$b /"; done; done
H
for r in 1 2; do for b in base final; do /tmp/db_$b --pack bench/data/pack5k.txt --models linear_pbond --threads 1,2 --reps 1 --sort morton --steps 5000 | grep ^RUN | sed -E 's/.* N=([0-9]+) model=([a-z_]+) threads=([0-9]+) .*wall_s=([0-9.]+) .*state=([0-9a-f]+)( phases_us=(.*))?/\1 \2 threads=\3 wall_s=\4 state=\5 phases_us=\7/' | sed "s/^/$b /"; done; done
H
