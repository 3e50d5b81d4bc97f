#!/bin/sh
# One CTC test at 0.8 MPa to the final strain at each level, 2 threads: the default protocol and with loops.
# usage: sh reports/bench/levels_s27/ctc.sh   (from the repository root; OUT=DIR for the outputs)
# needs GNU time (Debian package `time`) for the elapsed time and peak RSS
mkdir -p "${OUT:-/tmp/ctc}"
for L in ci calib fast standard; do
  for C in "" "--cycles"; do
    tag=$L$(echo $C | tr -d -)
    rm -rf ${OUT:-/tmp/ctc}/ctc_$tag
    /usr/bin/time -f "$tag elapsed %e s, max RSS %M kB" build/release/bin/triaxial --scene configs/scenes/weng2013_groupB.yaml --fidelity $L --confining 0.8MPa $C --out ${OUT:-/tmp/ctc}/ctc_$tag --no-report > ${OUT:-/tmp/ctc}/ctc_$tag.log 2>&1 || echo "$tag failed"
    grep -E "specimen:|^ +0.800" ${OUT:-/tmp/ctc}/ctc_$tag.log; tail -1 ${OUT:-/tmp/ctc}/ctc_$tag.log
  done
done
