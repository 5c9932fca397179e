# Shared by the CLI contract scripts (sourced, with the chatter binary as $1): a scratch folder
# removed at exit, pass/fail counters, the bad-input check and the summary that sets the exit status.
chatter=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")  # absolute: scripts may change folder
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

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

# expect_error_saying "description" "pattern" "stdin" args...: expect_error, and the line matches
# the (grep) pattern, which names the value and the rule.
expect_error_saying() {
  local what=$1 pattern=$2 before=$failed
  shift 2
  expect_error "$what" "$@"
  [ "$failed" -eq "$before" ] || return
  grep -q -- "$pattern" "$tmp/err" || { passed=$((passed - 1)); fail "$what: $(cat "$tmp/err")"; }
}
