#!/usr/bin/env bash
# The report in a browser, end to end: a tiny triaxial (ci fidelity, two pressures, cycles,
# stopped after the peak) and a calibration on the analytic fake model, each with its report;
# each page opened in headless Chromium, then its DOM checked: every <img>/<a href> target
# exists and every image decodes (scripts/demcal_plots/check_page.py). Also: with python
# missing, triaxial still succeeds and says clearly why there is no report.
# usage: report_browser_test.sh BIN_DIR SOURCE_DIR WORK_DIR   (exit 77 = skipped)
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3
if ! command -v chromium >/dev/null; then
  echo "SKIP: chromium is not installed (scripts/setup_deps.sh installs it); the report pages" \
       "were not checked in a browser"
  exit 77
fi
if ! /usr/bin/python3 -c "import matplotlib, h5py, yaml" 2>/dev/null; then
  echo "SKIP: /usr/bin/python3 lacks matplotlib, h5py or yaml (scripts/setup_deps.sh installs them)"
  exit 77
fi
rm -rf "$WORK" && mkdir -p "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. No python: the run succeeds, warns, and writes no report.
DEMCAL_PYTHON=/nonexistent/python3 "$BIN/triaxial" --scene "$SRC/configs/scenes/weng2013_groupB.yaml" \
  --fidelity ci --set specimen.generation_friction=0.01 --confining 0.4MPa --confining 0.8MPa \
  --cycles --stop-after-peak --quiet --out "$WORK/tx" >"$WORK/tx.log" 2>&1 \
  || fail "triaxial failed without python (see $WORK/tx.log)"
grep -q "warning: no report: /nonexistent/python3 not found" "$WORK/tx.log" \
  || fail "no clear warning about the missing python in $WORK/tx.log"
[ ! -e "$WORK/tx/report/index.html" ] || fail "a report was written without python"

# 2. The report of that run dir (runs analyze on it first), and of a fake-model calibration,
#    which calibrate makes itself at its end.
"$BIN/report" "$WORK/tx" >"$WORK/report.log" 2>&1 || fail "report failed: $(cat "$WORK/report.log")"
[ -f "$WORK/tx/analysis/analysis.h5" ] || fail "report did not run analyze"
(cd "$SRC" && "$BIN/calibrate" --config configs/calibrations/ci.yaml --model fake --budget 12 \
  --quiet --out "$WORK/cal") >"$WORK/cal.log" 2>&1 || fail "calibrate failed: $(tail "$WORK/cal.log")"
grep -q "report: wrote" "$WORK/cal.log" || fail "calibrate wrote no report: $(tail "$WORK/cal.log")"

# 3. Each page in the browser.
for page in "$WORK/tx/report/index.html" "$WORK/cal/report/index.html"; do
  dom="${page%.html}.dom.html"
  shot="${page%.html}.screenshot.png"
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage \
    --user-data-dir="$WORK/chromium-profile" --dump-dom "file://$page" >"$dom" 2>"$WORK/chromium.log" \
    || fail "chromium could not load $page: $(tail -5 "$WORK/chromium.log")"
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage \
    --user-data-dir="$WORK/chromium-profile" --window-size=1200,2000 --screenshot="$shot" \
    "file://$page" >/dev/null 2>>"$WORK/chromium.log" || fail "chromium could not render $page"
  grep -q "<img" "$dom" || fail "the browser's DOM of $page holds no image"
  (cd "$SRC/scripts" && /usr/bin/python3 -m demcal_plots check-page "$page" --dom "$dom") \
    || fail "check of $page"
  /usr/bin/python3 -c "import matplotlib.image as m, sys; a = m.imread(sys.argv[1]); \
sys.exit(0 if a.shape[0] > 100 and a.std() > 0 else 1)" "$shot" || fail "blank screenshot of $page"
done
grep -q "Objective and parameters against evaluation" "$WORK/cal/report/index.html" \
  || fail "the calibration page lacks its history plot"
grep -q "shear_modulus.png" "$WORK/tx/report/index.html" \
  || fail "the triaxial page lacks G(p) (the run has cycles)"
echo "report_browser: both pages load in chromium; every image and link resolves and decodes"
