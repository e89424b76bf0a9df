#!/bin/sh
# A run interrupted by a signal: usage check_interrupt.sh CLI CASE WORKDIR
# INT|TERM STATUS [earlier]. The signal is sent once the progress line
# shows N = 316 (after the report N = 100); the run must say at once that
# it stops, then stop with status STATUS, leave no temporary file, keep
# the profiles up to N = 100 and write the history up to N = 100 with its
# last line saying the run was interrupted. With earlier, WORKDIR first
# holds the files of an earlier complete run into the same outputs
# (profiles to N = inf, a JSON, a history): the interrupted run must leave
# them all as they were and none of its own, and say so.
set -u
. "$(dirname "$0")/wait_for.sh"
cli=$1 case=$2 work=$3 sig=$4 want=$5 earlier=${6:-}
name=$(basename "$case" .ini)
rm -rf "$work" && mkdir -p "$work/prof" && cd "$work" || exit 1
if [ -n "$earlier" ]; then
  for f in N0 N100 N10000 N10000000 steady inf; do
    echo "x,p,q,s,w,sigma_xx,p_err,w_err" > "prof/${name}_$f.csv"
  done
  echo "x,p" > "prof/other_N100.csv"
  echo "x,p" > "prof/${name}_notes.csv"
  printf '{\n\t"version":\t"earlier"\n}\n' > s.json
  echo "N,a,W,earlier" > h.csv
fi
"$cli" run "$case" --json s.json --history h.csv --csv-dir prof --progress \
  2>err.txt &
pid=$!
wait_for "N = 316 of"
kill -"$sig" "$pid"
wait "$pid"
rc=$?
fail() { echo "$1"; cat err.txt; ls -a . prof; exit 1; }
[ "$rc" -eq "$want" ] || fail "exit status $rc, expected $want"
ls -a . prof | grep -q tmp- && fail "a temporary file is left"
said="Ctrl-C (SIGINT)"
[ "$sig" = INT ] || said=SIGTERM
grep -q "^fretwear: $case: $said: stopping after the current block of cycles (at N = [0-9e.]* at the latest); ${said%% *} again stops at once, keeping none of this run's files (earlier files of their names unchanged)$" err.txt ||
  fail "the signal is not answered at once"
if [ -n "$earlier" ]; then
  left=$(cd prof && ls | LC_ALL=C sort | tr '\n' ' ')
  [ "$left" = "other_N100.csv ${name}_N0.csv ${name}_N100.csv ${name}_N10000.csv ${name}_N10000000.csv ${name}_inf.csv ${name}_notes.csv ${name}_steady.csv " ] ||
    fail "prof holds: $left"
  grep -q '^x,p,q,s,w,sigma_xx,p_err,w_err$' "prof/${name}_N100.csv" ||
    fail "the earlier profile at N = 100 was changed"
  [ "$(cat h.csv)" = N,a,W,earlier ] || fail "the earlier history was changed"
  [ "$(sed -n 2p s.json)" = "$(printf '\t"version":\t"earlier"')" ] || fail "the earlier JSON was changed"
  grep -qF "note: prof holds 6 profile files of an earlier run of $name" err.txt ||
    fail "the note before the run is missing"
  grep -qF "kept as they were, the files of an earlier run: the JSON s.json; the history h.csv; the 6 profile files of $name in prof; not kept, so that the files of these names stay one run's: this run's history and profiles up to N = 100 (to keep a partial run, give outputs that hold no earlier files); not written: this run's JSON, the table row" err.txt ||
    fail "the stderr summary is missing"
  exit 0
fi
[ -e s.json ] && fail "s.json was written"
[ -e "prof/${name}_N100.csv" ] || fail "the profile at N = 100 is missing"
grep -q '^100,.*,report$' h.csv || fail "the history lacks the row of N = 100"
tail -n 1 h.csv | grep -q '^# the run was interrupted after N = 100: interrupted by ' ||
  fail "the history's last line does not say the run was interrupted"
grep -qF "written: the profiles in prof up to N = 100 (2 files); the history h.csv with the 2 rows up to the interruption (its last line says the run was interrupted); not written: the JSON s.json; the table row" err.txt ||
  fail "the stderr summary is missing"
exit 0
