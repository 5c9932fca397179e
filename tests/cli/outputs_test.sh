#!/usr/bin/env bash
# Outputs are never lost or half-written: the files of a run appear together and only when the
# whole run succeeded; a FIFO or a device is written to, a symbolic link is followed.
set -u
. "$(dirname "$0")/harness.sh" "$1"

cd "$tmp" || exit 1
# A failing second output (a device that is full) leaves the first untouched and no temporaries.
echo old >a.csv
"$chatter" simulate --kappa 1.5 --r 0.8 --t-end 2 --out a.csv --impacts /dev/full >/dev/null 2>err
rc=$?
[ "$rc" -eq 2 ] && [ "$(cat a.csv)" = old ] && [ "$(ls | grep -c part)" -eq 0 ] && grep -q "^error: writing '/dev/full' failed" err &&
  pass || fail "a failed second output: rc $rc, a.csv '$(head -c 40 a.csv)', $(ls)"
# A failing standard output leaves the files as they were.
"$chatter" simulate --kappa 1.5 --r 0.8 --t-end 2 --impacts a.csv --summary >/dev/full 2>err
rc=$?
[ "$rc" -eq 2 ] && [ "$(cat a.csv)" = old ] && [ "$(ls | grep -c part)" -eq 0 ] && pass || fail "stdout full: rc $rc, $(ls)"
# Success: both files, complete.
"$chatter" simulate --kappa 1.5 --r 0.8 --t-end 2 --out a.csv --impacts b.csv 2>/dev/null
[ "$(head -1 a.csv)" = "t,gap,velocity,table,ball" ] && [ "$(head -1 b.csv)" = "n,tau,w,event,detail" ] && pass || fail "both files"

# A FIFO is written to (and stays a FIFO).
mkfifo pipe
cat pipe >from-pipe &
reader=$!
"$chatter" simulate --kappa 1.5 --r 0.8 --t-end 2 --out pipe 2>/dev/null
wait "$reader"
[ -p pipe ] && [ "$(wc -l <from-pipe)" -eq 2002 ] && pass || fail "FIFO: $(stat -c %F pipe), $(wc -l <from-pipe) lines"
# A symbolic link stays; the file it names is replaced, also when it does not exist yet.
echo x >real.csv
ln -s real.csv link.csv
ln -s new.csv dangling.csv
"$chatter" simulate --kappa 1.5 --r 0.8 --t-end 2 --out link.csv 2>/dev/null
"$chatter" simulate --kappa 1.5 --r 0.8 --t-end 2 --out dangling.csv 2>/dev/null
[ -L link.csv ] && [ -L dangling.csv ] && [ "$(wc -l <real.csv)" -eq 2002 ] && [ "$(wc -l <new.csv)" -eq 2002 ] &&
  pass || fail "symbolic links: $(ls -l)"
# A link to a folder that does not exist is an error before any work, and the link stays.
ln -s nowhere/x.csv broken.csv
expect_error "link into a missing folder" "" simulate --kappa 1.5 --r 0.8 --t-end 2 --out broken.csv
[ -L broken.csv ] && pass || fail "broken link replaced"
# A figure name that is only an extension fails before anything is written.
echo old >c.csv
expect_error "figure named .png" "" simulate --kappa 1.5 --r 0.8 --t-end 2 --out c.csv --plot .png
expect_error "orbit figure named .png" "" orbit --kappa 1.8 --r 0.8 -n 5 --plot .png
[ "$(cat c.csv)" = old ] && pass || fail "c.csv replaced"
# Two outputs naming one file (also through a link, or another spelling of it): refused before any
# work, since one would overwrite the other; the file stays as it was.
expect_error_saying "one file for two outputs" "named for two outputs" "" \
  return-number --r 0.8 --kappa 1.3:1.4:3 --out c.png --plot c.png
ln -s c.csv c-link.csv
expect_error "one file through a link" "" simulate --kappa 1.5 --r 0.8 --t-end 2 --out c.csv --impacts c-link.csv
expect_error "one file spelt twice" "" simulate --kappa 1.5 --r 0.8 --t-end 2 --out c.csv --impacts ./c.csv
[ "$(cat c.csv)" = old ] && [ ! -e c.png ] && pass || fail "a refused run touched c.csv: $(ls)"

finish
