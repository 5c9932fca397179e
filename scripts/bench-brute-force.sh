#!/usr/bin/env bash
# Brute-force diagrams in double on the SIMD lanes against the scalar iteration, in the unit of
# the speed target: one dependent libm sincos, timed before and after in the same run.
#  1. bench_brute_force: a slice of Fig. 5 (40 kappas, 10 starts, 10010 impacts) on one thread,
#     scalar and lanes;
#  2. the full Fig. 5 (1000 kappas x 10 starts x 10010 impacts = 10^8 impacts) with the CLI on
#     every core, whose CPU time per impact is compared with the sincos.
# Needs a Release build with the benchmarks (./run or ./test).
# Run: scripts/bench-brute-force.sh [THREADS, default 0 = all cores]
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-0}
[[ "$threads" =~ ^[0-9]+$ ]] || { echo "error: threads '$threads' must be a whole number >= 0" >&2; exit 2; }
chatter=build/bin/chatter
bench=build/bin/bench_brute_force
for program in "$chatter" "$bench"; do
  [ -x "$program" ] || { echo "error: $program not built" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sincos_ns() {
  "$bench" --benchmark_filter='dependent_sincos' --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=csv 2>/dev/null | awk -F, '/_median/ { print $4 }'
}
"$bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | grep -E 'median|Benchmark|---'
before=$(sincos_ns)
command=("$chatter" bifurcation --kappa 0.3:2.2:1000 --r 0.8 --transient 10000 --record 10 --ics 10 --zeno resolve
  --threads "$threads" --out "$tmp/fig5.csv")
/usr/bin/time -f '%e %U %S' -o "$tmp/time" "${command[@]}" 2>/dev/null
after=$(sincos_ns)
read -r wall user sys <"$tmp/time"
awk -v wall="$wall" -v user="$user" -v sys="$sys" -v a="$before" -v b="$after" 'BEGIN {
  impacts = 1000 * 10 * 10010
  ns = (user + sys) * 1e9 / impacts
  sincos = (a + b) / 2
  printf "full Fig. 5, zeno resolve: wall %.2f s, CPU %.2f s: %.1f core-ns per impact = %.2f dependent sincos (%.1f ns, before %.1f, after %.1f)\n", wall, user + sys, ns, ns / sincos, sincos, a, b
}'
echo "  command: ${command[*]}"
