#!/usr/bin/env bash
# A run stopped by SIGINT, SIGTERM or SIGHUP ends by that signal (exit 128 + its number) within a
# second and leaves nothing behind: no partial target, no NAME.partNNNN temporary, and a file
# that was already there keeps its content.
set -u
set -m  # background jobs get their own process group, with SIGINT not ignored
. "$(dirname "$0")/harness.sh" "$1"

for signal in INT TERM HUP; do
  dir="$tmp/$signal"
  mkdir "$dir"
  echo precious >"$dir/kept.csv"
  # A proven sweep of several minutes, with a data file and a figure open.
  "$chatter" return-number --r 0.8 --kappa 1.25:2:400 --precision auto --threads 1 \
    --out "$dir/kept.csv" --plot "$dir/new.png" >/dev/null 2>"$dir/err" &
  pid=$!
  sleep 1
  kill -s "$signal" "$pid"
  start=$(date +%s%N)
  wait "$pid"
  rc=$?
  waited=$(( ($(date +%s%N) - start) / 1000000 ))
  expected=$((128 + $(kill -l "$signal")))
  [ "$rc" -eq "$expected" ] && pass || fail "SIG$signal: exit $rc, expected $expected"
  [ "$waited" -lt 1000 ] && pass || fail "SIG$signal: stopped after $waited ms"
  leftovers=$(cd "$dir" && ls | grep -v '^err$' | grep -v '^kept.csv$')
  [ -z "$leftovers" ] && pass || fail "SIG$signal: left $leftovers"
  [ "$(cat "$dir/kept.csv")" = precious ] && pass || fail "SIG$signal: the existing file changed"
done

finish
