#define _POSIX_C_SOURCE 199309L /* clock_gettime */
/* The dgesv time unit of the benchmarks (dgesv_clock.h). */
#include "dgesv_clock.h"
#include <stdlib.h>
#include <time.h>

void dgesv_(const int *n, const int *nrhs, double *a, const int *lda,
            int *ipiv, double *b, const int *ldb, int *info);

double bench_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double bench_dgesv_seconds(int n, int min_reps, double min_seconds) {
  double *A = malloc(sizeof *A * n * n), *b = malloc(sizeof *b * n);
  int *ipiv = malloc(sizeof *ipiv * n), one = 1, info;
  double t = 0;
  int reps = 0;
  while (A && b && ipiv && (reps < min_reps || t < min_seconds)) {
    for (int i = 0; i < n * n; i++) A[i] = (double)rand() / RAND_MAX;
    for (int i = 0; i < n; i++) { A[i + i * n] += n; b[i] = 1; }
    double t0 = bench_now();
    dgesv_(&n, &one, A, &n, ipiv, b, &n, &info);
    t += bench_now() - t0;
    reps++;
  }
  free(A); free(b); free(ipiv);
  return reps ? t / reps : 0;
}
