#!/bin/sh
# The outputs the README quotes for its first case against a fresh run of
# it: usage check_readme_first_case.sh CLI README WORKDIR. The case is
# `fretwear init si > case.ini`, run as the README says; compared are the
# case file shown (the README's first ini block, each line one of the
# template's), the Markdown table (its header and row) and the history
# CSV (its header and the rows quoted, each up to its "..."). A number of the table agrees to a
# unit in its last digit (the table rounds); one of the history, written
# at full precision, to 1e-9 of its value: the runs of the case on the
# OpenBLAS kernels Prescott, Nehalem, Sandybridge, Haswell and SkylakeX
# differ in a, W, p_max, wear_depth and scar_width by up to 2.5e-10 of
# their values (the error estimates, by up to 13 %, are not quoted).
set -u
cli=$1 readme=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$cli" init si > case.ini || exit 1
"$cli" run case.ini --history history.csv --csv-dir profiles > table.md ||
  exit 1

fail=0
# the case file shown (the template less some comments): each of its
# lines is one of the template's
sed -n '/^```ini/,/^```$/p' "$readme" | sed '/^```$/,$d' | sed 1d > readme_case.ini
if [ ! -s readme_case.ini ]; then
  echo "the README shows no case file"
  fail=1
fi
while IFS= read -r line; do
  if ! grep -qxF -- "$line" case.ini; then
    echo "the README's case file has '$line', the template has not"
    fail=1
  fi
done < readme_case.ini

# the table: header and row
grep -m1 '^| case | a(0) |' "$readme" > readme_table.md
grep -m1 '^| case | [0-9]' "$readme" >> readme_table.md
grep '^| case |' table.md > run_table.md
awk -F'|' '
  FNR == NR { want[FNR] = $0; next }
  {
    n = split(want[FNR], q, "|")
    if (n != NF) { print "table line " FNR ": " NF " cells, the README has " n; bad = 1; next }
    for (i = 2; i < NF; i++) {
      a = q[i]; b = $i
      gsub(/ /, "", a); gsub(/ /, "", b)
      if (a ~ /^[-+0-9.]+(e[-+][0-9]+)?$/) {
        m = a; sub(/e.*/, "", m); e = a; if (!sub(/.*e/, "", e)) e = 0
        d = m; if (index(d, ".")) { sub(/.*\./, "", d); digits = length(d) } else digits = 0
        unit = 10 ^ (e - digits)
        if (!(a - b <= unit && b - a <= unit)) {
          print "table cell " i ": README " a ", the program " b; bad = 1
        }
      } else if (a != b) {
        print "table cell " i ": README \"" q[i] "\", the program \"" $i "\""; bad = 1
      }
    }
  }
  END { exit bad }' readme_table.md run_table.md || fail=1

# the history: header and the rows quoted
sed -n '/^N,a,W,W_removed,/,/^```/p' "$readme" | sed '/^```/,$d' > readme_history.csv
if [ "$(head -1 readme_history.csv)" != "$(head -1 history.csv)" ]; then
  echo "history header: README $(head -1 readme_history.csv), the program $(head -1 history.csv)"
  fail=1
fi
rows=$(grep -c '^[0-9]' readme_history.csv)
if [ "$rows" -lt 1 ]; then
  echo "the README quotes no history row"
  fail=1
fi
awk -F, -v tol=1e-9 '
  FNR == NR { if ($1 ~ /^[0-9]/) row[$1] = $0; next }
  $1 ~ /^[0-9]/ {
    if (!($1 in row)) { print "history: no row N = " $1 " in the run"; bad = 1; next }
    split(row[$1], p, ",")
    for (i = 2; i <= NF && $i != "..."; i++) {
      a = $i + 0; b = p[i] + 0; t = tol * (b < 0 ? -b : b)
      if (!(a - b <= t && b - a <= t))
        { print "history N = " $1 ", column " i ": README " $i ", the program " p[i]; bad = 1 }
    }
  }
  END { exit bad }' history.csv readme_history.csv || fail=1
exit $fail
