#!/bin/sh
# Ctrl-C during fatigue's points: usage check_interrupt_fatigue.sh CLI CASE
# WORKDIR. 20000 points (far more than can be done before the signal) are
# made; the signal is sent once the run to --N 300 is over (its progress
# line says N = 300 of 300), while the points are computed, with no fixed
# wait. It must end with status 130, say (each line naming the case)
# after how many points it was interrupted and that nothing was written,
# and leave neither the output nor its temporary file.
set -u
. "$(dirname "$0")/wait_for.sh"
cli=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
awk 'BEGIN { print "x,z"; for (i = 0; i < 20000; i++)
  printf "%.6g,%.6g\n", -0.004 + 0.008 * (i % 200) / 200, 1e-5 * (1 + int(i / 200)) }' > points.csv
"$cli" fatigue "$case" --N 300 --points points.csv --out f.csv --progress \
  2>err.txt &
pid=$!
wait_for "N = 300 of 300"
kill -INT "$pid"
wait "$pid"
rc=$?
fail() { echo "$1"; cat err.txt; ls -a .; exit 1; }
[ "$rc" -eq 130 ] || fail "exit status $rc, expected 130"
ls -a . | grep -q tmp- && fail "a temporary file is left"
[ -e f.csv ] && fail "f.csv was written"
grep -q "^fretwear: $case: Ctrl-C (SIGINT): stopping " err.txt ||
  fail "the Ctrl-C line does not name the case"
grep -q "interrupted by Ctrl-C (SIGINT) after [0-9]* of 20000 points; written: nothing; not written: f.csv" err.txt ||
  fail "the stderr summary is missing"
exit 0
