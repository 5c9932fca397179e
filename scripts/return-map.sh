#!/usr/bin/env bash
# The map of proven return numbers R(kappa, r): 46 r in [0.5, 0.95] x 96 kappa in [1.05, 2]
# (steps of 0.01), R_max = 1000, with kappa_hat(r); HDF5 and a figure, and the time and memory it
# took. Under an MPI launcher the cells are shared among the ranks.
#   scripts/return-map.sh [OUT_PREFIX]   writes OUT_PREFIX.h5, OUT_PREFIX.png and OUT_PREFIX-rows.csv (one
#                                        row per r; default prefix out/return-map-full)
# Environment: LAUNCH (e.g. "mpirun -np 8" or srun; default: one process), THREADS (per process,
# default 0: all cores), R_GRID, KAPPA_GRID, MAX_IMPACTS (the map's grid and R_max), CHATTER (the
# program; default: build it in build/).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=${1:-out/return-map-full}
mkdir -p "$(dirname "$prefix")"
if [ -z "${CHATTER:-}" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release --target chatter_cli >/dev/null
  CHATTER=build/bin/chatter
fi
# shellcheck disable=SC2086  # $LAUNCH is a command with its options
/usr/bin/time -f 'wall %E, user %U s, max RSS %M KB' ${LAUNCH:-} "$CHATTER" return-map --r "${R_GRID:-0.5:0.95:46}" \
  --kappa "${KAPPA_GRID:-1.05:2:96}" --max-impacts "${MAX_IMPACTS:-1000}" --threads "${THREADS:-0}" \
  --out "$prefix.h5" --plot "$prefix.png" --rows "$prefix-rows.csv"
