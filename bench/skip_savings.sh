#!/usr/bin/env bash
# The saving of each skip of issue 7, measured on one triaxial test (group B, 0.8 MPa, seed 1):
# whole process wall time of `triaxial` with everything on (unload-reload cycles, the run to
# the maximum axial strain, HDF5/CSV output) against the same run with one thing skipped.
# The specimen-reuse saving is the generation time a reused specimen avoids (printed by
# `triaxial`); the bond-free kernel's is the ratio of dem_bench's linear and linear_pbond
# figures on the 5k pack. Each variant runs REPS times, interleaved, and the median is kept
# (the machines are shared; compare ratios within one run).
#   bench/skip_savings.sh [LEVEL...]     (default: ci calib fast; needs build/release)
# Prints a Markdown table on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/release/bin

LEVELS=("$@")
[ $# -eq 0 ] && LEVELS=(ci calib fast)
REPS=${REPS:-3}
SCENE=configs/scenes/weng2013_groupB.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
# run NAME ARGS...: appends "NAME seconds generation_seconds steps" to $tmp/times
run() {
  local name=$1
  shift
  local t0 t1 out
  t0=$(now)
  out=$("$BIN/triaxial" --scene "$SCENE" --confining 0.8MPa --seed 1 --quiet --no-report "$@")
  t1=$(now)
  local gen steps
  gen=$(sed -n 's/^specimen: .* steps, \([0-9.]*\) s$/\1/p' <<< "$out")
  steps=$(awk '$1 == "0.800" {print $8}' <<< "$out")
  echo "$name $(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}') $gen $steps" >> "$tmp/times"
}

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

echo "| level | variant | wall s (median of $REPS) | steps | saving against everything on |"
echo "|---|---|---|---|---|"
for level in "${LEVELS[@]}"; do
  : > "$tmp/times"
  for rep in $(seq "$REPS"); do
    run all --fidelity "$level" --cycles --out "$tmp/out_all"
    run no_cycles --fidelity "$level" --out "$tmp/out_nc"
    run stop_after_peak --fidelity "$level" --cycles --stop-after-peak --out "$tmp/out_sp"
    run no_output --fidelity "$level" --cycles
    run all_skips --fidelity "$level" --stop-after-peak
  done
  base=$(awk '$1 == "all" {print $2}' "$tmp/times" | median)
  for v in all no_cycles stop_after_peak no_output all_skips; do
    t=$(awk -v v=$v '$1 == v {print $2}' "$tmp/times" | median)
    s=$(awk -v v=$v '$1 == v {print $4}' "$tmp/times" | median)
    printf "| %s | %s | %.2f | %s | %.0f %% |\n" "$level" "$v" "$t" "$s" \
      "$(awk -v t="$t" -v b="$base" 'BEGIN {print 100 * (1 - t / b)}')"
  done
  gen=$(awk '$1 == "all" {print $3}' "$tmp/times" | median)
  printf "| %s | specimen reuse | generation %.2f s of %.2f s | | %.0f %% per evaluation that reuses it |\n" \
    "$level" "$gen" "$base" "$(awk -v g="$gen" -v b="$base" 'BEGIN {print 100 * g / b}')"
done
if [ -x "$BIN/dem_bench" ]; then
  b=$("$BIN/dem_bench" --pack bench/data/pack5k.txt --models linear,linear_pbond --threads 1 \
    --reps "$REPS" --warmup 200 --steps 4000 2>/dev/null)
  echo
  echo "dem_bench, 5k pack, 1 thread (bond-free kernel against the bonded one):"
  echo '```'
  echo "$b" | tail -n 6
  echo '```'
fi
