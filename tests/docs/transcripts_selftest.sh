#!/usr/bin/env bash
# The transcript checker against pages made to pass and to fail (docs/testing.md).
#   transcripts_selftest.sh CHATTER
set -uo pipefail
if [ $# -ne 1 ]; then
  echo "error: usage: $0 CHATTER" >&2
  exit 2
fi
checker=$(dirname "$0")/transcripts_test.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect STATUS PATTERN PAGE_TEXT: the checker exits with STATUS and its output contains PATTERN.
expect() {
  printf '%s\n' "$3" >"$work/page.md"
  local out status
  out=$(bash "$checker" "$1" "$work/page.md" 2>&1)
  status=$?
  if [ "$status" -ne "$2" ] || [[ "$out" != *"$4"* ]]; then
    echo "FAIL: expected status $2 and '$4', got $status:" >&2
    printf '%s\n' "$3" | sed 's/^/  page | /' >&2
    printf '%s\n' "$out" | sed 's/^/  out  | /' >&2
    failures=$((failures + 1))
  fi
}
chatter=$1
fence='```'

expect "$chatter" 0 "$fence"'console
$ chatter lambda --r 0.8
r,lambda_inf,theta_inf
...
$ echo a; \
  echo b
a
b
'"$fence"'
  '"$fence"'console exit-status-only
  $ chatter periodic --r 0.8
  '"$fence" "2 transcripts, 3 commands, 0 failed"
expect "$chatter" 1 "$fence"'console
$ chatter lambda --r 0.8
r,lambda_inf
'"$fence" "output differs"
expect "$chatter" 1 "$fence"'console
$ chatter orbit --kappa 1.8 --r 0.8 -n 100000 | head -1
n,tau,w,flight_time,event,tail_impacts
'"$fence" "exit status 141"
expect "$chatter" 1 "$fence"'console
$ chatter map --kappa 1.1 --r 2 </dev/null
'"$fence" "exit status 2"
expect "$chatter" 1 "$fence"'console bogus
$ true
'"$fence" "unknown transcript mode 'bogus'"
expect "$chatter" 1 "$fence"'console
$ true
' "not closed"
expect "$chatter" 1 "no transcript here" "no \`\`\`console transcript"
expect "$work/missing" 2 "" "error: '$work/missing' is not an executable file"

[ "$failures" -eq 0 ] && echo "transcript checker: all cases as expected"
[ "$failures" -eq 0 ]
