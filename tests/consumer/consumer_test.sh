#!/usr/bin/env bash
# Installs the built library into a scratch prefix and builds consumers with find_package(chatter):
# one of the library, one of its component hdf5 (every installed header comes with its library).
set -euo pipefail
build=$1
source=$2
compiler=$3  # the one that built the library (its sanitizer runtime, if any, must match)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$source" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$compiler" >/dev/null
cmake --build "$tmp/build" >/dev/null
out=$("$tmp/build/consumer")
case "$out" in
  0.596587494772237*) echo "consumer found chatter and computed P(0, 1) = $out" ;;
  *) echo "unexpected output: $out"; exit 1 ;;
esac
out=$("$tmp/build/consumer_hdf5" "$tmp/diagram.h5")
case "$out" in
  "1.8 0.25 0.5 0.75") echo "consumer found chatter::hdf5 and read back its diagram: $out" ;;
  *) echo "unexpected output of the hdf5 consumer: $out"; exit 1 ;;
esac
# The Python package, where it was built, from the prefix's site-packages.
package=$(find "$tmp/prefix" -path '*-packages/chatter/__init__.py' | head -n 1)
if [ -n "$package" ]; then
  out=$(PYTHONPATH=$(dirname "$(dirname "$package")") /usr/bin/python3 -c \
        'import chatter; print(repr(chatter.ImpactMap(1.1, 0.8).forward(0.0, 1.0).tau))')
  case "$out" in
    0.596587494772237*) echo "the installed Python package computed P(0, 1) = $out" ;;
    *) echo "unexpected output of the installed Python package: $out"; exit 1 ;;
  esac
fi
