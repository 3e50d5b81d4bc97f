#!/usr/bin/env bash
# The CI's sanitizer job (issue 9): builds the unit tests with the `asan` preset (ASan + UBSan)
# and runs them once more: 140 tests. At -O1 -g1, from a clean clone on an otherwise idle
# host: 327 s to build, 65 s to test (at load ~3.5: 513 s and 182 s). At -O2 -g it had taken
# 1415 s to build (load 3-4, one mid-build source change) and 61 s to test.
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
SLOW+='TriaxialProtocol.StopAfterPeak'
start=$(date +%s)
cmake --preset asan -DDEMCAL_BUILD_BENCH=OFF > /dev/null
cmake --build --preset asan --target "${TARGETS[@]}"
built=$(date +%s)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export OMP_NUM_THREADS=2
# Waiting threads sleep instead of spinning. The tests run two at a time (-j 2) on 2 cores,
# and some ask for 3 threads: with libgomp's spinning waits each barrier then waits for a
# core that the other test's spinning thread holds. Session 11's clean-clone CI:
# Assembly.BitwiseIdenticalAtOneAndTwoThreads took 528.5 s here (6.9 s in the release job).
# The wait policy changes no result, only how idle threads wait.
export OMP_WAIT_POLICY=passive
ctest --preset asan -j 2 -L unit -E "$SLOW"
end=$(date +%s)
echo "ci_sanitizers: build $((built - start)) s, tests $((end - built)) s"
