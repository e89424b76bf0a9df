#!/bin/sh
# A run interrupted by a signal: usage check_interrupt.sh CLI CASE WORKDIR
# INT|TERM STATUS. The signal is sent once the progress line shows N = 316
# (after the report N = 100); the run must stop with status STATUS, leave
# no temporary file, keep the profiles up to N = 100 and write the history
# up to N = 100 with its last line saying the run was interrupted.
set -u
cli=$1 case=$2 work=$3 sig=$4 want=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$cli" run "$case" --json s.json --history h.csv --csv-dir prof --progress \
  2>err.txt &
pid=$!
while ! grep -q "N = 316 of" err.txt 2>/dev/null; do
  kill -0 "$pid" 2>/dev/null || { echo "the run ended before the signal"; cat err.txt; exit 1; }
  sleep 0.1
done
kill -"$sig" "$pid"
wait "$pid"
rc=$?
fail() { echo "$1"; cat err.txt; ls -a . prof; exit 1; }
[ "$rc" -eq "$want" ] || fail "exit status $rc, expected $want"
ls -a . prof | grep -q tmp- && fail "a temporary file is left"
[ -e s.json ] && fail "s.json was written"
[ -e prof/slow_growing_N100.csv ] || fail "the profile at N = 100 is missing"
grep -q '^100,.*,report$' h.csv || fail "the history lacks the row of N = 100"
tail -n 1 h.csv | grep -q '^# the run was interrupted after N = 100: interrupted by ' ||
  fail "the history's last line does not say the run was interrupted"
grep -q "written: the profiles in prof up to N = 100 (2 files); the history h.csv with the 2 rows up to the interruption (its last line says the run was interrupted); not written: the JSON s.json; the table row" err.txt ||
  fail "the stderr summary is missing"
exit 0
