#!/bin/bash
# The units built for a wider instruction set than the baseline (the lanes of x86-64-v3 and v4,
# the scalar map's steps for x86-64-v3) must keep their vector code to themselves: every function
# a unit emits outside its own namespace (inline functions of shared headers, its static
# initialiser, which run on any processor and which the linker may pick for the baseline's
# callers) must be free of AVX instructions; only its entry points, called after the processor
# check, and the namespace of its level may use them.
set -euo pipefail
if [[ "$(uname -m)" != x86_64 ]]; then
  echo "not x86-64: no such units"
  exit 0
fi
library=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
checked=0
# source:level:whether it must use AVX (the scalar unit is built for the baseline with clang)
for unit in lane_orbits_x86_64_v3:x86_64_v3:yes lane_orbits_x86_64_v4:x86_64_v4:yes \
  instantiate_double_x86_64_v3:x86_64_v3:no; do
  IFS=: read -r source level must <<<"$unit"
  member=$source.cpp.o
  if ! ar t "$library" | grep -qx "$member"; then
    echo "no $member in $library: not built here"
    continue
  fi
  ar x "$library" "$member"
  objdump -d --no-show-raw-insn -C "$member" >disassembly.txt
  functions=$(grep -cE '^[0-9a-f]+ <' disassembly.txt)
  offending=$(awk -v level="$level" '/^[0-9a-f]+ <.*>:$/ { name = $0; next }
    index(name, level "::") == 0 && index(name, "lane_orbits_" level "(") == 0 &&
      ($0 ~ /\tv[a-z]/ || $0 ~ /%[yz]mm|%k[0-7]/) { print name }' disassembly.txt | sort -u)
  if [[ -n "$offending" ]]; then
    echo "AVX instructions outside the unit's own code in $member:"
    echo "$offending"
    exit 1
  fi
  wide=$(awk '/^[0-9a-f]+ <.*>:$/ { name = $0; next }
    ($0 ~ /\tv[a-z]/ || $0 ~ /%[yz]mm/) { print name }' disassembly.txt | sort -u | wc -l)
  if [[ "$wide" -eq 0 && "$must" == yes ]]; then
    echo "$member has no AVX instructions at all: was it built for $level?"
    exit 1
  fi
  echo "$functions functions in $member; AVX only in its own ($wide)"
  checked=$((checked + 1))
done
echo "$checked units checked"
