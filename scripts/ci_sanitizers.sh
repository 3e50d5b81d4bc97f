#!/usr/bin/env bash
# The CI's sanitizer job (issue 9): builds the unit tests with the `asan` preset (ASan + UBSan)
# and runs them once more: 160 tests. At -O1 -g1, from a clean clone: 327 s to build and 65 s
# to test in session 9; 668 s and 715 s in session 12's run on a slower host, 553 s of the
# tests' time in the one test now left out below (it finished last); 606 s and 373 s in
# session 13's (the contact kernel is a call under ASan, see world.cpp); 471 s and 247 s in
# session 14's, with the energy-conservation test left out (below).
# Long DEM and calibration tests are left out (SLOW below): the sanitizers look for memory and
# undefined-behaviour errors, which the short tests reach in the same code. Any report fails
# the job (halt_on_error).
set -euo pipefail
cd "$(dirname "$0")/.."
TARGETS=(test_io test_core_dem test_analysis test_scene_validation test_triaxial test_calibrate test_fidelity
         triaxial dem analyze calibrate calibration_log_check)
# Left out: whole triaxial tests and calibrations on the DEM (minutes under ASan), programs not
# built here (sensitivity, dem_bench, the python report tests) and the placeholders of test
# binaries not built here (*_NOT_BUILT). What runs covers the engine's contact, bond, neighbour
# and assembly tests, the io layer, the analysis, every config parser, the objective, log and
# optimizers on the fake model, and the bad-input and kill-and-resume CLI tests.
SLOW='calibration_ci|calibration_twin|analyze_cli|sensitivity_cli|demcal_plots|report_browser|'
SLOW+='bench_smoke|NOT_BUILT|TriaxialGolden|TriaxialServo|TriaxialSnapshots|TriaxialSpecimen|'
SLOW+='TriaxialProtocol.StopAfterPeak|'
# The thread-count determinism test of the engine: 6.9 s in the release job, 528.5 s and
# 553.0 s here in session 11's and 12's clean-clone CI (with OMP_WAIT_POLICY=passive too, so
# not a spin-wait effect), the last test to finish. The owned multi-thread step still runs
# here under the sanitizers on 2 threads in Reorder.BitwiseIdenticalAtOneAndTwoThreadsAfterASort.
SLOW+='Assembly.BitwiseIdenticalAtOneAndTwoThreads$|'
# The energy-conservation test: 120,000 steps of 300 balls, 5.6 s in the release job and
# 323.6 s here in session 13's clean-clone CI (87 % of this job's test time, the critical path
# of its two-at-a-time run; perf: 69 % in the contact kernel, which is a call at -O1 here).
# It adds no code path to what runs here: the one-thread step with servo walls and local
# damping runs in Assembly.ServoWallReachesAndHoldsTargetStress, and energies() in the energy
# guard every 100 steps of every stepping test.
# It still runs in the release job.
SLOW+='Assembly.FrictionlessUndampedConservesEnergy$'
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
