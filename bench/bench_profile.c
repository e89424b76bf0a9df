#define _POSIX_C_SOURCE 199309L /* clock_gettime */
/* Accuracy and cost of the general-profile path: the paper's flat punch with
 * rounded edges (d = 0.002, Q-bar = 0.31e-5) and the Hertz cylinder (d = 0)
 * given as tables of n uniformly spaced points on [0, 0.012] (d is not a
 * knot for every n: a measured-style table) and as a function, against the
 * closed-form path, and the power law f = A x^4 as a table against its
 * function: relative errors of c*, a(0), a_inf, (1-gamma) W_inf, and the
 * time of fw_case_create (which holds all the quadrature), the reference's
 * create time beside it.
 * Usage: bench_profile [n...] (default 50 200 1000). Run with
 * OPENBLAS_NUM_THREADS=1. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "fretwear.h"

#define P_BAR 0.631e-5
#define Q_BAR 0.31e-5
#define X_END 0.012

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double punch(double x, double d) {
  return x > d ? 0.5 * (x - d) * (x - d) : 0.0;
}

#define POW4_A 6731.0 /* a(0) about 0.005 */

/* d < 0: A x^4; else the flat punch (7.1) with d. */
static double shape(double x, double d) {
  return d < 0 ? POW4_A * x * x * x * x : punch(x, d);
}

static int punch_fn(double x, void *user, double *f, double *fp) {
  double d = *(const double *)user;
  if (d < 0) {
    *f = shape(x, d);
    *fp = 4 * POW4_A * x * x * x;
    return 0;
  }
  *f = punch(x, d);
  *fp = x > d ? x - d : 0.0;
  return 0;
}

/* 0: closed form; n > 0: table of n points; -1: function. */
static fw_case *make(const double *dp, int n, double *seconds) {
  fw_params *prm;
  fw_case *c = NULL;
  double d = *dp;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &prm);
  fw_params_set(prm, FW_P_BAR, P_BAR);
  fw_params_set(prm, FW_Q_BAR, Q_BAR);
  fw_params_set(prm, FW_KW_BAR, 0.0495);
  fw_params_set(prm, FW_GAMMA, 0.0);
  if (n == 0) fw_params_set(prm, FW_D_BAR, d);
  if (n > 0) {
    double *x = malloc(sizeof *x * n), *f = malloc(sizeof *f * n);
    for (int k = 0; k < n; k++) {
      x[k] = X_END * k / (n - 1);
      f[k] = shape(x[k], d);
    }
    fw_params_set_profile_table(prm, (size_t)n, x, f);
    free(x);
    free(f);
  }
  if (n < 0) fw_params_set_profile_function(prm, punch_fn, (void *)dp);
  double t0 = now();
  if (fw_case_create(prm, &c)) fprintf(stderr, "%s\n", fw_params_errmsg(prm));
  *seconds = now() - t0;
  fw_params_destroy(prm);
  return c;
}

static const fw_scalar KEYS[4] = {FW_SCALAR_C_STAR, FW_SCALAR_A0,
                                  FW_SCALAR_A_INF, FW_SCALAR_W_REMOVED_INF};

int main(int argc, char **argv) {
  int def[3] = {50, 200, 1000}, nn = argc > 1 ? argc - 1 : 3;
  const double ds[3] = {0.002, 0.0, -1.0};
  printf("| profile | table n | c* | a(0) | a_inf | (1-gamma)W_inf | create "
         "[ms] | reference [ms] |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  const char *names[3] = {"flat punch d = 0.002", "Hertz", "A x^4"};
  for (int id = 0; id < 3; id++) {
    double tref, ref[4], v;
    fw_case *c0 = make(&ds[id], id == 2 ? -1 : 0, &tref);
    if (!c0) return 1;
    for (int k = 0; k < 4; k++) fw_get_scalar(c0, KEYS[k], &ref[k]);
    for (int i = 0; i < nn + (id < 2); i++) {
      int n = i < nn ? (argc > 1 ? atoi(argv[i + 1]) : def[i]) : -1;
      double t;
      fw_case *c = make(&ds[id], n, &t);
      if (!c) return 1;
      printf("| %s | %s", names[id], n < 0 ? "function" : "");
      if (n > 0) printf("%d", n);
      printf(" |");
      for (int k = 0; k < 4; k++) {
        fw_get_scalar(c, KEYS[k], &v);
        printf(" %.2e |", v / ref[k] - 1);
      }
      printf(" %.1f | %.1f |\n", 1e3 * t, 1e3 * tref);
      fw_case_destroy(c);
    }
    fw_case_destroy(c0);
  }
  return 0;
}
