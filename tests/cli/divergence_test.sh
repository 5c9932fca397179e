#!/usr/bin/env bash
# divergence: the first impact where a lower precision parts from the reference, checked against
# the orbits chatter orbit writes; one computation against itself never parts.
set -u
. "$(dirname "$0")/harness.sh" "$1"

base="divergence --kappa 1.8 --r 0.8 -n 50"
expect_error_saying "unknown precision" "--precision 'float'" "" $base --precision double,float
expect_error_saying "more bits than the reference" "--precision 'quad': has more bits" "" $base --precision quad --against long-double
expect_error_saying "empty list part" "no empty part" "" $base --precision double,,quad
expect_error_saying "bad reference" "--against 'mpfr:5'" "" $base --against mpfr:5
expect_error_saying "zero threshold" "--thresholds '0': a threshold must be finite and > 0" "" $base --thresholds 1e-6,0
expect_error_saying "malformed threshold" "--thresholds" "" $base --thresholds 1e-6,x
expect_error_saying "negative w" "--w '-1': w must be >= 0" "" $base --w -1
expect_error_saying "bad kappa" "--kappa '-1': kappa must be" "" divergence --kappa -1 --r 0.8 -n 5
expect_error "too many impacts" "" divergence --kappa 1.8 --r 0.8 -n 1000001
expect_error "no impacts" "" divergence --kappa 1.8 --r 0.8 -n 0
expect_error "bad zeno" "" $base --zeno never

# One computation twice: every threshold 'none in N' (a comparison of the wrong columns would part at 1).
same=$("$chatter" $base --precision quad,long-double --against quad)
expected="precision,against,first_impact_off_by_1e-6,first_impact_off_by_1e-2
quad,quad,none in 50,none in 50"
[ "$(echo "$same" | head -2)" = "$expected" ] && pass || fail "quad against itself: $same"
[ "$(echo "$same" | sed -n 3p | cut -d, -f1,2)" = "long-double,quad" ] && pass || fail "row per precision: $same"

# The kappa = 1.8 chaotic orbit in double against mpfr50: the reported impact is the first whose
# phase, in the two orbits chatter orbit writes, differs by more than the threshold.
row=$("$chatter" divergence --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 400 --precision double --against mpfr50 \
  --thresholds 1e-6 | tail -1)
k=${row##*,}
"$chatter" orbit --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 400 --precision double >"$tmp/low.csv"
"$chatter" orbit --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 400 --precision mpfr50 >"$tmp/high.csv"
first=$(paste -d, "$tmp/low.csv" "$tmp/high.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "tau") c[++m] = i }
  NR > 1 { d = $c[1] - $c[2]; if (d < 0) d = -d; if (d > 1e-6) { print $1; exit } }')
[[ "$k" =~ ^[0-9]+$ ]] && [ "$k" -gt 1 ] && [ "$k" = "$first" ] && pass || fail "double against mpfr50: '$row', orbits part at '$first'"
both=$("$chatter" divergence --kappa 1.8 --r 0.8 -n 400 --precision double,quad | tail -2 | cut -d, -f3)
low=$(echo "$both" | head -1)
high=$(echo "$both" | tail -1)
{ [ "$high" = "none in 400" ] || [ "$high" -gt "$low" ]; } && pass || fail "quad parts before double: $both"

finish
