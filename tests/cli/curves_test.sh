#!/usr/bin/env bash
# manifold and discontinuity: the curves, their figures, bad input.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# manifold and discontinuity: the curves, their figures, bad input.
expect_error "manifold kappa 1" "" manifold --kappa 1 --r 0.8
expect_error "manifold levels 0" "" manifold --kappa 1.4 --r 0.8 --levels 0
expect_error "manifold seed distance" "" manifold --kappa 1.4 --r 0.8 --seed-distance 0
expect_error "manifold w-max" "" manifold --kappa 1.4 --r 0.8 --w-max -1
expect_error "manifold step" "" manifold --kappa 1.4 --r 0.8 --step 1
expect_error "manifold w-max nan" "" manifold --kappa 1.4 --r 0.8 --w-max nan
expect_error "manifold step nan" "" manifold --kappa 1.4 --r 0.8 --step nan
expect_error "manifold phase-from inf" "" manifold --kappa 1.4 --r 0.8 --phase-from inf
expect_error "discontinuity w-min nan" "" discontinuity --kappa 2 --r 0.8 --w-min nan
expect_error "icr w-max nan" "" icr --kappa 1.4 --r 0.8 --w-max nan
expect_error "icr grid nan" "" icr --kappa 1.4 --r 0.8 --preimages 1 --grid nanx3
expect_error "manifold plot extension" "" manifold --kappa 1.4 --r 0.8 --plot "$tmp/m.pdf"
[ ! -e "$tmp/m.pdf" ] && pass || fail "manifold wrote a figure on bad input"
"$chatter" manifold --kappa 1.4 --r 0.8 --levels 52 --plot "$tmp/m.png" >"$tmp/m.csv" 2>"$tmp/m.err" && pass || fail "manifold run"
[ "$(head -1 "$tmp/m.csv")" = "branch,sigma,level,tau,phase,w" ] && pass || fail "manifold header"
# Branch 0 runs from (tau_D, 0) back to the zero-velocity line in the previous lift-off phase.
awk -F, 'NR > 1 && $1 == 0 { last = $0; n++ } END { split(last, f, ","); exit !(n > 500 && f[6] < 1e-5 && f[4] < 0 && f[5] > 0.6266 && f[5] < 0.8734) }' "$tmp/m.csv" && pass || fail "manifold border"
grep -q "discontinuities" "$tmp/m.err" && [ "$(wc -c <"$tmp/m.png")" -gt 10000 ] && pass || fail "manifold summary and plot"
expect_error "discontinuity k 0" "" discontinuity --kappa 1.25 --r 0.8 --k 0
expect_error "discontinuity sets" "" discontinuity --kappa 1.25 --r 0.8 --sets X
expect_error "discontinuity kappa below one" "" discontinuity --kappa 0.9 --r 0.8
expect_error "discontinuity phase span" "" discontinuity --kappa 2 --r 0.8 --k 2 --phase-span 2
expect_error "discontinuity w-min above w-max" "" discontinuity --kappa 2 --r 0.8 --k 2 --w-min 2 --w-max 1
expect_error "discontinuity k-f without F" "" discontinuity --kappa 2 --r 0.8 --k 2 --sets B --k-f 1
"$chatter" discontinuity --kappa 2 --r 0.8 --k 4 --k-f 1 --w-max 2 --crossings "$tmp/h2.csv" 2>/dev/null | awk -F, 'NR > 1 { s[$1 "," $2] = 1 } END { exit !(("F,1" in s) && !("F,2" in s) && ("B,4" in s)) }' && pass || fail "discontinuity --k-f"
# H_1 = B^1 n F^1 at kappa = 2 (Fig. 15): one crossing, at (0.2734, 0.8079).
awk -F, '$1 == 1 && $2 == 1 { n++; if ($3 > 0.273 && $3 < 0.2738 && $4 > 0.807 && $4 < 0.8085) ok = 1 } END { exit !(n == 1 && ok) }' "$tmp/h2.csv" && pass || fail "H_1: $(grep '^1,1,' "$tmp/h2.csv")"
"$chatter" discontinuity --kappa 1.2 --r 0.8 --k 10 --crossings "$tmp/h12.csv" >"$tmp/d12.csv" 2>/dev/null && pass || fail "discontinuity 1.2"
[ "$(wc -l <"$tmp/h12.csv")" -eq 1 ] && pass || fail "B and F cross below kappa_hat: $(wc -l <"$tmp/h12.csv")"
"$chatter" discontinuity --kappa 1.25 --r 0.8 --k 10 --crossings "$tmp/h.csv" --plot "$tmp/d.png" >"$tmp/d.csv" 2>/dev/null && pass || fail "discontinuity 1.25"
[ "$(wc -l <"$tmp/h.csv")" -gt 10 ] && [ "$(head -1 "$tmp/h.csv")" = "b_k,f_k,phase,w,s_b,s_f" ] && pass || fail "crossings above kappa_hat"
[ "$(cut -d, -f1 "$tmp/d.csv" | sort -u | tr '\n' ' ')" = "B F set " ] && pass || fail "discontinuity sets column"
"$chatter" discontinuity --kappa 1.25 --r 0.8 --k 10 --threads 1 2>/dev/null | cmp -s - "$tmp/d.csv" && pass || fail "discontinuity depends on threads"

expect_error_saying "manifold seed distance subnormal" "--seed-distance '1e-320': must lie in \\[2^-501 (about 1.5e-151), 0.1\\] at --precision double" "" \
  manifold --kappa 1.8 --r 0.8 --seed-distance 1e-320
expect_error_saying "manifold seed distance in quad" "2^-8181 (about" "" manifold --kappa 1.8 --r 0.8 --seed-distance 1e-2500 --precision quad

finish
