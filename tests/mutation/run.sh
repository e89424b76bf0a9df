#!/bin/sh
# Mutation check: does the test suite catch deliberate bugs?
#
#   tests/mutation/run.sh [list]        (default list: tests/mutation/mutations.txt)
#
# Copies the source tree (tracked and new files of the git checkout, as they
# are in the working tree) to a temporary directory, builds it once and runs
# the suite once unmutated (it must pass), then for each mutation of the
# list: replaces its exact search string in its file, rebuilds, runs ctest
# (labels in FW_MUTATION_EXCLUDE left out, default "consumers|abi|bench";
# stopping at the first failure), restores the file. Prints one line per
# mutation:
#   killed     a test failed (the first failing test is named)
#   SURVIVED   every test passed: a test is missing, or the mutant is
#              equivalent (say which in the list's description)
#   no-build   the mutated tree did not compile
#   stale      the search string is no longer in the file: update the list
#   ambiguous  the search string occurs more than once
# and the survivors at the end. Takes about 20 to 40 s per mutation on 2
# cores (FW_MUTATION_JOBS, default 2). Nothing outside the temporary
# directory is changed; it is removed at the end.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
list=${1:-$here/mutations.txt}
jobs=${FW_MUTATION_JOBS:-2}
exclude=${FW_MUTATION_EXCLUDE:-consumers|abi|bench}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fw-mutation.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

mkdir "$tmp/src"
(cd "$root" && git ls-files --cached --others --exclude-standard -z |
  xargs -0 sh -c 'for f; do [ -f "$f" ] && printf "%s\0" "$f"; done' sh |
  tar --null -T - -cf -) | (cd "$tmp/src" && tar xf -)

build() {
  cmake --build "$tmp/build" -j"$jobs" >"$tmp/build.log" 2>&1
}
suite() {
  OPENBLAS_NUM_THREADS=1 ctest --test-dir "$tmp/build" -j"$jobs" -LE "$exclude" \
    --timeout 300 --stop-on-failure >"$tmp/ctest.log" 2>&1
}
first_failure() {
  sed -n '/The following tests FAILED/{n;p;q;}' "$tmp/ctest.log" |
    sed 's/^[[:space:]]*[0-9]* - //; s/ (.*//'
}

cmake -S "$tmp/src" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release >"$tmp/cfg.log" 2>&1
build || { echo "the unmutated tree does not build (see $tmp/build.log)"; exit 1; }
suite || { echo "the unmutated suite fails: $(first_failure)"; exit 1; }
echo "unmutated: builds, suite passes (labels excluded: $exclude)"

survivors=""
total=0
killed=0
while IFS= read -r line || [ -n "$line" ]; do
  case $line in '#'* | '') continue ;; esac
  file=$(printf '%s\n' "$line" | awk -F' [|] ' '{print $1}')
  search=$(printf '%s\n' "$line" | awk -F' [|] ' '{print $2}')
  replace=$(printf '%s\n' "$line" | awk -F' [|] ' '{print $3}')
  what=$(printf '%s\n' "$line" | awk -F' [|] ' '{print $4}')
  total=$((total + 1))
  target="$tmp/src/$file"
  count=0
  [ -f "$target" ] && count=$(F="$target" S="$search" perl -e '
    open my $h, "<", $ENV{F} or die; local $/; my $t = <$h>;
    my $c = () = $t =~ /\Q$ENV{S}\E/g; print $c')
  if [ "$count" -eq 0 ]; then
    echo "stale      $file: $what"
    survivors="$survivors
  stale: $file: $what"
    continue
  fi
  if [ "$count" -gt 1 ]; then
    echo "ambiguous  $file: $what"
    continue
  fi
  cp "$target" "$tmp/orig"
  F="$target" S="$search" R="$replace" perl -e '
    open my $h, "<", $ENV{F} or die; local $/; my $t = <$h>; close $h;
    my ($s, $r) = ($ENV{S}, $ENV{R}); $t =~ s/\Q$s\E/$r/;
    open $h, ">", $ENV{F} or die; print $h $t; close $h'
  if ! build; then
    echo "no-build   $file: $what"
  elif suite; then
    echo "SURVIVED   $file: $what"
    survivors="$survivors
  $file: $what"
  else
    killed=$((killed + 1))
    echo "killed     $file: $what (by $(first_failure))"
  fi
  cp "$tmp/orig" "$target"
done <"$list"
build || { echo "the restored tree does not build"; exit 1; }
echo "$killed of $total mutations killed"
if [ -n "$survivors" ]; then
  echo "survivors and stale entries:$survivors"
fi
