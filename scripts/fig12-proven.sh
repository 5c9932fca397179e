#!/usr/bin/env bash
# The proven Fig. 12: return numbers for 2000 kappa in [1.25, 2] at r = 0.8, R_max = 10^4, on balls
# (return-number --precision auto) on all cores, with the time and memory it took.
#   scripts/fig12-proven.sh [OUT_PREFIX]    writes OUT_PREFIX.csv and OUT_PREFIX.png (default out/fig12-proven-2000)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=${1:-out/fig12-proven-2000}
mkdir -p "$(dirname "$prefix")"
cmake --preset release >/dev/null
cmake --build --preset release --target chatter_cli >/dev/null
/usr/bin/time -f 'wall %E, user %U s, max RSS %M KB' build/bin/chatter return-number --r 0.8 --kappa 1.25:2:2000 \
  --max-impacts 10000 --precision auto --threads 0 --out "$prefix.csv" --plot "$prefix.png"
