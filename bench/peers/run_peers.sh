#!/bin/bash
# Side-by-side benchmark: demcal (dem_bench), LAMMPS and LIGGGHTS on the same packing and scene
# (scene_lammps.in, scene_liggghts.in, bench_scene.hpp), interleaved, at 1 and 2 cores.
# demcal runs with --sort morton (bodies stored along a Morton curve), as LAMMPS and LIGGGHTS
# sort their atoms spatially by default (atom_modify sort).
# Times only the stepping (LAMMPS/LIGGGHTS 'Loop time' of the timed run, dem_bench's own timer),
# checks the mean top-wall stress over the timed phase agrees within TOL, prints ball-steps/s
# and the ratios (summarize_peers.py).
#
# usage: bench/peers/run_peers.sh [--install] [--sizes "5k 20k"] [--reps 3] [--cores "1 2"]
#                                 [--engines "demcal lammps liggghts"] [--out DIR] [--quick]
#                                 [--pin CPU]
#   --install   apt-get install Debian's lammps, liggghts and openmpi-bin first (needs root)
#   --quick     2,000 timed steps at every size, 1 repetition (a check that everything runs)
#   --pin CPU   run every 1-core run on that CPU (taskset): a VM's vCPUs may differ in speed
#               (session 20: cpu 1 ran the 5k bench 45 % slower than cpu 0), which otherwise
#               lands on whichever engine the scheduler puts there
# Environment: DEM_BENCH (the dem_bench binary; default build/bench/bin/dem_bench),
#              TOL (stress agreement, default 0.03).
# 2-core runs: LAMMPS/LIGGGHTS as 2 MPI ranks (mpirun --bind-to core, spatial decomposition),
# demcal as 2 OpenMP threads. Steps: 20,000 at 5k balls, 5,000 at 20k (1e8 ball-steps each),
# after 1,000 untimed warm-up steps in the same process.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cmdline="$0 $*"
install=0; sizes="5k 20k"; reps=3; cores="1 2"; engines="demcal lammps liggghts"
out="$root/build/bench/peers"; quick=0; pin=""
while [ $# -gt 0 ]; do
  case $1 in
    --install) install=1 ;;
    --sizes) sizes=$2; shift ;;
    --reps) reps=$2; shift ;;
    --cores) cores=$2; shift ;;
    --engines) engines=$2; shift ;;
    --out) out=$2; shift ;;
    --quick) quick=1; reps=1 ;;
    --pin) pin=$2; shift ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
if [ -n "$pin" ] && ! { [[ $pin =~ ^[0-9]+$ ]] && [ "$pin" -lt "$(nproc)" ]; }; then
  echo "run_peers.sh: --pin $pin: expected a CPU number from 0 to $(( $(nproc) - 1 ))" >&2; exit 2
fi
DEM_BENCH=${DEM_BENCH:-$root/build/bench/bin/dem_bench}
TOL=${TOL:-0.03}
NWARM=1000
SAMPLE=1000

if [ $install = 1 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update && apt-get install -y --no-install-recommends lammps liggghts openmpi-bin || {
    echo "run_peers.sh: apt-get install of lammps/liggghts failed" >&2; exit 1; }
fi
for e in $engines; do
  case $e in
    demcal) [ -x "$DEM_BENCH" ] || { echo "no dem_bench at $DEM_BENCH (build target dem_bench or set DEM_BENCH)" >&2; exit 1; } ;;
    lammps) command -v lmp >/dev/null || { echo "lmp not found: run with --install" >&2; exit 1; } ;;
    liggghts) command -v liggghts >/dev/null || { echo "liggghts not found: run with --install" >&2; exit 1; } ;;
    *) echo "unknown engine $e" >&2; exit 2 ;;
  esac
