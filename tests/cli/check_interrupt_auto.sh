#!/bin/sh
# Ctrl-C during the search of nodes = auto (one library call): usage
# check_interrupt_auto.sh CLI CASE WORKDIR. The signal is sent once the
# search is announced; the program must end with status 130, say it was
# interrupted (not that the search failed), write nothing and leave no
# temporary file.
set -u
. "$(dirname "$0")/wait_for.sh"
cli=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$cli" run "$case" --json s.json --history h.csv --csv-dir prof 2>err.txt &
pid=$!
wait_for "nodes = auto: choosing n"
kill -INT "$pid"
wait "$pid"
rc=$?
fail() { echo "$1"; cat err.txt; ls -aR .; exit 1; }
[ "$rc" -eq 130 ] || fail "exit status $rc, expected 130"
ls -aR . | grep -q tmp- && fail "a temporary file is left"
[ -e s.json ] && fail "s.json was written"
[ -e h.csv ] && fail "h.csv was written"
grep -q "interrupted by Ctrl-C (SIGINT) while nodes = auto chose n .*; written: nothing" err.txt ||
  fail "the stderr summary is missing"
grep -q "no mesh up to" err.txt && fail "the search's failure is reported"
exit 0
