#!/bin/bash
# The x86-64-v4 unit of the lanes must keep its AVX-512 code to itself: every function it emits
# outside its own namespace (inline functions of shared headers, its static initialiser, which
# run on any processor) must be free of AVX instructions; only the entry point, called after the
# processor check, and namespace x86_64_v4 may use them.
set -euo pipefail
library=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
member=lane_orbits_x86_64_v4.cpp.o
if ! ar t "$library" | grep -qx "$member"; then
  echo "no $member in $library: the lanes are not built here"
  exit 0
fi
ar x "$library" "$member"
objdump -d --no-show-raw-insn -C "$member" >disassembly.txt
functions=$(grep -cE '^[0-9a-f]+ <' disassembly.txt)
offending=$(awk '/^[0-9a-f]+ <.*>:$/ { name = $0; next }
  name !~ /x86_64_v4::|lane_orbits_x86_64_v4\(/ && ($0 ~ /\tv[a-z]/ || $0 ~ /%[yz]mm|%k[0-7]/) { print name }' disassembly.txt | sort -u)
if [[ -n "$offending" ]]; then
  echo "AVX instructions outside the lanes' own code in $member:"
  echo "$offending"
  exit 1
fi
echo "$functions functions in $member; AVX only in the lanes' own"
