/* Builders for the paper's example case (section 7) used by the unit tests
 * test_params, test_contact, test_slip, test_wear and test_case.
 * Dimensionless values of the paper: P_bar = 0.631e-5, Q_bar = 0.31e-5 or
 * 0.788e-6, Kw_bar = 0.0495, d_bar = 0.002, kappa_bar = 1.1, kt_bar = 0.57.
 * Only small static inline helpers; no test logic. */
#ifndef FW_TEST_CASES_H
#define FW_TEST_CASES_H
#include <math.h>
#include <stddef.h>
#include "fretwear.h"

#define FWT_P_BAR 0.631e-5
#define FWT_Q_BAR_HI 0.31e-5  /* Q* / (mu P) = 0.509 */
#define FWT_Q_BAR_LO 0.788e-6 /* Q* / (mu P) = 0.875 */
#define FWT_KW_BAR 0.0495
#define FWT_D_BAR 0.002
#define FWT_KAPPA_BAR 1.1
#define FWT_KT_BAR 0.57

/* A complete dimensionless parameter set of the paper's case; NULL on any
 * failure. kappa_bar and kt_bar are always set (unused when gamma = 0). */
static inline fw_params *fwt_paper_params(double Q_bar, double gamma, int nodes,
                                          int scheme) {
  fw_params *prm = NULL;
  if (fw_params_create(FW_UNITS_DIMENSIONLESS, &prm)) return NULL;
  int st = fw_params_set(prm, FW_P_BAR, FWT_P_BAR) |
           fw_params_set(prm, FW_Q_BAR, Q_bar) |
           fw_params_set(prm, FW_KW_BAR, FWT_KW_BAR) |
           fw_params_set(prm, FW_D_BAR, FWT_D_BAR) |
           fw_params_set(prm, FW_GAMMA, gamma) |
           fw_params_set(prm, FW_KAPPA_BAR, FWT_KAPPA_BAR) |
           fw_params_set(prm, FW_KT_BAR, FWT_KT_BAR) |
           fw_params_set(prm, FW_NODES, (double)nodes) |
           fw_params_set(prm, FW_SCHEME, (double)scheme);
  if (st) {
    fw_params_destroy(prm);
    return NULL;
  }
  return prm;
}

/* The case of a parameter set (NULL on failure); the set is destroyed. */
static inline fw_case *fwt_case_of(fw_params *prm) {
  fw_case *c = NULL;
  if (!prm || fw_case_create(prm, &c)) c = NULL;
  fw_params_destroy(prm);
  return c;
}

/* The paper's case as a ready fw_case; NULL on any failure. */
static inline fw_case *fwt_paper_case(double Q_bar, double gamma, int nodes,
                                      int scheme) {
  return fwt_case_of(fwt_paper_params(Q_bar, gamma, nodes, scheme));
}

/* The paper's case with gamma = 0, Q-bar = FWT_Q_BAR_HI, flat half-width
 * d_bar, mu, n elements and BDF2, advanced to N (N = 0: the initial
 * contact); NULL on any failure. */
static inline fw_case *fwt_paper_case_at(double d, double mu, int nodes,
                                         double N) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0.0, nodes, FW_SCHEME_BDF2);
  if (p && (fw_params_set(p, FW_D_BAR, d) || fw_params_set(p, FW_MU, mu))) {
    fw_params_destroy(p);
    return NULL;
  }
  fw_case *c = fwt_case_of(p);
  if (c && N > 0 && fw_advance(c, N)) {
    fw_case_destroy(c);
    c = NULL;
  }
  return c;
}

/* int_0^a p dx by the trapezoid rule on the case's own nodes (exact for the
 * piecewise-linear pressure the getter interpolates). x and p need cap
 * entries. Returns NAN on a getter failure or too small a cap. */
static inline double fwt_load_half(fw_case *c, size_t cap, double *x,
                                   double *p) {
  size_t n = 0;
  if (fw_get_nodes(c, cap, x, &n) || n > cap) return NAN;
  if (fw_get_pressure(c, n, x, p)) return NAN;
  double s = 0;
  for (size_t j = 0; j + 1 < n; j++)
    s += 0.5 * (p[j] + p[j + 1]) * (x[j + 1] - x[j]);
  return s;
}

/* Observed convergence order from errors e1 (step h) and e2 (step h/r). */
static inline double fwt_order(double e1, double e2, double r) {
  return log(e1 / e2) / log(r);
}

/* Step c with blocks dN = max(1, frac N) (the last one trimmed to land on
 * Nend) until N >= Nend. A rejected block (FW_ERR_STEP_REJECTED or
 * FW_ERR_NO_CONVERGENCE) is retried at half the size, as the API advises,
 * at most max_halvings times in a row; *rejections (may be NULL) counts the
 * rejected attempts. on_step (may be NULL) runs after every accepted step;
 * a non-zero return stops the run and is returned. Returns FW_OK, or the
 * status of the last refused attempt when the retries are used up. */
typedef int (*fwt_step_hook)(fw_case *c, void *ctx);

static inline int fwt_run_blocks(fw_case *c, double Nend, double frac,
                                 int max_halvings, int *rejections,
                                 fwt_step_hook on_step, void *ctx) {
  double N = 0;
  int st = fw_get_cycles(c, &N);
  if (st) return st;
  while (N < Nend) {
    double dN = fmax(1.0, frac * N);
    if (N + dN > Nend) dN = Nend - N;
    int tries = 0;
    while ((st = fw_step_block(c, dN)) != FW_OK) {
      if (st != FW_ERR_STEP_REJECTED && st != FW_ERR_NO_CONVERGENCE) return st;
      if (rejections) (*rejections)++;
      if (++tries > max_halvings) return st;
      dN *= 0.5;
    }
    if ((st = fw_get_cycles(c, &N))) return st;
    if (on_step && (st = on_step(c, ctx))) return st;
  }
  return FW_OK;
}
#endif
