# Sourced by the check_interrupt*.sh scripts: wait_for PATTERN waits until
# err.txt (the background run's stderr) holds PATTERN (a grep pattern),
# checking every 0.1 s that the run $pid still lives; if it ended first,
# says so with its stderr and exits 1.
wait_for() {
  while ! grep -q "$1" err.txt 2>/dev/null; do
    kill -0 "$pid" 2>/dev/null || { echo "the run ended before the signal"; cat err.txt; exit 1; }
    sleep 0.1
  done
}
