# Shared by the CLI contract scripts (sourced, with the chatter binary as $1): a scratch folder
# removed at exit, pass/fail counters, and the summary that sets the exit status.
chatter=$1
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
