#!/usr/bin/env bash
# chatter's Moreau scheme against Siconos' MoreauJeanOSI(1/2): the same impacts (steps)
# and post-impact velocities to 1e-10 over 200 periods at h = 1e-4, r = 0.8, from rest.
set -u
chatter=$1
siconos=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
for kappa in 1.1 1.25 1.4 2.0; do
  "$siconos" "$kappa" 0.8 1e-4 200 >"$tmp/siconos.csv"
  "$chatter" simulate --method moreau --kappa "$kappa" --r 0.8 --h 1e-4 --t-end 200 --impacts "$tmp/ours.csv" --summary >/dev/null
  grep ',impact,' "$tmp/ours.csv" | cut -d, -f2,3 >"$tmp/ours.ti"
  a=$(wc -l <"$tmp/siconos.csv")
  b=$(wc -l <"$tmp/ours.ti")
  worst=$(paste -d, "$tmp/siconos.csv" "$tmp/ours.ti" | awk -F, '
    { dt = $1 - $3; dw = $2 - $4; if (dt < 0) dt = -dt; if (dw < 0) dw = -dw; if (dt > m) m = dt; if (dw > m) m = dw }
    END { printf "%.3g", m }')
  if [ "$a" -eq "$b" ] && [ "$a" -gt 50 ] && awk -v w="$worst" 'BEGIN { exit !(w < 1e-10) }'; then
    echo "kappa=$kappa: $a impacts agree, largest difference $worst"
    passed=$((passed + 1))
  else
    echo "FAIL kappa=$kappa: $a vs $b impacts, largest difference $worst"
    failed=$((failed + 1))
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
