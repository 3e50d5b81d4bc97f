#!/usr/bin/env bash
# Installs the Debian packages demcal needs that are missing; does nothing when all are there.
# Works as root, uses sudo otherwise. The python packages and chromium are for the reports
# (scripts/demcal_plots, run with /usr/bin/python3) and their headless-browser test.
set -euo pipefail
# clang, libclang-rt-14-dev (libFuzzer, ASan/UBSan runtimes) and libomp-dev (OpenMP for clang)
# build the fuzz target (fuzz/, the `fuzz` preset) that .ci/run runs briefly.
# ninja-build is the presets' generator: it compiles a target's files while the libraries it
# links are still building, where Make waits for them (the sanitizer build, clean clone, 2 cores:
# 800 s with Make, 575 s with Ninja, session 15).
pkgs=(build-essential cmake ninja-build git pkg-config libeigen3-dev libceres-dev libnlopt-cxx-dev libhdf5-dev
      libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
      python3 python3-matplotlib python3-h5py python3-yaml chromium openmpi-bin libopenmpi-dev
      clang libclang-rt-14-dev libomp-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup_deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "setup_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
