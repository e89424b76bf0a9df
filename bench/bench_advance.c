/* The integrator's cost and accuracy on the paper's case (gamma = 0.5,
 * Q-bar = 0.31e-5, n = 200) from N = 0 to 1e6, as `fretwear run` does it
 * with its defaults (BDF2 under fw_advance, reports at 1e3 .. 1e6):
 *   - run time in units of one dgesv(200), timed side by side in this run:
 *     TIMINGS runs, each followed by a dgesv timing: the least run time
 *     over the least dgesv time (each one's cost, as timeit reports the
 *     best of its repeats: a loaded machine only adds to a time), and the
 *     median of the runs' own ratios;
 *   - blocks, rejections, Newton iterations and factorisations;
 *   - the stepping error of a(N) and (1 - gamma) W(N) at the report N
 *     against an rtol = 1e-7 run on the same mesh;
 *   - the same errors for rtol = 1e-2 .. 1e-6 over rtol (proportionality).
 * Usage: bench_advance [nodes] [rtol] [once]. Run with
 * OPENBLAS_NUM_THREADS=1. With "once" only the run at rtol is made (no
 * reference, no sweep): for instruction counts,
 *   valgrind --tool=callgrind build/bench/bench_advance 200 1e-4 once */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "dgesv_clock.h"
#include "fretwear.h"

#define NREP 4
static const double report_N[NREP] = {1e3, 1e4, 1e5, 1e6};

typedef struct {
  double a[NREP], W[NREP];
  double seconds, blocks, rejected, iterations, factorizations;
} run_result;

static int run(int nodes, double rtol, run_result *r) {
  fw_params *p;
  fw_case *c;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
  const struct { fw_param k; double v; } paper[] = {
      {FW_P_BAR, 0.631e-5}, {FW_Q_BAR, 0.31e-5}, {FW_KW_BAR, 0.0495},
      {FW_D_BAR, 0.002},    {FW_GAMMA, 0.5},     {FW_KAPPA_BAR, 1.1},
      {FW_KT_BAR, 0.57},    {FW_NODES, nodes},   {FW_SCHEME, FW_SCHEME_BDF2},
      {FW_RTOL, rtol}};
  for (size_t i = 0; i < sizeof paper / sizeof paper[0]; i++)
    fw_params_set(p, paper[i].k, paper[i].v);
  double t0 = bench_now();
  if (fw_case_create(p, &c)) {
    fprintf(stderr, "bench_advance: %s\n", fw_params_errmsg(p));
    return 1;
  }
  fw_params_destroy(p);
  for (int k = 0; k < NREP; k++) {
    if (fw_advance(c, report_N[k])) {
      fprintf(stderr, "bench_advance: %s\n", fw_case_errmsg(c));
      return 1;
    }
    fw_get_half_width(c, &r->a[k]);
    fw_get_removed_volume(c, &r->W[k]);
  }
  r->seconds = bench_now() - t0;
  fw_get_scalar(c, FW_SCALAR_STEPS, &r->blocks);
  fw_get_scalar(c, FW_SCALAR_REJECTED, &r->rejected);
  fw_get_scalar(c, FW_SCALAR_ITERATIONS, &r->iterations);
  fw_get_scalar(c, FW_SCALAR_FACTORIZATIONS, &r->factorizations);
  fw_case_destroy(c);
  return 0;
}

/* Largest relative stepping error over the report N of a and of
 * (1 - gamma) W, against the reference. */
static void errors(const run_result *r, const run_result *ref, double *ea,
                   double *eW) {
  *ea = *eW = 0;
  for (int k = 0; k < NREP; k++) {
    *ea = fmax(*ea, fabs(r->a[k] / ref->a[k] - 1));
    *eW = fmax(*eW, fabs(r->W[k] / ref->W[k] - 1));
  }
}

/* Timed runs of the case at rtol. */
#define TIMINGS 7

static int by_value(const void *x, const void *y) {
  double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

int main(int argc, char **argv) {
  int nodes = argc > 1 ? atoi(argv[1]) : 200;
  double rtol = argc > 2 ? atof(argv[2]) : 1e-4;
  run_result ref, def;
  if (argc > 3 && strcmp(argv[3], "once") == 0) {
    if (run(nodes, rtol, &def)) return 1;
    printf("blocks %.0f, rejected %.0f, iterations %.0f, factorisations %.0f\n",
           def.blocks, def.rejected, def.iterations, def.factorizations);
    return 0;
  }
  bench_dgesv_seconds(8, 1, 0); /* OpenBLAS's buffers: before the timing */
  if (run(nodes, 1e-7, &ref)) return 1;
  double ratio[TIMINGS], unit = HUGE_VAL, least = HUGE_VAL;
  for (int k = 0; k < TIMINGS; k++) {
    if (run(nodes, rtol, &def)) return 1;
    double u = bench_dgesv_seconds(nodes, 200, 0.05);
    ratio[k] = def.seconds / u;
    unit = fmin(unit, u);
    least = fmin(least, def.seconds);
  }
  qsort(ratio, TIMINGS, sizeof *ratio, by_value);
  double ea, eW;
  errors(&def, &ref, &ea, &eW);
  printf("paper case g05_q310, n = %d, N = 0 to 1e6, BDF2, rtol = %.0e\n",
         nodes, rtol);
  printf("run time      %8.1f dgesv(%d): the least of %d runs, %.4f s, over "
         "the least dgesv, %.3g s (median of the runs' ratios %.1f)\n",
         least / unit, nodes, TIMINGS, least, unit, ratio[TIMINGS / 2]);
  printf("blocks        %8.0f  rejected %.0f\n", def.blocks, def.rejected);
  printf("iterations    %8.0f  factorisations %.0f\n", def.iterations,
         def.factorizations);
  printf("stepping error against rtol = 1e-7 (max over N = 1e3..1e6):\n");
  printf("  a           %8.2e (target 3e-5)\n", ea);
  printf("  (1-g) W     %8.2e (target 3e-4)\n", eW);
  printf("  %8s %10s %10s\n", "N", "err a", "err W");
  for (int k = 0; k < NREP; k++)
    printf("  %8.0e %10.2e %10.2e\n", report_N[k],
           fabs(def.a[k] / ref.a[k] - 1), fabs(def.W[k] / ref.W[k] - 1));
  printf("\nproportionality (error / rtol, max over the report N):\n");
  printf("%8s %8s %10s %10s %10s %10s %8s\n", "rtol", "blocks", "err a",
         "err W", "err a/rtol", "err W/rtol", "dgesv");
  for (double tol = 1e-2; tol > 0.5e-6; tol *= 0.1) {
    run_result r;
    if (run(nodes, tol, &r)) return 1;
    errors(&r, &ref, &ea, &eW);
    printf("%8.0e %8.0f %10.2e %10.2e %10.2f %10.2f %8.1f\n", tol, r.blocks,
           ea, eW, ea / tol, eW / tol, r.seconds / unit);
  }
  return 0;
}
