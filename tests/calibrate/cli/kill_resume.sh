#!/bin/sh
# calibration_kill_resume: a calibration killed with SIGKILL at seeded random moments and
# restarted each time ends with every finished evaluation intact, none duplicated, no corrupt
# file, and the same result as an uninterrupted run (the reference, run first).
#   kill_resume.sh CALIBRATE LOG_CHECK CONFIG WORK_DIR SEED KILLS
set -eu
calibrate=$1 check=$2 config=$3 work=$4 seed=$5 kills=$6
rm -rf "$work"
mkdir -p "$work"
ref="$work/reference" run="$work/resumed"
# Lines of summary.yaml that depend on the process, not on the result.
strip() { grep -v -e '^new_evaluations:' -e '^wall_seconds:' "$1"; }

t0=$(date +%s.%N)
"$calibrate" --config "$config" --out "$ref" --quiet > "$work/reference.txt"
t1=$(date +%s.%N)
duration=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
echo "uninterrupted run: $duration s, $(grep -c . "$work/reference.txt") lines of output"

# Kill moments: seeded, each uniform in (0.3 s, 0.3 s + 1.5 d / KILLS) after its restart, d the
# uninterrupted run's duration. Each restart resumes from the log and is killed again, so the
# kills walk through the whole calibration (start, Ceres batches, uncertainty, seed spread);
# a restart that ends before its kill is reported and is the final run's predecessor.
moments=$(awk -v s="$seed" -v n="$kills" -v d="$duration" \
  'BEGIN { srand(s); for (i = 0; i < n; i++) printf "%.3f\n", 0.3 + 1.5 * d / n * rand() }')
k=0 landed=0 pid=""
# Each calibrate runs in a session of its own, out of reach of a ^C to this script: kill its
# group when the script ends or is stopped.
cleanup() { if [ -n "$pid" ]; then kill -KILL "-$pid" 2> /dev/null || true; fi; }
trap cleanup EXIT
trap 'cleanup; exit 1' INT TERM
for t in $moments; do
  k=$((k + 1))
  # In its own process group, killed whole as a terminal's ^C or a batch system would: the
  # report's python child dies with it, mid-figure at times, and leaves its temporary files
  # for the restart to remove. (Killing calibrate alone left that child writing the report
  # beside the restart's, into the same files.)
  # setsid execs without forking here (a background child of a shell without job control is
  # not a group leader), so $! is calibrate and its group; were it not, no kill would land.
  setsid "$calibrate" --config "$config" --out "$run" --quiet > "$work/kill_$k.txt" 2>&1 &
  pid=$!
  sleep "$t"
  if kill -KILL "-$pid" 2> /dev/null; then
    landed=$((landed + 1))
  else
    echo "kill $k at $t s: the run had already ended"
  fi
  wait "$pid" || true
  pid=""
  if [ -f "$run/log.h5" ]; then
    echo "kill $k at $t s: $("$check" "$ref/log.h5" "$run/log.h5" --partial)"
    "$check" "$ref/log.h5" "$run/log.h5" --partial > /dev/null
  else
    echo "kill $k at $t s: no log yet"
  fi
  for f in summary.yaml report.md; do
    # A file under its final name is whole: the writer renames only complete files.
    if [ -f "$run/$f" ] && ! tail -c 1 "$run/$f" | od -c | grep -q '\\n'; then
      echo "FAILED: $run/$f does not end with a newline (half-written?)"
      exit 1
    fi
  done
done

# A test whose kills all came too late (or could not be sent) would test nothing.
if [ "$landed" -eq 0 ]; then
  echo "FAILED: none of the $kills kills landed in a running calibration"
  exit 1
fi
echo "$landed of $kills kills landed in a running calibration"
"$calibrate" --config "$config" --out "$run" --quiet > "$work/final.txt"
grep -h "resuming from" "$work/final.txt" || true
echo "temporary files of killed runs removed by their restarts: $(cat "$work"/kill_*.txt \
  "$work/final.txt" | grep -c '(left by an interrupted run)' || true)"
"$check" "$ref/log.h5" "$run/log.h5"
if ! strip "$ref/summary.yaml" > "$work/ref_summary" || ! strip "$run/summary.yaml" > "$work/run_summary"; then
  echo "FAILED: summary.yaml missing"
  exit 1
fi
if ! cmp -s "$work/ref_summary" "$work/run_summary"; then
  echo "FAILED: the resumed run's summary differs from the uninterrupted run's"
  diff "$work/ref_summary" "$work/run_summary" || true
  exit 1
fi
leftover=$(find "$run" -name '*.tmp.*' | wc -l)
if [ "$leftover" -ne 0 ]; then
  echo "FAILED: $leftover temp files left in $run"
  exit 1
fi
echo "ok: $kills kills, the resumed run equals the uninterrupted one"
