#!/bin/bash
# Each unit of the lanes (x86-64-v3: AVX2, x86-64-v4: AVX-512) must keep its vector code to
# itself: every function it emits outside its own namespace (inline functions of shared headers,
# its static initialiser, which run on any processor) must be free of AVX instructions; only the
# entry point, called after the processor check, and the namespace of its level may use them.
set -euo pipefail
library=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
for level in x86_64_v3 x86_64_v4; do
  member=lane_orbits_$level.cpp.o
  if ! ar t "$library" | grep -qx "$member"; then
    echo "no $member in $library: the lanes are not built here"
    continue
  fi
  ar x "$library" "$member"
  objdump -d --no-show-raw-insn -C "$member" >disassembly.txt
  functions=$(grep -cE '^[0-9a-f]+ <' disassembly.txt)
  offending=$(awk -v level="$level" '/^[0-9a-f]+ <.*>:$/ { name = $0; next }
    index(name, level "::") == 0 && index(name, "lane_orbits_" level "(") == 0 &&
      ($0 ~ /\tv[a-z]/ || $0 ~ /%[yz]mm|%k[0-7]/) { print name }' disassembly.txt | sort -u)
  if [[ -n "$offending" ]]; then
    echo "AVX instructions outside the lanes' own code in $member:"
    echo "$offending"
    exit 1
  fi
  echo "$functions functions in $member; AVX only in the lanes' own"
done
