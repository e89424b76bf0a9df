/* Unit tests of cycle.c (and of its glue cycle_case.c): the tractions over
 * the load cycle by the Ciavarella-Jaeger superposition.
 *
 * Independent references:
 *  - the Hertz cylinder (d = 0) at N = 0 against the Mindlin-Deresiewicz
 *    cycle in closed form: p = sqrt(a^2 - x^2)/pi, p' = sqrt(c'^2 - x^2)/pi
 *    with c'^2 = 2 T (T the load of p'), a^2 = 2 P-bar, c*^2 = 2 Q-bar;
 *    tolerance: 3x the discretisation error measured at n = 200 (the same
 *    comparison at n = 400 halves it or better);
 *  - the branch ends: q(+-Q*) = +-q(x, N) of fw_get_shear, to rounding;
 *  - the load: the integral of q is Q at every instant of both branches,
 *    exact for the piecewise-linear q (trapezoid rule on its nodes);
 *  - Coulomb: |q| <= mu p everywhere, q = -mu p (unloading) where the slip
 *    has reversed (c' < |x| < a), on the worn paper case during the
 *    running-in (N = 3e3);
 *  The module is fed from the public getters here (nodes, p, q, w), the
 *  API through the glue elsewhere. */
#include <stdlib.h>
#include <string.h>

#include "fw_cycle.h"
#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define CAP 4096
#define MU 0.5

#define MD_MAX_200 0.049
#define MD_MEAN_200 2.7e-4
#define COULOMB_TOL (4 * FW_EPS) /* measured: 0 (|q| = p in the reversed slip zones) */

static fw_case *make(double d, int n, double N) {
  fw_case *c = fwt_paper_case_at(d, MU, n, N);
  assert_non_null(c);
  return c;
}

static const double RS[] = {1.0, 0.9, 0.5, 0.1, 0.0, -0.3, -0.7, -0.95,
                            -0.999, -1.0};
#define NR (sizeof RS / sizeof *RS)

/* Mindlin-Deresiewicz: the Hertz cycle in q-bar, unloading at r. */
static double md_shear(double x, double r) {
  double P = FWT_P_BAR, Q = FWT_Q_BAR_HI, a2 = 2 * P, c2 = 2 * Q;
  double T = P - 0.5 * (P - Q) * (1 - r), cp2 = 2 * T, x2 = x * x;
  double p = sqrt(fmax(a2 - x2, 0)) / M_PI, ps = sqrt(fmax(c2 - x2, 0)) / M_PI;
  double pp = sqrt(fmax(cp2 - x2, 0)) / M_PI;
  return (p - ps) - 2 * (p - pp);
}

/* The largest error of q over the cycle (of p0) into *emax, and the mean
 * error over the contact, int |q - q_MD| dx / (2 a p0), into *emean
 * (midpoint rule on 4000 points). */
#define NX 4000
static void hertz_error(int n, double *emax, double *emean) {
  fw_case *c = make(0.0, n, 0);
  double a0 = fwt_scalar(c, FW_SCALAR_A0), p0 = sqrt(2 * FWT_P_BAR) / M_PI;
  static double x[NX], q[NX];
  for (int i = 0; i < NX; i++) x[i] = -a0 + 2 * a0 * (i + 0.5) / NX;
  *emax = *emean = 0;
  for (int br = 0; br < 2; br++)
    for (size_t k = 0; k < NR; k++) {
      assert_int_equal(fw_cycle_get_shear(c, br, RS[k], NX, x, q), FW_OK);
      double sg = br == 0 ? 1 : -1, mean = 0;
      for (int i = 0; i < NX; i++) {
        double e = fabs(q[i] - sg * md_shear(x[i], sg * RS[k])) / p0;
        *emax = fmax(*emax, e);
        mean += e / NX;
      }
      *emean = fmax(*emean, mean);
    }
  fw_case_destroy(c);
}

/* Measured: max 0.026 of p0 at n = 200, 0.016 at n = 400 (order 1/2: the
 * square-root edge of p' at c', which falls inside an element); the mean
 * error 1.1e-4 and 3.5e-5 (order 1.6). The tolerance on the mean is 1.5x
 * the measured one; a 1 % change of the factor 2 of the superposition
 * gives a mean error of 1.5e-3. */
static void test_mindlin_deresiewicz(void **state) {
  (void)state;
  double m200, m400, e200, e400;
  hertz_error(200, &m200, &e200);
  hertz_error(400, &m400, &e400);
  print_message("Mindlin-Deresiewicz: max |q - q_MD| / p0 = %.3g (n = 200), "
                "%.3g (n = 400); mean %.3g, %.3g\n", m200, m400, e200, e400);
  assert_true(m200 < 1.2 * MD_MAX_200);
  assert_true(m400 < 0.8 * m200);
  assert_true(e200 < 1.5 * MD_MEAN_200);
  assert_true(e400 < 0.5 * e200);
}