done
mkdir -p "$out/runs"
MPIRUN="mpirun --allow-run-as-root --bind-to core --oversubscribe"
{
  echo "date_utc $(date -u +%FT%TZ)"
  echo "host $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') x $(nproc)"
  echo "dem_bench $("$DEM_BENCH" --help >/dev/null 2>&1 && "$DEM_BENCH" --quick --pack "$root/bench/data/pack5k.txt" --models linear --threads 1 2>/dev/null | head -1)"
  # The version line above is the revision CMake configured with; the tree and the binary's
  # build time, as they are now, say which code the binary was built from.
  echo "source_tree $(git -C "$root" rev-parse --short HEAD 2>/dev/null)$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo +dirty) dem_bench_built $(date -u -r "$DEM_BENCH" +%FT%TZ)"
  command -v lmp >/dev/null && echo "lammps $(dpkg-query -W -f='${Version}' lammps 2>/dev/null)"
  command -v liggghts >/dev/null && echo "liggghts $(dpkg-query -W -f='${Version}' liggghts 2>/dev/null)"
  echo "command $cmdline"
  echo "OMP_WAIT_POLICY ${OMP_WAIT_POLICY:-unset (libgomp default)}"
  echo "pin ${pin:-none (1-core runs go where the scheduler puts them)}"
  # How long a cache line takes between the two cores (the 2-thread runs depend on it, and a
  # VM's vCPUs may be moved: 84 or 190 ns on the same host type, profile.md session 17).
  handoff=$(dirname "$DEM_BENCH")/core_handoff
  [ -x "$handoff" ] && [ "$(nproc)" -ge 2 ] && echo "core_handoff_before $("$handoff" | sed 's/.*handoff //')"
} > "$out/machine.txt"

for tag in $sizes; do
  pack="$root/bench/data/pack$tag.txt"
  [ -f "$pack" ] || { echo "missing $pack (dem_bench --make-pack, see bench/README.md)" >&2; exit 1; }
  python3 "$here/make_peer_inputs.py" "$pack" "$tag" "$out/inputs" || exit 1
done

for rep in $(seq 1 "$reps"); do
  for tag in $sizes; do
    n=$(grep -vc '^#' "$root/bench/data/pack$tag.txt")
    if [ $quick = 1 ]; then steps=2000; elif [ "$n" -lt 10000 ]; then steps=20000; else steps=5000; fi
    for np in $cores; do
      for e in $engines; do
        base="$out/runs/${e}_${tag}_np${np}_r${rep}"
        printf '=== %-9s %-4s cores %s rep %s  %s  load %s\n' "$e" "$tag" "$np" "$rep" "$(date +%T)" "$(cut -d' ' -f1 /proc/loadavg)"
        echo "load1 $(cut -d' ' -f1 /proc/loadavg) steps $steps pin ${pin:-none}" > "$base.meta"
        on=()
        [ -n "$pin" ] && [ "$np" = 1 ] && on=(taskset -c "$pin")
        case $e in
          demcal)
            "${on[@]}" "$DEM_BENCH" --pack "$root/bench/data/pack$tag.txt" --models linear --sort morton \
              --threads "$np" --reps 1 --warmup $NWARM --steps "$steps" --sample-every $SAMPLE > "$base.out" 2>&1 ;;
          lammps)
            "${on[@]}" $MPIRUN -np "$np" lmp -in "$here/scene_lammps.in" -var dir "$out/inputs" -var tag "$tag" \
              -var nsteps "$steps" -var nwarm $NWARM -var sample $SAMPLE -log none > "$base.out" 2>&1 ;;
          liggghts)
            "${on[@]}" $MPIRUN -np "$np" liggghts -in "$here/scene_liggghts.in" -var dir "$out/inputs" -var tag "$tag" \
              -var nsteps "$steps" -var nwarm $NWARM -var sample $SAMPLE -log none > "$base.out" 2>&1 ;;
        esac
        echo "    rc=$?"
      done
    done
  done
done
[ -x "$handoff" ] && [ "$(nproc)" -ge 2 ] && echo "core_handoff_after $("$handoff" | sed 's/.*handoff //')" >> "$out/machine.txt"
python3 "$here/summarize_peers.py" "$out" --tol "$TOL" | tee "$out/summary.md"
