#!/bin/sh
# Run both fuzz targets for SECONDS each (default 20) from the seed corpus:
#   cmake --preset fuzz && cmake --build --preset fuzz && tests/fuzz/run.sh 600
# A crash, a leak or a broken invariant (abort) fails the run; libFuzzer
# leaves the input that did it as crash-* in build-fuzz/tests/fuzz/.
set -eu
secs=${1:-20}
top=$(cd "$(dirname "$0")/../.." && pwd)
bin=$top/build-fuzz/tests/fuzz
corpus=$bin/corpus
mkdir -p "$corpus/case_file" "$corpus/params"
cp "$top"/examples/*.ini "$top"/tests/cli/*.ini "$top"/tests/cli/refused/*.ini "$corpus/case_file/"
export OPENBLAS_NUM_THREADS=1
cd "$bin"
./fuzz_case_file -max_total_time="$secs" -timeout=10 -rss_limit_mb=4096 corpus/case_file
./fuzz_params -max_total_time="$secs" -timeout=10 -rss_limit_mb=4096 corpus/params