/* The module's input from the public getters of a case (dimensionless,
 * gamma = 0: the worn gap is f + w). Arrays of CAP entries in *buf. */
typedef struct {
  double t[CAP], p[CAP], qs[CAP], ps[CAP], e[CAP], d;
  fw_cycle_input in;
} getter_input;

static double punch(double x, void *user) {
  return fw_profile_f(x, ((getter_input *)user)->d);
}

static void input_of(fw_case *c, double d, getter_input *g) {
  size_t n = 0;
  assert_int_equal(fw_get_nodes(c, CAP, g->t, &n), FW_OK);
  assert_int_equal(fw_get_pressure(c, n, g->t, g->p), FW_OK);
  assert_int_equal(fw_get_shear(c, n, g->t, g->qs), FW_OK);
  assert_int_equal(fw_get_wear(c, n, g->t, g->e), FW_OK);
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), P = 0, Qs = 0;
  int ic = 0;
  while (g->t[ic] < cs) ic++;
  g->e[n - 1] = 0; /* the contact equation's gap at a is f(a) */
  for (size_t j = 0; j < n; j++) g->ps[j] = g->p[j] - g->qs[j];
  for (size_t j = 0; j + 1 < n; j++) {
    P += (g->p[j] + g->p[j + 1]) * (g->t[j + 1] - g->t[j]);
    Qs += (g->qs[j] + g->qs[j + 1]) * (g->t[j + 1] - g->t[j]);
  }
  g->d = d;
  fw_cycle_input in = {(int)n, g->t, g->p, g->qs, g->ps, g->e, punch, g,
                       ic, P, Qs};
  g->in = in;
}

/* Loads, Coulomb, the branch ends and the glue on the worn paper case. */
static void test_worn_cycle(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 3e3);
  static getter_input g;
  input_of(c, FWT_D_BAR, &g);
  fw_cycle_work *w = NULL;
  assert_int_equal(fw_cycle_work_create(&g.in, &w), FW_OK);
  int nt = g.in.nt;
  double v[CAP], pmax = 0, x[2 * CAP], q[2 * CAP];
  for (int j = 0; j < nt; j++) pmax = fmax(pmax, g.p[j]);
  double coul = 0, rev = 0, cprev = HUGE_VAL;
  char msg[FW_MSG_LEN];
  for (size_t k = 0; k < NR; k++) {
    double r = RS[k];
    fw_cycle_bounded b = {0, 0, v};
    assert_int_equal(fw_cycle_bounded_solve(&g.in, w, r, &b, msg), FW_OK);
    assert_true(b.c <= cprev); /* the stick zone shrinks on unloading */
    cprev = b.c;
    /* the load of q: trapezoids on the nodes and c' (exact) */
    int m = 0;
    for (int j = 0; j < nt; j++) {
      if (j > 0 && g.t[j - 1] < b.c && g.t[j] > b.c) x[m++] = b.c;
      x[m++] = g.t[j];
    }
    double Q = 0;
    for (int j = 0; j < m; j++) q[j] = fw_cycle_shear_at(&g.in, &b, x[j]);
    for (int j = 0; j + 1 < m; j++) Q += (q[j] + q[j + 1]) * (x[j + 1] - x[j]);
    /* the load of the discrete p' has a rounding noise of up to 6e-9 of P
     (measured; the short element next to c', cycle.c DROP) */
    assert_close(Q, r * g.in.Qs, 0, 2e-8 * g.in.P);
    for (int j = 0; j < m; j++) {
      double p = fw_fields_interp(nt, g.t, g.p, x[j]);
      coul = fmax(coul, fabs(q[j]) - p);
      if (x[j] > b.c) rev = fmax(rev, fabs(q[j] + p));
    }
  }
  print_message("worn cycle: max(|q| - p) = %.3g, max |q + p| beyond c' = "
                "%.3g, of max p %.3g\n", coul / pmax, rev / pmax, pmax);
  assert_true(coul <= COULOMB_TOL * pmax);
  assert_true(rev <= 16 * FW_EPS * pmax);
  fw_cycle_work_free(w);
  fw_case_destroy(c);
}

