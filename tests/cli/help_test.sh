#!/usr/bin/env bash
# --help of every subcommand exits 0.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# --help works and exits 0.
"$chatter" map --help >/dev/null && pass || fail "map --help"

finish
