#!/usr/bin/env bash
# accumulations: the accumulation points of one orbit per policy, as chatter orbit's rows show them.
set -u
. "$(dirname "$0")/harness.sh" "$1"

expect_error_saying "unknown policy" "'never' is not one of resolve, stall, underflow" "" accumulations --kappa 1.8 --r 0.8 -n 10 --zeno resolve,never
expect_error_saying "empty policy" "no empty part" "" accumulations --kappa 1.8 --r 0.8 -n 10 --zeno resolve,,stall
expect_error_saying "bad r" "--r '1.5'" "" accumulations --kappa 1.8 --r 1.5 -n 10
expect_error_saying "negative w" "--w '-1'" "" accumulations --kappa 1.8 --r 0.8 -n 10 --w -1
expect_error "no impacts" "" accumulations --kappa 1.8 --r 0.8 -n 0
expect_error "bad precision" "" accumulations --kappa 1.8 --r 0.8 -n 10 --precision float

out=$("$chatter" accumulations --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 3000)
[ "$(echo "$out" | head -1)" = "policy,impacts_computed,accumulations,first_tau_inf,final_event" ] &&
  [ "$(echo "$out" | cut -d, -f1 | tail -3 | tr '\n' ' ')" = "resolve stall underflow " ] && pass || fail "rows: $out"
# Each row as counted from the orbit chatter orbit writes under that policy.
for z in resolve stall underflow; do
  "$chatter" orbit --kappa 1.8 --r 0.8 --tau 0 --w 1 -n 3000 --zeno "$z" >"$tmp/o.csv"
  n=$(tail -1 "$tmp/o.csv" | cut -d, -f1)
  a=$(grep -c -e ',accumulation,' -e ',stuck,' "$tmp/o.csv")
  t=$(grep -m1 -e ',accumulation,' -e ',stuck,' "$tmp/o.csv" | cut -d, -f2)
  e=$(tail -1 "$tmp/o.csv" | cut -d, -f5)
  [ "$(echo "$out" | grep "^$z,")" = "$z,$n,$a,${t:-none},$e" ] && pass || fail "$z: $(echo "$out" | grep "^$z,") vs $z,$n,$a,$t,$e"
done
# The pure map stops at its first accumulation point, the one the exact motion passes first.
stall=$(echo "$out" | grep '^stall,')
resolve=$(echo "$out" | grep '^resolve,')
[ "$(echo "$stall" | cut -d, -f3,5)" = "1,stuck" ] && [ "$(echo "$stall" | cut -d, -f4)" = "$(echo "$resolve" | cut -d, -f4)" ] &&
  pass || fail "stall vs resolve: $stall / $resolve"
# Below lift-off (kappa <= 1) the ball that has chattered to rest stays there.
low=$("$chatter" accumulations --kappa 0.5 --r 0.8 --tau 0 --w 1 -n 1000 --zeno resolve | tail -1)
[[ "$low" =~ ^resolve,[0-9]+,1,[-0-9.e]+,rest$ ]] && pass || fail "kappa 0.5: $low"

finish
