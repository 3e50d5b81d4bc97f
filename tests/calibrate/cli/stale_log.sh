#!/bin/sh
# calibration_stale_log: a run directory's log.h5 is resumed only by the build and inputs that
# wrote it. The same command again reuses its evaluations; after the calibration config
# changes, or when the log names another build, the log is moved to log.old-K.h5 (kept, not
# overwritten) and the run starts afresh.
#   stale_log.sh CALIBRATE CONFIG WORK_DIR
set -eu
calibrate=$1 config=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
out="$work/run"
# The fake model without its delay: the test is about the log, not the kills.
sed 's/^fake_delay: .*/fake_delay: 0 ms/' "$config" > "$work/a.yaml"
run() { "$calibrate" --config "$work/a.yaml" --out "$out" --quiet --no-report > "$work/$1.txt" 2>&1; }
fail() { echo "FAILED: $*"; cat "$work/$2.txt"; exit 1; }

run first
grep -q "^resuming from" "$work/first.txt" && fail "the first run resumed" first
run same
grep -q "^resuming from $out/log.h5: [1-9][0-9]* finished evaluations reused" "$work/same.txt" ||
  fail "the same build and inputs did not resume" same

sed -i 's/^penalty: .*/penalty: 999/' "$work/a.yaml"
run edited
grep -q "not resuming from $out/log.h5: it was written from another calibration config or target" \
  "$work/edited.txt" || fail "a log from other inputs was not set aside" edited
grep -q "^resuming from $out/log.h5:" "$work/edited.txt" && fail "a log from other inputs was resumed" edited
[ -f "$out/log.old-1.h5" ] && [ -f "$out/log.h5" ] || fail "log.old-1.h5 or the new log.h5 missing" edited

# The log names another build (its version_line attribute rewritten with h5py, which the
# reports use too; scripts/setup_deps.sh installs it). Without h5py this part is skipped, and
# the test reports itself skipped (exit 77) after the parts above passed.
if ! /usr/bin/python3 -c "import h5py" 2> /dev/null; then
  echo "skipped: no h5py for /usr/bin/python3 (the other-build part); the rest passed"
  exit 77
fi
/usr/bin/python3 -c "
import h5py, sys
with h5py.File(sys.argv[1], 'r+') as f:
    f.attrs['version_line'] = 'demcal calibrate 0.0.0 (git 000000000000, Release)'
" "$out/log.h5"
run other_build
grep -q "not resuming from $out/log.h5: it was written by demcal calibrate 0.0.0 (git 000000000000, Release), not by this build" \
  "$work/other_build.txt" || fail "a log from another build was not set aside" other_build
[ -f "$out/log.old-1.h5" ] && [ -f "$out/log.old-2.h5" ] || fail "the set-aside logs were not both kept" other_build
echo "ok: resumed by the same build and inputs; set aside after an input change and for another build"
