#!/bin/sh
# A second Ctrl-C: usage check_interrupt_twice.sh CLI CASE WORKDIR. WORKDIR
# first holds the files of an earlier complete run into the same outputs
# (profiles, a JSON, a history). The first Ctrl-C is sent once the
# progress line shows N = 1000, the second once the run has said that it
# stops at the end of its stretch of stepping (the stretches of CASE take
# seconds). The program must end at once with status 130, say that none
# of this run's files were kept, and leave the earlier files as they were
# and no temporary file or directory. Then the same into outputs in a
# new directory: the directories the run made are removed.
set -u
. "$(dirname "$0")/wait_for.sh"
cli=$1 case=$2 work=$3
name=$(basename "$case" .ini)
rm -rf "$work" && mkdir -p "$work/prof" && cd "$work" || exit 1
for f in N0 N100 inf; do
  echo "x,p,q,s,w,sigma_xx,p_err,w_err" > "prof/${name}_$f.csv"
done
printf '{\n\t"version":\t"earlier"\n}\n' > s.json
echo "N,a,W,earlier" > h.csv
# run_twice JSON HISTORY CSV_DIR: the run, stopped by two Ctrl-C; its
# status in rc
run_twice() {
  rm -f err.txt # else wait_for can match the last run's lines before this
                # run's shell truncates the file, and signal it too early
  "$cli" run "$case" --json "$1" --history "$2" --csv-dir "$3" --progress \
    2>err.txt &
  pid=$!
  wait_for "N = 1000 of"
  kill -INT "$pid"
  wait_for "Ctrl-C (SIGINT): stopping at N = [0-9e.]*, where the current stretch of stepping ends; Ctrl-C again stops at once"
  kill -INT "$pid"
  wait "$pid"
  rc=$?
}
run_twice s.json h.csv prof
fail() { echo "$1"; cat err.txt; ls -aR .; exit 1; }
[ "$rc" -eq 130 ] || fail "exit status $rc, expected 130"
ls -a . prof | grep -q tmp- && fail "a temporary file is left"
grep -qF "fretwear: $case: stopped at once by a second signal (Ctrl-C (SIGINT)): none of this run's files were kept (their temporary files removed); any earlier files of their names are as they were before the run" err.txt ||
  fail "the second signal is not answered"
grep -q "interrupted by Ctrl-C (SIGINT) at N =" err.txt &&
  fail "the run went on to the end of its stretch"
left=$(cd prof && ls | LC_ALL=C sort | tr '\n' ' ')
[ "$left" = "${name}_N0.csv ${name}_N100.csv ${name}_inf.csv " ] ||
  fail "prof holds: $left"
[ "$(cat h.csv)" = N,a,W,earlier ] || fail "the earlier history was changed"
[ "$(sed -n 2p s.json)" = "$(printf '\t"version":\t"earlier"')" ] || fail "the earlier JSON was changed"
run_twice new/s.json new/h/h.csv new/prof
[ "$rc" -eq 130 ] || fail "exit status $rc into new directories, expected 130"
[ -e new ] && fail "the new directories are left"
exit 0
