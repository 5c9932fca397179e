#!/usr/bin/env bash
# Provenance: --version names the version (and the git commit when built from git), and HDF5
# outputs record it with the command line.
set -u
. "$(dirname "$0")/harness.sh" "$1"

v=$("$chatter" --version)
[[ "$v" =~ ^chatter\ [0-9]+\.[0-9]+\.[0-9]+( \(commit [0-9a-f]{40}(-modified)?\))?$ ]] && pass || fail "--version: $v"
"$chatter" bifurcation --kappa 1:2:3 --r 0.8 --ics 1 --record 2 --transient 1 --out "$tmp/d.h5" 2>/dev/null
grep -aq "$v" "$tmp/d.h5" && grep -aq "bifurcation --kappa 1:2:3 --r 0.8" "$tmp/d.h5" && pass || fail "HDF5 provenance"

finish
