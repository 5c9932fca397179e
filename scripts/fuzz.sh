#!/usr/bin/env bash
# Fuzzes the libFuzzer targets of fuzz/ for a chosen time each, one after the other:
#   scripts/fuzz.sh [state_text|real_text|grid|impact_map|all] [seconds per target, default 60]
# Builds build-fuzz/ with clang (-DCHATTER_FUZZ=ON: ASan, UBSan, coverage), fuzzes each target
# with its corpus fuzz/corpus/<target>/ as the seed, merges the inputs that add coverage back
# into that corpus (-merge=1), and prints one line per target. A crash, timeout or leak stops
# that target; the input is kept in build-fuzz/fuzz-out/<target>/ and the exit status is 1.
set -euo pipefail
cd "$(dirname "$0")/.."
all=(state_text real_text grid impact_map)
which=${1:-all}
seconds=${2:-60}
if [ "$which" = all ]; then
  targets=("${all[@]}")
elif [[ " ${all[*]} " == *" $which "* ]]; then
  targets=("$which")
else
  (IFS='|'; echo "error: unknown target '$which' (usage: $0 [${all[*]}|all] [seconds])" >&2)
  exit 2
fi
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "error: seconds '$seconds' must be a positive whole number" >&2; exit 2; }

scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHATTER_FUZZ=ON \
  -DCHATTER_BUILD_APPS=OFF -DCHATTER_BUILD_TESTS=OFF -DCHATTER_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j2 $(printf -- '--target fuzz_%s ' "${targets[@]}") >/dev/null

failed=0
for t in "${targets[@]}"; do
  corpus=fuzz/corpus/$t
  out=build-fuzz/fuzz-out/$t
  rm -rf "$out"
  mkdir -p "$out/new" "$corpus"
  case $t in
    impact_map) options=(-max_len=32) ;;                   # four doubles
    state_text) options=(-max_len=2200 -dict=fuzz/text.dict) ;;  # past both of its small limits
    *) options=(-max_len=256 -dict=fuzz/text.dict) ;;
  esac
  before=$(find "$corpus" -type f | wc -l)
  status=0
  start=$(date +%s)
  # New inputs go to $out/new, so the corpus only grows through the merge below.
  "build-fuzz/bin/fuzz_$t" "${options[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -use_value_profile=1 -print_final_stats=1 -artifact_prefix="$out/" "$out/new" "$corpus" >"$out/log" 2>&1 || status=$?
  took=$(( $(date +%s) - start ))
  "build-fuzz/bin/fuzz_$t" "${options[@]}" -merge=1 "$corpus" "$out/new" >"$out/merge.log" 2>&1
  after=$(find "$corpus" -type f | wc -l)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log" | tail -1)
  crashes=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \) | wc -l)
  echo "$t: ${took}s execs=${execs:-?} new_corpus_files=$((after - before)) crashes=$crashes (corpus $after files, $(find "$corpus" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}') bytes; log $out/log)"
  if [ "$status" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    failed=1
    find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \) -printf '  %p\n'
    grep -m3 -E 'invariant violated|ERROR:|SUMMARY' "$out/log" | sed 's/^/  /' || true
  fi
done
exit $failed
