#!/usr/bin/env bash
# return-number, threshold and orbit with --precision auto: proven on balls.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# ---- return-number --precision auto: proven on balls ----
expect_error "return-number auto max-digits low" "" return-number --r 0.8 --kappa 1.4 --precision auto --max-digits 10
expect_error "return-number auto max-digits huge" "" return-number --r 0.8 --kappa 1.4 --precision auto --max-digits 1000000
expect_error "return-number max-digits without auto" "" return-number --r 0.8 --kappa 1.4 --max-digits 100
expect_error "return-number auto kappa 1" "" return-number --r 0.8 --kappa 1 --precision auto
expect_error "return-number auto r nan" "" return-number --r nan --kappa 1.4 --precision auto
expect_error "return-number auto r just below 1 is fine, r 1 is not" "" return-number --r 1.0 --kappa 1.4 --precision auto
rn=$("$chatter" return-number --r 0.8 --kappa 1.4 --precision auto 2>"$tmp/err" | tail -1)
[ "$(echo "$rn" | cut -d, -f1-4,8)" = "1.4,43,returned,1,15" ] && pass || fail "return-number auto at 1.4: $rn"
grep -q "1 proven (100.0%)" "$tmp/err" && pass || fail "return-number auto summary: $(cat "$tmp/err")"
rn=$("$chatter" return-number --r 0.8 --kappa 1.4 --precision auto --max-digits 20 2>/dev/null | tail -1)
[ "$(echo "$rn" | cut -d, -f2-5)" = ",undecided,0,20" ] && pass || fail "return-number auto too few digits: $rn"
# Below kappa_hat the detachment trajectory chatters at once: R = 0, period 1.
rn=$("$chatter" return-number --r 0.8 --kappa 1.1:1.2:3 2>/dev/null)
[ "$(echo "$rn" | head -1)" = "kappa,R,status,converged,tau_inf,period,R_high,status_high,agreed" ] && pass || fail "return-number header"
[ "$(echo "$rn" | tail -n +2 | cut -d, -f2,3,4,6 | sort -u)" = "0,returned,1,1" ] && pass || fail "return-number below kappa_hat: $rn"
# R_max: R = 43 is no return with --max-impacts 42.
"$chatter" return-number --r 0.8 --kappa 1.4 --precision quad,mpfr:40 --max-impacts 42 2>/dev/null | tail -1 | grep -q ',no-return,1,' && pass || fail "return-number R_max"
"$chatter" return-number --r 0.8 --kappa 1.3:1.6:40 --threads 1 >"$tmp/rn1.csv" 2>/dev/null
"$chatter" return-number --r 0.8 --kappa 1.3:1.6:40 --threads 2 --out "$tmp/rn2.csv" --plot "$tmp/rn.png" 2>/dev/null
cmp -s "$tmp/rn1.csv" "$tmp/rn2.csv" && pass || fail "return-number depends on threads"
[ "$(head -c 4 "$tmp/rn.png" | od -An -c | tr -d ' ')" = "211PNG" ] && [ "$(wc -c <"$tmp/rn.png")" -gt 10000 ] && pass || fail "return-number plot"

expect_error "threshold r 0" "" threshold --r 0
expect_error "threshold r grid to 1" "" threshold --r 0.5:1:3
expect_error "threshold bad precision" "" threshold --r 0.8 --precision mpfr:5
expect_error "threshold too many digits" "" threshold --r 0.8 --precision double --digits 30
expect_error "threshold plot single r" "" threshold --r 0.8 --plot "$tmp/t.png"
# kappa_hat(0.8) = 1.22346899414044076310622446880677783... (mpfr50 and mpfr:60, r the decimal 0.8).
t=$("$chatter" threshold --r 0.8 --digits 12 | tail -1)
[ "$(echo "$t" | cut -d, -f2 | cut -c1-13)" = "1.22346899414" ] && [ "$(echo "$t" | cut -d, -f3)" -ge 12 ] && pass || fail "threshold 12 digits: $t"
t=$("$chatter" threshold --r 0.8 | tail -1 | cut -d, -f2)
[ "$(echo "$t" | cut -c1-32)" = "1.223468994140440763106224468806" ] && pass || fail "threshold quad: $t"
t=$("$chatter" threshold --r 0.8 --precision double | tail -1 | cut -d, -f2)
[ "$t" = "1.2234689941404" ] && pass || fail "threshold double: $t"
[ "$("$chatter" threshold --r 0.3:0.9:4 --digits 8 --plot "$tmp/t.png" | wc -l)" -eq 5 ] && [ "$(wc -c <"$tmp/t.png")" -gt 10000 ] && pass || fail "threshold curve"

expect_error "return-number auto huge grid" "" return-number --r 0.8 --kappa 1.25:2:999999999 --precision auto
# ---- threshold --precision auto: kappa_hat enclosed on balls ----
expect_error "threshold auto max-digits low" "" threshold --r 0.8 --precision auto --max-digits 5
expect_error "threshold max-digits without auto" "" threshold --r 0.8 --max-digits 100
expect_error "threshold auto digits above ceiling" "" threshold --r 0.8 --precision auto --digits 100 --max-digits 50
expect_error "threshold auto r nan" "" threshold --r nan --precision auto
expect_error "threshold auto r 1" "" threshold --r 1 --precision auto
expect_error "threshold auto r grid to 1" "" threshold --r 0.5:1:3 --precision auto
expect_error "threshold auto plot single r" "" threshold --r 0.8 --precision auto --plot "$tmp/t.png"
t=$("$chatter" threshold --r 0.8 --precision auto --digits 20 | tail -1)
[ "$(echo "$t" | cut -d, -f2 | cut -c1-21)" = "1.2234689941404407631" ] && [ "$(echo "$t" | cut -d, -f7)" = "1" ] && pass || fail "threshold auto: $t"
# ---- orbit --precision auto: every printed digit proven ----
expect_error "orbit auto underflow" "" orbit --kappa 1.8 --r 0.8 -n 5 --precision auto --zeno underflow
expect_error "orbit auto too many impacts" "" orbit --kappa 1.8 --r 0.8 -n 200000 --precision auto
expect_error "orbit max-digits without auto" "" orbit --kappa 1.8 --r 0.8 -n 5 --max-digits 100
expect_error "orbit auto tau nan" "" orbit --kappa 1.8 --r 0.8 -n 5 --precision auto --tau nan
expect_error "orbit auto w negative" "" orbit --kappa 1.8 --r 0.8 -n 5 --precision auto --w -1
expect_error "orbit auto r 1" "" orbit --kappa 1.8 --r 1 -n 5 --precision auto
# The first impact from (0, 1) at kappa = 1.8 against the 50-digit MPFR map (0.467105010192853848443211...).
o=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 3 --precision auto | sed -n 3p)
[ "$(echo "$o" | cut -d, -f2 | cut -c1-24)" = "0.4671050101928538484432" ] && [ "$(echo "$o" | cut -d, -f8)" = "flight" ] && pass || fail "orbit auto: $o"
o=$("$chatter" orbit --kappa 1.8 --r 0.8 -n 100 --precision auto --summary)
echo "$o" | grep -q "impacts=100 .* proven=1" && pass || fail "orbit auto summary: $o"

finish