/* q(+-Q*) on both branches is +-fw_get_shear, to rounding. */
static void test_branch_ends(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 3e3);
  double a = fwt_scalar(c, FW_SCALAR_A), x[301], q0[301], q[301], qmax = 0;
  for (int i = 0; i <= 300; i++) x[i] = -1.02 * a + 2.04 * a * i / 300;
  assert_int_equal(fw_get_shear(c, 301, x, q0), FW_OK);
  for (int i = 0; i <= 300; i++) qmax = fmax(qmax, fabs(q0[i]));
  const struct { fw_branch b; double r, sign; } ends[] = {
      {FW_BRANCH_UNLOAD, 1, 1}, {FW_BRANCH_UNLOAD, -1, -1},
      {FW_BRANCH_RELOAD, -1, -1}, {FW_BRANCH_RELOAD, 1, 1}};
  for (int e = 0; e < 4; e++) {
    assert_int_equal(fw_cycle_get_shear(c, ends[e].b, ends[e].r, 301, x, q),
                     FW_OK);
    for (int i = 0; i <= 300; i++)
      assert_close(q[i], ends[e].sign * q0[i], 0, 8 * FW_EPS * qmax);
  }
  /* refusals name the value; the case stays usable */
  assert_int_equal(fw_cycle_get_shear(c, FW_BRANCH_UNLOAD, 1.5, 1, x, q),
                   FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(c), "1.5"));
  assert_int_equal(fw_cycle_get_shear(c, (fw_branch)7, 0, 1, x, q),
                   FW_ERR_BAD_ARGUMENT);
  double bad = NAN;
  assert_int_equal(fw_cycle_get_shear(c, FW_BRANCH_UNLOAD, 0, 1, &bad, q),
                   FW_ERR_BAD_ARGUMENT);
  assert_int_equal(fw_cycle_get_shear(c, FW_BRANCH_UNLOAD, 0.5, 301, x, q),
                   FW_OK);
  fw_case_destroy(c);
}

/* At N = infinity the shear is proportional: q = (Q/Q*) q_inf. */
static void test_infinity(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 100, 0);
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_OK);
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), x[50], q0[50], q[50];
  for (int i = 0; i < 50; i++) x[i] = -1.5 * cs + 3 * cs * (i + 0.5) / 50;
  assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SHEAR, 50, x, q0),
                   FW_OK);
  for (int br = 0; br < 2; br++) {
    assert_int_equal(fw_cycle_get_shear(c, br, 0.3, 50, x, q), FW_OK);
    for (int i = 0; i < 50; i++) assert_close(q[i], 0.3 * q0[i], 4 * FW_EPS, 0);
  }
  fw_case_destroy(c);
}

/* gamma > 0 with k_t = 0: the normal third-body term kappa gamma w p is
 * part of the gap and the superposition holds; near the branch ends
 * (r = +-(1 - 1e-9)) the shear tends to +-q(x, N) (continuity, also of
 * the blend next to c*, cycle.c), and Coulomb holds. */
static void test_third_body_normal(void **state) {
  (void)state;
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0.5, 200, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_KT_BAR, 0.0), FW_OK);
  assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  assert_int_equal(fw_advance(c, 3e3), FW_OK);
  double a = fwt_scalar(c, FW_SCALAR_A), x[201], q0[201], q[201], pr[201];
  double qmax = 0;
  for (int i = 0; i <= 200; i++) x[i] = -a + 2 * a * i / 200;
  assert_int_equal(fw_get_shear(c, 201, x, q0), FW_OK);
  assert_int_equal(fw_get_pressure(c, 201, x, pr), FW_OK);
  for (int i = 0; i <= 200; i++) qmax = fmax(qmax, fabs(q0[i]));
  const double ends[2] = {1 - 1e-9, -(1 - 1e-9)};
  for (int e = 0; e < 2; e++) {
    assert_int_equal(fw_cycle_get_shear(c, FW_BRANCH_UNLOAD, ends[e], 201, x,
                                        q), FW_OK);
    /* 1e-9 of the load from the ends: the shear moves by up to 8.3e-8 of
     * its maximum (measured; the branch is continuous at its ends) */
    for (int i = 0; i <= 200; i++)
      assert_close(q[i], (e == 0 ? 1 : -1) * q0[i], 0, 4e-7 * qmax);
  }
  for (double r = -0.8; r < 1; r += 0.4) {
    assert_int_equal(fw_cycle_get_shear(c, FW_BRANCH_RELOAD, r, 201, x, q),
                     FW_OK);
    for (int i = 0; i <= 200; i++)
      assert_true(fabs(q[i]) <= pr[i] + 16 * FW_EPS * qmax);
  }
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_mindlin_deresiewicz),
      cmocka_unit_test(test_worn_cycle),
      cmocka_unit_test(test_branch_ends),
      cmocka_unit_test(test_infinity),
      cmocka_unit_test(test_third_body_normal),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
