#!/usr/bin/env bash
# The CI's sanitizer job (issue 9): builds the unit tests with the `asan` preset (ASan + UBSan)
# and runs them once more: 174 tests. At -O1 -g1, from a clean clone, 2 cores: 327 s to build
# and 65 s to test in session 9; 471-723 s and 229-373 s in sessions 12-14, with the contact
# kernel out of line under ASan and the two longest tests left out. Session 15 (Ninja, and
# world.cpp without use-after-scope, so the kernel is inlined: core_dem/CMakeLists.txt):
# 403 s to build and 139 s to test in its clean-clone CI, with the two tests back (51 and
# 67 s) and the shorter triaxial tests (about 120 s of test time), below.
# Long DEM and calibration tests are left out (SLOW below): the sanitizers look for memory and
# undefined-behaviour errors, which the short tests reach in the same code. Any report fails
# the job (halt_on_error).
set -euo pipefail
cd "$(dirname "$0")/.."
TARGETS=(test_io test_core_dem test_analysis test_scene_validation test_triaxial test_calibrate test_fidelity
         triaxial dem analyze calibrate calibration_log_check)
# Left out: the longer whole triaxial tests and calibrations on the DEM, programs not
# built here (sensitivity, dem_bench, the python report tests) and the placeholders of test
# binaries not built here (*_NOT_BUILT). What runs covers the engine's contact, bond, neighbour
# and assembly tests, the io layer, the analysis, every config parser, the objective, log and
# optimizers on the fake model, and the bad-input and kill-and-resume CLI tests.
SLOW='calibration_ci|calibration_twin|analyze_cli|sensitivity_cli|demcal_plots|report_browser|'
SLOW+='bench_smoke|NOT_BUILT|'
# The whole-triaxial tests over 25 s each here (session 15, inlined kernel: the snapshot
# tests 79 and 51 s, the 1-2-3-thread servo test 85 s, the 0.2 MPa hold 52 s, the specimen
# file round trip 49 s, stop-after-peak 35 s, the two golden tests 30 and 29 s, the 1.6 MPa
# hold 26 s; all 21 passed here, 548 s of test time). The shorter ones run: the servo's
# consolidation, failure and overlap-guard tests and the specimen tests (10-19 s each).
SLOW+='TriaxialGolden|TriaxialSnapshots|TriaxialServo.BitwiseTheSame|TriaxialServo.HoldsSigma3|'
SLOW+='TriaxialSpecimen.FileRoundTrip|TriaxialProtocol.StopAfterPeak'
# Back in since session 15: the thread-count determinism test of the engine
# (Assembly.BitwiseIdenticalAtOneAndTwoThreads; 528-553 s here in sessions 11-12 with the
# kernel out of line, 51 s inlined) and the energy-conservation test
# (Assembly.FrictionlessUndampedConservesEnergy, 120,000 steps of 300 balls; 323.6 s in
# session 13, 67 s inlined).
start=$(date +%s)
cmake --preset asan -DDEMCAL_BUILD_BENCH=OFF > /dev/null
cmake --build --preset asan --target "${TARGETS[@]}"
built=$(date +%s)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export OMP_NUM_THREADS=2
ctest --preset asan -j 2 -L unit -E "$SLOW"
end=$(date +%s)
echo "ci_sanitizers: build $((built - start)) s, tests $((end - built)) s"
