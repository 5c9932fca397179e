#!/usr/bin/env bash
# The command-line contract: outputs, and the bad-input rule (one 'error:' line
# on standard error, exit status 2, nothing on standard output).
set -u
. "$(dirname "$0")/harness.sh" "$1"

# expect_error "description" "stdin" args...
expect_error() {
  local what=$1 input=$2
  shift 2
  printf '%b' "$input" | "$chatter" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -ne 2 ]; then fail "$what: exit $rc, expected 2"; return; fi
  if [ -s "$tmp/out" ]; then fail "$what: wrote to stdout: $(head -c 200 "$tmp/out")"; return; fi
  if [ "$lines" -ne 1 ] || ! grep -q '^error: ' "$tmp/err"; then fail "$what: stderr is not one error line: $(cat "$tmp/err")"; return; fi
  pass
}

expect_error "nan kappa" "0,1\n" map --kappa nan --r 0.8
expect_error "inf kappa" "0,1\n" map --kappa inf --r 0.8
expect_error "negative kappa" "0,1\n" map --kappa -1 --r 0.8
expect_error "r = 1" "0,1\n" map --kappa 1.1 --r 1
expect_error "r = 0" "0,1\n" map --kappa 1.1 --r 0
expect_error "r nan" "0,1\n" map --kappa 1.1 --r nan
expect_error "negative w" "0,-1\n" map --kappa 1.1 --r 0.8
expect_error "nan tau" "nan,1\n" map --kappa 1.1 --r 0.8
expect_error "inf w" "0,inf\n" map --kappa 1.1 --r 0.8
expect_error "malformed line after good ones" "0,1\n0.5,1\n0.5;1\n" map --kappa 1.1 --r 0.8
expect_error "three fields" "0,1,2\n" map --kappa 1.1 --r 0.8
expect_error "header not first" "0,1\ntau,w\n" map --kappa 1.1 --r 0.8
expect_error "unknown option" "0,1\n" map --kappa 1.1 --r 0.8 --bogus
expect_error "unknown precision" "0,1\n" map --kappa 1.1 --r 0.8 --precision float
expect_error "missing r" "0,1\n" map --kappa 1.1
expect_error "no subcommand" ""
expect_error "orbit nan w" "" orbit --kappa 1.1 --r 0.8 --w nan -n 3
expect_error "orbit negative w" "" orbit --kappa 1.1 --r 0.8 --w -0.5 -n 3
expect_error "orbit n = 0" "" orbit --kappa 1.1 --r 0.8 -n 0
expect_error "orbit n not a number" "" orbit --kappa 1.1 --r 0.8 -n many
expect_error "orbit bad tau" "" orbit --kappa 1.1 --r 0.8 --tau 1e999 -n 3
expect_error "quad range" "0,1e99999\n" map --kappa 1.1 --r 0.8 --precision quad
expect_error "grid N beyond 1e9" "" return-number --r 0.8 --kappa 1.1:2:9999999999
expect_error "return-number grid beyond its limit" "" return-number --r 0.8 --kappa 1.1:2:1000001

# The error line names the value and the rule.
printf '0,1\n0.5,-2\n' | "$chatter" map --kappa 1.1 --r 0.8 2>"$tmp/err" >/dev/null
grep -q "line 2" "$tmp/err" && grep -q -- "-2" "$tmp/err" && grep -q ">= 0" "$tmp/err" && pass || fail "error names line, value, rule: $(cat "$tmp/err")"
"$chatter" map --kappa 1.1 --r 1.5 </dev/null 2>"$tmp/err" >/dev/null
grep -q "1.5" "$tmp/err" && grep -q "(0, 1)" "$tmp/err" && pass || fail "r rule: $(cat "$tmp/err")"

# map: header, 17 significant digits, events.
out=$(printf 'tau,w\n0,1\n0.3,0\n' | "$chatter" map --kappa 1.1 --r 0.8)
[ "$(echo "$out" | head -1)" = "tau,w,tau_next,w_next,event" ] && pass || fail "map header: $out"
[ "$(echo "$out" | sed -n 2p)" = "0,1,0.59658749477223705,0.66474650963274273,flight" ] && pass || fail "map row: $out"
echo "$out" | sed -n 3p | grep -q ',stick$' && pass || fail "stick event: $out"

