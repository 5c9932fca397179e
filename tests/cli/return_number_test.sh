#!/usr/bin/env bash
# return-number and threshold in floating point: values, limits, bad input.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# ---- return-number and threshold ----
expect_error "return-number kappa 1" "" return-number --r 0.8 --kappa 1
expect_error "return-number grid from 1" "" return-number --r 0.8 --kappa 1:1.5:3
expect_error "return-number bad grid" "" return-number --r 0.8 --kappa 1.3:1.2:3
expect_error "return-number kappa nan" "" return-number --r 0.8 --kappa nan
expect_error "return-number r 1" "" return-number --r 1 --kappa 1.4
expect_error "return-number one precision" "" return-number --r 0.8 --kappa 1.4 --precision double
expect_error "return-number high not higher" "" return-number --r 0.8 --kappa 1.4 --precision quad,double
expect_error "return-number high too few digits" "" return-number --r 0.8 --kappa 1.4 --precision quad,mpfr:25
expect_error "return-number mpfr digits" "" return-number --r 0.8 --kappa 1.4 --precision double,mpfr:x
expect_error "return-number unknown precision" "" return-number --r 0.8 --kappa 1.4 --precision double,float
expect_error "return-number negative max" "" return-number --r 0.8 --kappa 1.4 --max-impacts -1
expect_error "return-number bad plot" "" return-number --r 0.8 --kappa 1.4 --plot "$tmp/x.jpg"
expect_error "return-number unwritable out" "" return-number --r 0.8 --kappa 1.4 --out /nonexistent/dir/x.csv
"$chatter" return-number --r 0.8 --kappa 1.4:1.5:3 --precision double,quad --out /nonexistent/x.csv 2>/dev/null
[ ! -e /nonexistent/x.csv ] && pass || fail "no partial output"
"$chatter" return-number --r 0.8 --kappa 1.4 --precision double,mpfr:25 2>"$tmp/err" >/dev/null
grep -q "mpfr:25" "$tmp/err" || grep -q "HIGH" "$tmp/err" && pass || fail "precision error names the value: $(cat "$tmp/err")"
# kappa = 1.4 (r = 0.8): R = 43 and period 15 in quad, confirmed by 60 digits; double finds R = 43 but
# its orbit parts from quad's, so it is not converged.
rn=$("$chatter" return-number --r 0.8 --kappa 1.4 --precision quad,mpfr:60 2>"$tmp/err" | tail -1)
[ "$(echo "$rn" | cut -d, -f2,3,4,6,7,8)" = "43,returned,1,15,43,returned" ] && pass || fail "return-number quad,mpfr:60 at 1.4: $rn"
grep -q "converged in quad,mpfr:60: 1 (100.0%)" "$tmp/err" && pass || fail "return-number summary: $(cat "$tmp/err")"
rn=$("$chatter" return-number --r 0.8 --kappa 1.4 2>/dev/null | tail -1)
[ "$(echo "$rn" | cut -d, -f2,3,4,8)" = "43,returned,0,stopped" ] && pass || fail "return-number double,quad at 1.4: $rn"

# Near r = 1 kappa_hat comes close to 1, below the scan's start; nearer still, no kappa is decided.
t=$("$chatter" threshold --r 0.99 --precision double | tail -1)
[ "$(echo "$t" | cut -d, -f2 | cut -c1-8)" = "1.015495" ] && pass || fail "threshold below the scan's start: $t"
expect_error_saying "threshold r near 1" "^error: --r '0.9999999999999999': .*kappa = 1.0000.* is undecided" "" \
  threshold --r 0.9999999999999999 --precision double
expect_error_saying "threshold grid point near 1" "--r '0.98:0.9999999999999999:3' at r = 0.9999999999999999: " "" \
  threshold --r 0.98:0.9999999999999999:3 --precision double

# --part K/M: the blocks' rows, joined in order under one header, are the whole sweep's output.
parts_join() {  # parts_join args...: the three blocks of a sweep, joined
  local k
  for k in 1 2 3; do "$chatter" "$@" --part "$k/3" >"$tmp/p$k" 2>/dev/null; done
  cat "$tmp/p1"
  tail -n +2 "$tmp/p2"
  tail -n +2 "$tmp/p3"
}
for args in "return-number --kappa 1.3:1.5:8 --r 0.8" "return-number --kappa 1.3:1.5:5 --r 0.8 --precision auto --max-impacts 400" \
  "threshold --r 0.6:0.9:5" "threshold --r 0.7:0.9:4 --precision auto --digits 12"; do
  # shellcheck disable=SC2086
  if [ "$(parts_join $args)" = "$("$chatter" $args 2>/dev/null)" ]; then pass; else fail "--part blocks of '$args' differ from the whole"; fi
done
[ "$("$chatter" return-number --kappa 1.3:1.5:8 --r 0.8 --part 1/1 2>/dev/null)" = "$("$chatter" return-number --kappa 1.3:1.5:8 --r 0.8 2>/dev/null)" ] &&
  pass || fail "--part 1/1 is the whole sweep"
expect_error_saying "part beyond the blocks" "--part: '4' is not a whole number from 1 to 3" "" return-number --kappa 1.3:1.5:3 --r 0.8 --part 4/3
expect_error_saying "more blocks than values" "--part '1/5': 5 blocks of 3 kappa values" "" return-number --kappa 1.3:1.5:3 --r 0.8 --part 1/5
expect_error_saying "part without a slash" "--part 'x': expected K/M" "" threshold --r 0.6:0.9:3 --part x
expect_error_saying "part zero" "--part: '0' is not a whole number" "" threshold --r 0.6:0.9:3 --part 0/3
expect_error_saying "part with a figure" "--plot '$tmp/x.png': draws the whole sweep" "" return-number --kappa 1.3:1.5:3 --r 0.8 --part 1/3 --plot "$tmp/x.png"
expect_error_saying "part of a proven sweep with a figure" "draws the whole sweep" "" threshold --r 0.6:0.9:3 --precision auto --part 2/3 --plot "$tmp/x.png"

finish
