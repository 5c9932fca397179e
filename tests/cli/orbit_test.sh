#!/usr/bin/env bash
# orbit: the impact sequence, --summary, the accumulation policies.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# orbit: header and N + 1 rows; --summary one line.
rows=$("$chatter" orbit --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 100 | wc -l)
[ "$rows" -eq 102 ] && pass || fail "orbit rows: $rows"
"$chatter" orbit --kappa 1.8 --r 0.8 -n 100 | head -2 | tail -1 | grep -q '^0,0,1,0,start,0$' && pass || fail "orbit start row"
last=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 100 | tail -1 | cut -d, -f2,3)
lastevent=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 100 | tail -1 | cut -d, -f5)
sum=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 100 --summary)
[ "$(echo "$sum" | wc -l)" -eq 1 ] && pass || fail "summary lines: $sum"
[ "$sum" = "impacts=100 tau=${last%,*} w=${last#*,} event=$lastevent" ] && pass || fail "summary vs orbit: $sum / $last"
rest=$("$chatter" orbit --kappa 0.5 --r 0.8 --tau 0.3 --w 0 -n 10 --summary)
[ "$rest" = "impacts=0 tau=0.29999999999999999 w=0 event=rest" ] && pass || fail "rest: $rest"

# --zeno: the three policies at the first accumulation of the kappa = 1.8 orbit from (0, 1).
acc=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 2000 | grep -m1 ',accumulation,')
stuck=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 2000 --zeno stall | tail -1)
[ "$(echo "$acc" | cut -d, -f2)" = "$(echo "$stuck" | cut -d, -f2)" ] && echo "$stuck" | grep -q ',stuck,' && pass || fail "stall vs resolve: $acc / $stuck"
under=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 20000 --zeno underflow | grep -c ',accumulation,')
[ "$under" -ge 3 ] && pass || fail "underflow accumulations: $under"
expect_error "bad zeno" "" orbit --kappa 1.1 --r 0.8 -n 3 --zeno never

# CHATTER_SCALAR_ISA: both builds of the scalar map give the same orbit to the bit.
base=$(CHATTER_SCALAR_ISA=baseline "$chatter" orbit --kappa 1.8 --r 0.8 -n 3000 | md5sum)
wide=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 3000 | md5sum)
[ "$base" = "$wide" ] && pass || fail "CHATTER_SCALAR_ISA=baseline changes the orbit"
empty=$(CHATTER_SCALAR_ISA= "$chatter" orbit --kappa 1.8 --r 0.8 -n 3000 | md5sum)
[ "$empty" = "$wide" ] && pass || fail "an empty CHATTER_SCALAR_ISA is not the default"
CHATTER_SCALAR_ISA=avx9 expect_error_saying "bad CHATTER_SCALAR_ISA" "CHATTER_SCALAR_ISA='avx9' must be baseline or x86-64-v3" "" \
  orbit --kappa 1.8 --r 0.8 -n 3

finish
