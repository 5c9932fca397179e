#!/usr/bin/env bash
# One options module: the same malformed value gets the same message in every subcommand; whole
# numbers are as strict as reals; empty values, options a mode does not use, unknown subcommands
# and unexpected arguments are errors that name them.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# The minimal valid invocation of each subcommand with --r (some read standard input).
declare -A base=(
  [map]="map --kappa 1.1"
  [orbit]="orbit --kappa 1.1 -n 2"
  [bifurcation]="bifurcation --kappa 1:2:2 --record 1 --ics 1 --transient 1"
  [lambda]="lambda"
  [periodic]="periodic"
  [manifold]="manifold --kappa 1.8 --levels 1"
  [discontinuity]="discontinuity --kappa 1.8 --k 1"
  [icr]="icr --kappa 1.8"
  [simulate]="simulate --kappa 1.1 --t-end 0.1"
  [return-number]="return-number --kappa 1.5"
  [threshold]="threshold"
  [divergence]="divergence --kappa 1.8 -n 2"
  [accumulations]="accumulations --kappa 1.8 -n 2"
)
# message SUB ARGS...: the error line of an invocation that must fail.
message() {
  local sub=$1
  shift
  # shellcheck disable=SC2086
  "$chatter" ${base[$sub]} "$@" </dev/null 2>&1 >/dev/null
}
for bad in abc nan "" 0x1 " 0.5" 1.5; do  # 1e999 is in range of quad: its message depends on the precision
  first=""
  for sub in "${!base[@]}"; do
    expect_error "$sub --r '$bad'" "" ${base[$sub]} --r "$bad"
    m=$(message "$sub" --r "$bad")
    if [ -z "$first" ]; then first=$m; elif [ "$m" != "$first" ]; then fail "--r '$bad': '$m' differs from '$first'"; fi
  done
done
for bad in -1 1025 0x10 +5 " 5" 010 2.0 ""; do
  first=""
  for sub in bifurcation discontinuity icr return-number threshold; do
    extra=""
    [ "$sub" = icr ] && extra="--preimages 0 --grid 2x2"
    m=$(message "$sub" $extra --threads "$bad")
    [[ "$m" == "error: --threads: '$bad' is not a whole number from 0 to 1024" ]] || fail "$sub --threads '$bad': $m"
    if [ -z "$first" ]; then first=$m; elif [ "$m" != "$first" ]; then fail "--threads '$bad' differs in $sub"; fi
  done
  pass
done
for bad in float quad2 ""; do
  for sub in map orbit bifurcation manifold discontinuity icr threshold; do
    expect_error "$sub --precision '$bad'" "" ${base[$sub]} --r 0.8 --precision "$bad"
  done
done
for n in 0x10 +5 " 5" 1e3 010 -3 ""; do
  expect_error "orbit -n '$n'" "" orbit --kappa 1.1 --r 0.8 -n "$n"
  expect_error "bifurcation --ics '$n'" "" bifurcation --kappa 1:2:2 --r 0.8 --ics "$n"
  expect_error "periodic --n-max '$n'" "" periodic --r 0.8 --n-max "$n"
done
expect_error "empty kappa" "" orbit --kappa "" --r 0.8 -n 2
expect_error "empty output" "" simulate --kappa 1 --r 0.8 --t-end 1 --out ""
expect_error "empty figure" "" map --kappa 1 --r 0.8 --plot ""

# Options a mode does not use are errors that say why.
check_why() {
  local what=$1 pattern=$2
  shift 2
  expect_error "$what" "" "$@"
  grep -q -- "$pattern" "$tmp/err" && pass || fail "$what: $(cat "$tmp/err")"
}
check_why "orbit --inverse --zeno" "--zeno: .*forward" orbit --kappa 1.8 --r 0.8 -n 5 --inverse --zeno stall
check_why "simulate moreau --zeno" "--zeno: .*event" simulate --method moreau --zeno stall --kappa 1 --r 0.5 --t-end 1
check_why "simulate event --h" "--h: .*moreau" simulate --kappa 1 --r 0.5 --t-end 1 --h 1e-3
check_why "--plot-gap without --plot" "--plot-gap requires --plot" simulate --kappa 1 --r 0.5 --t-end 1 --plot-gap
check_why "--max-digits without auto" "--max-digits: .*auto" orbit --kappa 1.8 --r 0.8 -n 5 --max-digits 50
check_why "return-number --max-digits" "--max-digits: .*auto" return-number --kappa 1.5 --r 0.8 --max-digits 50
check_why "threshold --max-digits" "--max-digits: .*auto" threshold --r 0.8 --max-digits 50
check_why "icr --grid without --preimages" "--grid requires --preimages" icr --kappa 1.8 --r 0.8 --grid 4x4
check_why "icr --threads without --preimages" "--threads requires --preimages" icr --kappa 1.8 --r 0.8 --threads 2
check_why "icr --test with --preimages" "excludes" icr --kappa 1.8 --r 0.8 --test --preimages 1
check_why "lambda --table with --kappa" "excludes" lambda --r 0.8 --kappa 2 --table 5
check_why "periodic --from without --orbit" "--from requires --orbit" periodic --r 0.8 --from 1,1
check_why "periodic --plot with --kappa" "excludes" periodic --r 0.8 --kappa 2 --plot "$tmp/p.png"
check_why "discontinuity --k-f with --sets B" "--k-f" discontinuity --kappa 1.8 --r 0.8 --sets B --k-f 2
check_why "bifurcation one kappa" "A:B:N" bifurcation --kappa 1.5 --r 0.8

# Unknown subcommands, options and arguments are named.
check_why "chatter foo" "'foo' is not a subcommand; give one of map" foo
check_why "chatter --bogus" "'--bogus' is not an option of chatter" --bogus
check_why "an extra argument" "'extra' is not an option or value of chatter orbit" orbit --kappa 1.8 --r 0.8 -n 2 extra
check_why "an option of another subcommand" "'--threads'" map --kappa 1 --r 0.5 --threads 2

# A long value is shown by its ends and its length, not echoed whole.
big=$(head -c 100000 /dev/zero | tr "\0" 7)  # one argument may hold at most 128 kB
check_why "a long value" "(100000 characters)" orbit --kappa 1.8 --r 0.8 -n 2 --tau "$big"
[ "$(wc -c <"$tmp/err")" -lt 400 ] && pass || fail "a long value: the error line has $(wc -c <"$tmp/err") bytes"

finish
