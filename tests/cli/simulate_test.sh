#!/usr/bin/env bash
# simulate: the motion in time, its files and summaries.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# simulate: bad input, files written whole or not at all, summaries.
expect_error "simulate t-end 0" "" simulate --kappa 1.4 --r 0.8 --t-end 0
expect_error "simulate negative x0" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --x0 -1
expect_error_saying "simulate x0 negative as typed" "--x0 '-1e-400'" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --x0 -1e-400
expect_error "simulate h nan" "" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 5 --h nan
expect_error "simulate h negative" "" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 5 --h -1e-3
expect_error "simulate too many steps" "" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 1e9 --h 1e-9
expect_error "simulate unknown method" "" simulate --method rk4 --kappa 1.4 --r 0.8 --t-end 5
expect_error "simulate g without omega" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --g 9.81
expect_error "simulate unwritable out" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --out /nonexistent/dir/x.csv
expect_error "simulate samples 0" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --samples 0
echo keep >"$tmp/mine.csv"
"$chatter" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 5 --h nan --out "$tmp/mine.csv" 2>/dev/null
[ "$(cat "$tmp/mine.csv")" = "keep" ] && pass || fail "bad input must leave an existing --out file alone"
ls "$tmp" | grep -q part && fail "temporary file left behind" || pass
"$chatter" simulate --kappa 1.4 --r 0.8 --t-end 50 --samples 100 --out "$tmp/series.csv" --impacts "$tmp/impacts.csv" >"$tmp/stdout"
[ ! -s "$tmp/stdout" ] && [ "$(wc -l <"$tmp/series.csv")" -eq 102 ] && head -1 "$tmp/impacts.csv" | grep -q '^n,tau,w,event,detail$' \
  && grep -q ',accumulation,' "$tmp/impacts.csv" && pass || fail "simulate files: $(head -3 "$tmp/series.csv")"
s1=$("$chatter" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 10 --h 1e-3 --summary)
"$chatter" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 10 --h 1e-3 --impacts "$tmp/mi.csv" --summary >/dev/null
n_imp=$(grep -c ',impact,' "$tmp/mi.csv")
n_con=$(grep -c ',contact,' "$tmp/mi.csv")
[ "$s1" = "steps=10000 impacts=$n_imp contact_phases=$n_con" ] && pass || fail "moreau summary: $s1 vs $n_imp $n_con"
"$chatter" simulate --kappa 1.4 --r 0.8 --t-end 2 --samples 4 --g 9.81 --omega 50 | head -1 | grep -q 't_s,gap_m,velocity_m_s,table_m,ball_m' && pass || fail "dimensional columns"

expect_error "simulate kappa and amplitude" "" simulate --kappa 1.4 --amplitude 0.01 --g 9.81 --omega 50 --r 0.8 --t-end 5
expect_error "simulate amplitude without omega" "" simulate --amplitude 0.01 --g 9.81 --r 0.8 --t-end 5
# Up to the first chattering episode (t = 10): from there the count of impacts before an
# accumulation point depends on the last bits of kappa, and 0.0054936 * 50^2 / 9.81 is 1.4 only
# to 15 digits.
a1=$("$chatter" simulate --amplitude 0.0054936 --g 9.81 --omega 50 --r 0.8 --t-end 10 --summary)
a2=$("$chatter" simulate --kappa 1.4 --r 0.8 --t-end 10 --summary)
[ "$a1" = "$a2" ] && pass || fail "amplitude 0.0054936 m at 50 rad/s is kappa 1.4: $a1 / $a2"

# --intervals: the times between the accumulation points or contact phases of the --impacts file.
"$chatter" simulate --kappa 1.4 --r 0.8 --t-end 200 --impacts "$tmp/ei.csv" --summary >/dev/null
iv=$("$chatter" simulate --kappa 1.4 --r 0.8 --t-end 200 --intervals)
n_acc=$(grep -c ',accumulation,' "$tmp/ei.csv")
[ "$(echo "$iv" | head -1)" = "events,distinct_intervals,intervals" ] && [ "$(echo "$iv" | tail -1 | cut -d, -f1)" = "$n_acc" ] &&
  pass || fail "event intervals: $iv vs $n_acc accumulations"
# The exact motion at kappa = 1.4 is periodic with repeated chattering: one interval, an integer number of periods.
[[ "$(echo "$iv" | tail -1)" =~ ^[0-9]+,1,[0-9]+\.0x[0-9]+$ ]] && pass || fail "one integer interval: $iv"
"$chatter" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 2000 --h 1.23e-4 --impacts "$tmp/mc.csv" --summary >/dev/null
mv=$("$chatter" simulate --method moreau --kappa 1.4 --r 0.8 --t-end 2000 --h 1.23e-4 --intervals | tail -1)
grep ',contact,' "$tmp/mc.csv" | cut -d, -f2 | awk 'NR > 1 { printf "%.1f\n", $1 - p } { p = $1 }' | sort -n | uniq -c >"$tmp/mh"
expected="$(grep -c ',contact,' "$tmp/mc.csv"),$(wc -l <"$tmp/mh"),$(awk '{ printf "%s%sx%s", (NR > 1 ? " " : ""), $2, $1 }' "$tmp/mh")"
[ "$(echo "$mv" | cut -d, -f2)" -gt 1 ] && [ "$mv" = "$expected" ] && pass || fail "moreau intervals: '$mv', from the impacts file '$expected'"
expect_error "intervals with summary" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --intervals --summary

finish
