#!/usr/bin/env bash
# The CI's fuzz job (issue 9): builds fuzz/fuzz_config with clang + libFuzzer (preset `fuzz`)
# and runs it for a bounded time on a seed corpus made from configs/. A crash, leak or
# sanitizer report fails the job and leaves the input in build/fuzz/crash-*.
#   scripts/ci_fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
start=$(date +%s)
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
built=$(date +%s)
corpus=build/fuzz/corpus
mkdir -p "$corpus"
# Seeds: every YAML config, and a few --set overrides of the group-B scene.
find configs -name '*.yaml' -exec cp {} "$corpus/" \;
printf 'materials.ball_ball.friction=0.5\n' > "$corpus/set_friction"
printf 'specimen.porosity=0.2\n' > "$corpus/set_porosity"
printf 'materials.ball_ball.bond.gap=0.5 mm\n' > "$corpus/set_gap"
printf '400 MPa' > "$corpus/q_pressure"
printf '2150 kg/m3' > "$corpus/q_density"
cd build/fuzz
./bin/fuzz_config -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 -timeout=10 \
  -rss_limit_mb=2048 corpus 2>&1 | tail -n 25
end=$(date +%s)
echo "ci_fuzz: build $((built - start)) s, fuzzing $((end - built)) s"
