/* Helpers of the verification tests (tests/verify), written from the paper
 * and the public API only (include/fretwear.h), independent of src/:
 *  - fwv_log_int: int_0^T ln|x^2 - t^2| v(t) dt of a piecewise-linear v on
 *    nodes t[0..n-1] (T = t[n-1]), by the antiderivatives of ln|u| and
 *    u ln|u| on every element (exact for the interpolant);
 *  - fwv_state: a snapshot of a case's nodes and nodal p, q, s, w (the
 *    getters' values at fw_get_nodes' nodes) and its scalars;
 *  - case builders for the dimensionless set of (6.1). */
#ifndef FW_VERIFY_H
#define FW_VERIFY_H
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fw_test_util.h"

#define FWV_CAP 4096

/* int_{u0}^{u1} ln|u| (A + B u) du */
static inline double fwv_lin_log(double A, double B, double u0, double u1) {
  double F0 = 0, F1 = 0;
  if (u0 != 0) F0 = A * (u0 * log(fabs(u0)) - u0) +
                    B * (0.5 * u0 * u0 * log(fabs(u0)) - 0.25 * u0 * u0);
  if (u1 != 0) F1 = A * (u1 * log(fabs(u1)) - u1) +
                    B * (0.5 * u1 * u1 * log(fabs(u1)) - 0.25 * u1 * u1);
  return F1 - F0;
}

/* int_0^{t[n-1]} ln|x^2 - t^2| v(t) dt, v linear between the nodes. */
static inline double fwv_log_int(size_t n, const double *t, const double *v,
                                 double x) {
  double sum = 0;
  for (size_t k = 0; k + 1 < n; k++) {
    double h = t[k + 1] - t[k], B = (v[k + 1] - v[k]) / h;
    /* ln|t - x|: u = t - x, v = v_k + B (u + x - t_k) */
    sum += fwv_lin_log(v[k] + B * (x - t[k]), B, t[k] - x, t[k + 1] - x);
    /* ln|t + x|: u = t + x, v = v_k + B (u - x - t_k) */
    sum += fwv_lin_log(v[k] - B * (x + t[k]), B, t[k] + x, t[k + 1] + x);
  }
  return sum;
}

/* int_0^{t[n-1]} v dt of the piecewise-linear v. */
static inline double fwv_trapz(size_t n, const double *t, const double *v) {
  double s = 0;
  for (size_t k = 0; k + 1 < n; k++) s += 0.5 * (v[k] + v[k + 1]) * (t[k + 1] - t[k]);
  return s;
}

typedef struct {
  size_t n;                 /* nodes (the last is a(N)) */
  double t[FWV_CAP], p[FWV_CAP], q[FWV_CAP], s[FWV_CAP], w[FWV_CAP];
  double N, a, cstar, W;
} fwv_state;

static inline void fwv_snapshot(fw_case *c, fwv_state *S) {
  assert_int_equal(fw_get_nodes(c, FWV_CAP, S->t, &S->n), FW_OK);
  assert_true(S->n <= FWV_CAP);
  assert_int_equal(fw_get_pressure(c, S->n, S->t, S->p), FW_OK);
  assert_int_equal(fw_get_shear(c, S->n, S->t, S->q), FW_OK);
  assert_int_equal(fw_get_slip(c, S->n, S->t, S->s), FW_OK);
  assert_int_equal(fw_get_wear(c, S->n, S->t, S->w), FW_OK);
  S->N = fwt_scalar(c, FW_SCALAR_N);
  S->a = fwt_scalar(c, FW_SCALAR_A);
  S->cstar = fwt_scalar(c, FW_SCALAR_C_STAR);
  S->W = fwt_scalar(c, FW_SCALAR_W);
}

/* A dimensionless parameter set from key/value pairs (count pairs). */
typedef struct { fw_param key; double value; } fwv_kv;

static inline fw_case *fwv_case(const fwv_kv *kv, size_t count) {
  fw_params *prm = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_DIMENSIONLESS, &prm), FW_OK);
  for (size_t i = 0; i < count; i++)
    assert_int_equal(fw_params_set(prm, kv[i].key, kv[i].value), FW_OK);
  fw_case *c = NULL;
  int st = fw_case_create(prm, &c);
  if (st) print_error("fw_case_create: %s\n", fw_params_errmsg(prm));
  assert_int_equal(st, FW_OK);
  fw_params_destroy(prm);
  return c;
}

/* The flat punch with rounded edges (7.1), dimensionless (R = 1). */
static inline double fwv_punch_f(double d, double x) {
  double u = fabs(x) - d;
  return u > 0 ? 0.5 * u * u : 0.0;
}
#endif