# map --inverse undoes map (to the printed digits).
fwd=$(printf '0.2,1.5\n' | "$chatter" map --kappa 1.8 --r 0.8 | sed -n 2p | cut -d, -f3,4)
back=$(echo "$fwd" | "$chatter" map --kappa 1.8 --r 0.8 --inverse | sed -n 2p | cut -d, -f3,4)
python3 -c "import sys; a,b=map(float,'$back'.split(',')); sys.exit(0 if abs(a-0.2)<1e-13 and abs(b-1.5)<1e-13 else 1)" && pass || fail "inverse: $back"

# Higher precisions print more digits and parse the text at that precision.
q=$(printf '0.1,1\n' | "$chatter" map --kappa 1.1 --r 0.8 --precision quad | sed -n 2p | cut -d, -f1)
[ "$q" = "0.100000000000000000000000000000000005" ] && pass || fail "quad parses text: $q"
m=$(printf '0,1\n' | "$chatter" map --kappa 1.1 --r 0.8 --precision mpfr50 | sed -n 2p | cut -d, -f3)
case "$m" in 0.596587494772237059736002563519158134474985425943*) pass ;; *) fail "mpfr50 digits: $m" ;; esac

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

# simulate: bad input, files written whole or not at all, summaries.
expect_error "simulate t-end 0" "" simulate --kappa 1.4 --r 0.8 --t-end 0
expect_error "simulate negative x0" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --x0 -1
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
a1=$("$chatter" simulate --amplitude 0.0054936 --g 9.81 --omega 50 --r 0.8 --t-end 30 --summary)
a2=$("$chatter" simulate --kappa 1.4 --r 0.8 --t-end 30 --summary)
[ "$a1" = "$a2" ] && pass || fail "amplitude 0.0054936 m at 50 rad/s is kappa 1.4: $a1 / $a2"

# bifurcation: grids, limits, thread-count independence.
expect_error "bifurcation reversed range" "" bifurcation --kappa 2:1:10 --r 0.8
expect_error "bifurcation N = 0" "" bifurcation --kappa 1:2:0 --r 0.8
expect_error "bifurcation malformed grid" "" bifurcation --kappa 1:2 --r 0.8
expect_error "bifurcation negative kappa" "" bifurcation --kappa -1:2:10 --r 0.8
expect_error "bifurcation record 0" "" bifurcation --kappa 1:2:10 --r 0.8 --record 0
expect_error "bifurcation too many points" "" bifurcation --kappa 1:2:100000 --r 0.8 --ics 1000 --record 10
expect_error "bifurcation unwritable" "" bifurcation --kappa 1:2:3 --r 0.8 --out /nonexistent/x.csv
expect_error "bifurcation bad r" "" bifurcation --kappa 1:2:3 --r 1.2
expect_error "bifurcation negative seed" "" bifurcation --kappa 1:2:3 --r 0.8 --seed -1
expect_error "bifurcation bad plot" "" bifurcation --kappa 1:2:3 --r 0.8 --plot x.jpg
b1=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 --threads 1 | md5sum)
b2=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 --threads 2 | md5sum)
[ "$b1" = "$b2" ] && pass || fail "bifurcation depends on the thread count"
rows=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 | wc -l)
[ "$rows" -eq 601 ] && pass || fail "bifurcation rows: $rows"

h5=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 --out "$tmp/d.h5")
[ -z "$h5" ] && [ "$(head -c 4 "$tmp/d.h5" | od -An -c | tr -d ' ')" = "211HDF" ] && pass || fail "bifurcation .h5 output"

# periodic: the table and the orbits.
expect_error "periodic bad r" "" periodic --r 0
expect_error "periodic n-max 0" "" periodic --r 0.8 --n-max 0
expect_error "periodic bad kappa" "" periodic --r 0.8 --kappa nan
t=$("$chatter" periodic --r 0.8 --n-max 2 | sed -n 2p)
[ "$t" = "1,0.34906585039886584,1.070836468247907,0.88888888888888895" ] && pass || fail "periodic table: $t"
"$chatter" periodic --r 0.8 --kappa 1.0 --n-max 1 | grep -q '^1,lower,.*,1,1,' && pass || fail "stable lower branch at kappa 1"

expect_error "periodic orbit without from" "" periodic --r 0.8 --kappa 1.09 --orbit 2:2
expect_error "periodic orbit malformed" "" periodic --r 0.8 --kappa 1.09 --orbit 2 --from 0.7,0.9
expect_error "periodic orbit p = 0" "" periodic --r 0.8 --kappa 1.09 --orbit 0:2 --from 0.7,0.9
expect_error "simulate t0 nan" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --t0 nan
p2=$("$chatter" periodic --r 0.8 --kappa 1.0908 --orbit 2:2 --from 0.745,0.879 | tail -1)
[ "$(echo "$p2" | cut -d, -f1 | cut -c1-8)" = "0.744877" ] && pass || fail "period-2 orbit: $p2"

