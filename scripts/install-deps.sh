#!/usr/bin/env bash
# Installs the Debian packages chatter needs, only those that are missing.
# Sourced or run by ./run and ./test; nothing is downloaded from anywhere else.
set -euo pipefail
packages=(g++ cmake make bc libsiconos-kernel-dev libsiconos-numerics-dev libgtest-dev libbenchmark-dev libcli11-dev libboost-dev libfmt-dev libmpfr-dev libgmp-dev libcairo2-dev pkg-config fonts-dejavu-core libhdf5-dev libflint-arb-dev
          clang libfuzzer-14-dev  # scripts/fuzz.sh (libFuzzer targets in fuzz/)
          clang-format clang-tidy  # scripts/check-format.sh, scripts/check-tidy.sh
          doxygen                  # the API reference: target docs, test docs.doxygen
          pybind11-dev python3-dev python3-numpy python3-mpmath python3-pytest python3-matplotlib  # python/, examples/python/
          libopenmpi-dev openmpi-bin)  # the CLI's sweeps on MPI ranks (mpirun)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
