#!/usr/bin/env bash
# Output that cannot be written is an error, never a silent success: every subcommand that writes
# to standard output, pointed at a full device (/dev/full), exits 2, and its standard error ends
# in the one 'error:' line, which says what failed (a summary line may come before it).
set -u
. "$(dirname "$0")/harness.sh" "$1"

# full "description" "stdin" args...
full() {
  local what=$1 input=$2
  shift 2
  printf '%b' "$input" | "$chatter" "$@" >/dev/full 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then
    fail "$what: exit $rc on a full standard output, expected 2"
  elif [ "$(grep -c '^error: ' "$tmp/err")" -ne 1 ] || ! tail -1 "$tmp/err" | grep -q '^error: .*standard output'; then
    fail "$what: stderr does not end in one error line naming standard output: $(cat "$tmp/err")"
  else
    pass
  fi
}

[ -w /dev/full ] || { echo "no /dev/full here: skipped"; exit 0; }

full "map" "0,1\n" map --kappa 1.1 --r 0.8
full "orbit" "" orbit --kappa 1.8 --r 0.8 -n 5
full "orbit, proven" "" orbit --kappa 1.8 --r 0.8 -n 5 --precision auto
full "simulate" "" simulate --kappa 1.4 --r 0.8 --t-end 2
full "bifurcation" "" bifurcation --kappa 0.5:2:5 --r 0.8 --transient 20 --record 2 --ics 2 --threads 1
full "lambda" "" lambda --r 0.8
full "divergence" "" divergence --kappa 1.8 --r 0.8 -n 5
full "accumulations" "" accumulations --kappa 1.8 --r 0.8 -n 5
"$chatter" bifurcation --kappa 1:2:3 --r 0.8 --transient 10 --record 3 --ics 2 >"$tmp/diagram.csv"
full "classify" "" classify "$tmp/diagram.csv"
full "periodic" "" periodic --r 0.8 --n-max 2
full "icr" "" icr --kappa 1.4 --r 0.8
full "threshold" "" threshold --r 0.8 --digits 12
full "return-number" "" return-number --r 0.8 --kappa 1.4 --precision double,quad
full "return-number, proven" "" return-number --r 0.8 --kappa 1.4 --precision auto

finish
