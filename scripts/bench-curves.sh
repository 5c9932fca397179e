#!/usr/bin/env bash
# Wall time and peak memory of the curve analyses, one /usr/bin/time -v run
# each on the Release build, output to /dev/null:
#   - the K = 10 discontinuity sets B^k, F^k at kappa = 1.25 (Fig. 14), 2 threads and 1 thread;
#   - the same with the invariant manifold (50 levels) and all crossings;
#   - the invariant manifolds of Figs. 8 and 9; the ICR pre-image grid of Fig. 11.
# Run: scripts/bench-curves.sh
set -euo pipefail
cd "$(dirname "$0")/.."
chatter=build/bin/chatter
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
measure() {
  local what=$1
  shift
  /usr/bin/time -v "$chatter" "$@" >/dev/null 2>"$tmp/time"
  printf '%-52s %6.2f s  %7d kB   chatter %s\n' "$what" \
    "$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + t[i]; print s }' "$tmp/time")" \
    "$(awk -F': ' '/Maximum resident/ { print $2 }' "$tmp/time")" "$*"
}
measure "B^k, F^k, k = 1..10, kappa 1.25 (2 threads)" discontinuity --kappa 1.25 --r 0.8 --k 10 --threads 2
measure "B^k, F^k, k = 1..10, kappa 1.25 (1 thread)" discontinuity --kappa 1.25 --r 0.8 --k 10 --threads 1
measure "the same + manifold + crossings (2 threads)" discontinuity --kappa 1.25 --r 0.8 --k 10 --manifold-levels 50 --crossings "$tmp/h.csv"
measure "B^k, F^k, k = 1..10, kappa 2, w <= 2 (2 threads)" discontinuity --kappa 2 --r 0.8 --k 10 --w-max 2
measure "manifold, Fig. 8 (kappa 1.1, 56 levels)" manifold --kappa 1.1 --r 0.8 --levels 56
measure "manifold, Fig. 9 (kappa 1.4, 52 levels)" manifold --kappa 1.4 --r 0.8 --levels 52
measure "ICR + 2 pre-images, 800x400 cells (Fig. 11)" icr --kappa 1.4 --r 0.8 --preimages 2 --grid 800x400