# Figures: created, non-trivial, and PNG.
"$chatter" bifurcation --kappa 0.5:2:60 --r 0.8 --transient 300 --record 10 --ics 5 --plot "$tmp/d.png" >/dev/null
"$chatter" simulate --kappa 1.4 --r 0.8 --t-end 20 --plot "$tmp/s.svg" --summary >/dev/null
"$chatter" orbit --kappa 1.8 --r 0.8 -n 500 --plot "$tmp/o.png" --summary >/dev/null
"$chatter" periodic --r 0.8 --plot "$tmp/p.png" >/dev/null
printf '0,1\n0.3,0.5\n0.6,2\n' | "$chatter" map --kappa 1.4 --r 0.8 --plot "$tmp/m.png" >/dev/null
for f in d.png o.png p.png m.png; do
  [ "$(head -c 4 "$tmp/$f" | od -An -c | tr -d ' ')" = "211PNG" ] && [ "$(wc -c <"$tmp/$f")" -gt 10000 ] && pass || fail "figure $f"
done
grep -q '<svg' "$tmp/s.svg" && [ "$(wc -c <"$tmp/s.svg")" -gt 10000 ] && pass || fail "figure s.svg"
expect_error "periodic plot with kappa" "" periodic --r 0.8 --kappa 1.0 --plot "$tmp/x.png"

# lambda: the fixed point, the parabola, the table.
expect_error "lambda bad r" "" lambda --r 1
expect_error "lambda kappa below one" "" lambda --r 0.8 --kappa 0.9
expect_error "lambda table 0" "" lambda --r 0.8 --table 0
l=$("$chatter" lambda --r 0.8 | tail -1 | cut -d, -f2)
awk -v l="$l" 'BEGIN { t = 1.5 - sqrt(2.25 - 3 * l); f = -0.8 * (1 - (1 - l) / ((1 - t) * (1 - t))); exit !(l > 0 && l < 2/3 && (f - l < 1e-12) && (l - f < 1e-12)) }' && pass || fail "lambda_inf $l"
[ "$("$chatter" lambda --r 0.8 --table 10 | wc -l)" -eq 11 ] && pass || fail "lambda table"
"$chatter" lambda --r 0.8 --plot "$tmp/l.png" >/dev/null && [ "$(wc -c <"$tmp/l.png")" -gt 10000 ] && pass || fail "lambda plot"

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

# icr: the border, membership by border and by dynamics, pre-images, bad input.
expect_error "icr below kappa_hat" "" icr --kappa 1.1 --r 0.8 --levels 40
expect_error "icr test and preimages" "0,0.1\n" icr --kappa 1.4 --r 0.8 --test --preimages 1
expect_error "icr grid" "" icr --kappa 1.4 --r 0.8 --preimages 1 --grid 10
expect_error "icr bad state" "0,-1\n" icr --kappa 1.4 --r 0.8 --test
"$chatter" icr --kappa 1.4 --r 0.8 >"$tmp/icr.csv" 2>"$tmp/icr.err" && grep -q "tau_C = -0.2503" "$tmp/icr.err" && [ "$(head -1 "$tmp/icr.csv")" = "tau,phase,w" ] && pass || fail "icr border: $(cat "$tmp/icr.err")"
printf 'tau,w\n0.1,0.05\n0.1,0.5\n0.3,0.05\n' | "$chatter" icr --kappa 1.4 --r 0.8 --test 2>/dev/null >"$tmp/icr-test.csv"
[ "$(cut -d, -f3,4 "$tmp/icr-test.csv" | tr '\n' ' ')" = "border,dynamic 1,1 0,0 1,1 " ] && pass || fail "icr test: $(cat "$tmp/icr-test.csv")"
"$chatter" icr --kappa 1.4 --r 0.8 --preimages 1 --grid 40x20 --plot "$tmp/icr.png" 2>/dev/null >"$tmp/icr-grid.csv" && [ "$(wc -l <"$tmp/icr-grid.csv")" -eq 801 ] && [ "$(wc -c <"$tmp/icr.png")" -gt 10000 ] && pass || fail "icr grid"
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
# --help works and exits 0.
"$chatter" map --help >/dev/null && pass || fail "map --help"

finish
