/* The machine-independent unit of the benchmarks: the wall time of one
 * LAPACK dgesv (one right-hand side) of a given size, measured now, so that
 * it sees the same machine load as the run it is compared with. */
#ifndef FW_BENCH_DGESV_CLOCK_H
#define FW_BENCH_DGESV_CLOCK_H

/* Monotonic wall clock, seconds. */
double bench_now(void);
/* Mean seconds of one dgesv of size n on a random diagonally dominant
 * matrix (the fill is not timed), over at least min_reps solves and at
 * least min_seconds of solving. */
double bench_dgesv_seconds(int n, int min_reps, double min_seconds);

#endif
