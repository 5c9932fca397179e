#!/usr/bin/env bash
# The impact map against its targets, in the units they are stated in:
#  1. instructions per impact of P (callgrind) as the targets define them:
#     `chatter orbit --kappa K --r 0.8 --tau 0 --w 1 -n 100000 --summary` minus the same with
#     `-n 1`, at kappa = 1.1 and 1.8, on the scalar map's default build and its baseline one;
#  2. instructions per impact of P and P^-1 in every precision on fixed states (build/bin/impact_counts
#     under callgrind, counting only its measured steps: counts, not seconds, so the machine's load
#     does not enter), and in double on the SIMD lanes of x86-64-v3 (valgrind runs no AVX-512) and,
#     by single-stepping (build/bin/step_count), of x86-64-v4;
#  3. impacts per second of the same workloads (build/bin/bench_impact_map, bench_ball_map), each
#     as a multiple of one dependent sincos timed in the same run: libm's in double for the
#     floating-point types, Arb's at the same precision for the balls; in double also P and P^-1
#     on each state of the orbit alone, scalar and batched on the SIMD lanes (lanes_of_orbit).
# Needs a Release build with the benchmarks. Run: scripts/bench-impact-map.sh [BUILD_DIR]
# (about 12 minutes, most of it callgrind and single-stepping).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
chatter=$build/bin/chatter
counts=$build/bin/impact_counts
step_count=$build/bin/step_count
bench=$build/bin/bench_impact_map
ball_bench=$build/bin/bench_ball_map
for tool in "$chatter" "$counts" "$step_count" "$bench" "$ball_bench"; do
  [ -x "$tool" ] || { echo "error: $tool not built (cmake --build $build)" >&2; exit 2; }
done
command -v valgrind >/dev/null || { echo "error: valgrind not found (apt-get install valgrind)" >&2; exit 2; }

instructions() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null | awk '/Collected/ { print $4 }'
}

echo "## Instructions per impact of P, chatter orbit (zeno resolve), on each build of the scalar map"
impacts=100000
for isa in default baseline; do
  for kappa in 1.1 1.8; do
    # In valgrind's environment, not through env(1): valgrind would count env and stop at its exec.
    setting=""  # empty: the processor's default
    [ "$isa" = default ] || setting=$isa
    one=$(CHATTER_SCALAR_ISA=$setting instructions "$chatter" orbit --kappa "$kappa" --r 0.8 --tau 0 --w 1 -n 1 --summary)
    many=$(CHATTER_SCALAR_ISA=$setting instructions "$chatter" orbit --kappa "$kappa" --r 0.8 --tau 0 --w 1 -n "$impacts" --summary)
    echo "$isa build, kappa = $kappa: $(((many - one) / (impacts - 1)))"
  done
done

echo "## Instructions per impact on fixed states (impact_counts)"
measured() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect='*measured_steps_entry*' "$@" 2>&1 >/dev/null |
    awk '/Collected/ { print $4 }'
}
# type, states (fewer where an impact costs more), kappas
while read -r type n kappas; do
  for kappa in $kappas; do
    forward=$(measured "$counts" "$type" forward "$kappa" "$n")
    backward=$(measured "$counts" "$type" backward "$kappa" "$n")
    echo "$type, kappa = $kappa: P $((forward / n)), P^-1 $((backward / n))"
  done
done <<'TYPES'
double 20000 1.1 1.8
double-baseline 20000 1.1 1.8
lanes-v3 20000 1.1 1.8
long-double 20000 1.1 1.8
quad 2000 1.1 1.8
mpfr50 2000 1.1 1.8
ball100 20 1.8
ball1000 20 1.8
TYPES

echo "## Instructions per impact on the lanes of x86-64-v4 (step_count: valgrind runs no AVX-512)"
# Single-stepping runs at some 10^4 instructions a second: fewer states.
if "$counts" lanes-v4 forward 1.1 0 >/dev/null 2>&1; then
  for kappa in 1.1 1.8; do
    forward=$("$step_count" "$counts" lanes-v4 forward "$kappa" 1000 | tail -n 1)
    backward=$("$step_count" "$counts" lanes-v4 backward "$kappa" 1000 | tail -n 1)
    echo "lanes-v4, kappa = $kappa: P $((forward / 1000)), P^-1 $((backward / 1000))"
  done
else
  echo "this processor does not run the lanes of x86-64-v4"
fi

echo "## Impacts per second, and time per impact in dependent sincos"
json=$(mktemp)
ball_json=$(mktemp)
trap 'rm -f "$json" "$ball_json"' EXIT
"$bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=json >"$json" 2>/dev/null
"$ball_bench" --benchmark_format=json >"$ball_json" 2>/dev/null
python3 - "$json" "$ball_json" <<'PY'
import json, sys
def runs(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name", "median") == "median":
            out[b["run_name"]] = b
    return out
floating, balls = runs(sys.argv[1]), runs(sys.argv[2])
sincos = 1.0 / floating["dependent_sincos"]["items_per_second"]
print(f"one dependent libm sincos: {sincos * 1e9:.1f} ns; chatter's sin_cos_pi: "
      f"{1e9 / floating['dependent_sin_cos_pi']['items_per_second']:.1f} ns (medians of 3)")
for name, b in floating.items():
    if name.startswith("dependent"):
        continue
    per = 1.0 / b["items_per_second"]
    print(f"{name}: {b['items_per_second']:.4g} impacts/s = {per / sincos:.2f} sincos")
for digits in (100, 1000):
    impact = balls[f"ball_impacts/{digits}"]
    arb = balls[f"ball_sin_cos/{digits}"]
    per = 1.0 / impact["items_per_second"]
    one = arb["real_time"] * {"us": 1e-6, "ns": 1e-9, "ms": 1e-3}[arb["time_unit"]]
    print(f"ball, {digits} digits: {impact['items_per_second']:.4g} impacts/s = {per / one:.2f} Arb sin_cos")
PY
