/* The third body (gamma > 0) checked from the outside: the equations of the
 * paper's scheme evaluated with this file's own quadrature of the getters'
 * values at the nodes fw_get_nodes gives, along evolutions where the layer
 * matters (soft, thick layers: kappa-bar and k_t-bar in the hundreds, gamma
 * 0.85 to 0.9: by N = 1e3 to 3e4, kappa gamma w p reaches 60 to 110 % of
 * (1 - gamma) w, and gamma k_t p w 0.2 to 25 % of s, as printed):
 *   (6.2)  int_0^a ln|(a^2 - t^2)/(x^2 - t^2)| p dt + kappa gamma w p
 *          + (1 - gamma) w - f(a) + f(x) = 0 at the collocation nodes,
 *          and int_0^a p dx = P/2;
 *   (6.4)  s = int_0^a ln|(x^2 - t^2)/(c*^2 - t^2)| q dt + gamma k_t p w in
 *          the slip zones;
 *   (6.3)  w(N+1) - w(N) = K_w [|s(N+1)| p(N+1) + |s(N)| p(N)] over every
 *          cycle of fw_step_cycle, at the fixed nodes;
 *   W(N) = int_{c*}^{a} w dx by a fine trapezoid rule of the wear getter.
 * The log integrals are exact for the piecewise-linear p, q the getters
 * interpolate (fw_verify.h), so the residuals are at the rounding and Newton
 * floor (the tolerances below). A case built with kappa-bar or k_t-bar 1 %
 * off, checked against the nominal value, leaves residuals of (6.2) of
 * 2e-7 to 1e-6 of f(a) over single cycles and 2e-4 to 6e-4 after fw_advance,
 * of (6.4) 5e-4 to 2.5e-3 of max |s|: 200 to 1e7 times the tolerances.
 * test_one_percent_is_seen asserts that they exceed 10x the tolerance, so a
 * 1 % error of either coefficient fails these tests. */
#include "fw_verify.h"

/* Tolerances: about 3x the largest residual measured on the four runs of
 * test_equations_hold (printed by it). Single cycles solve Newton to 1e-12;
 * fw_advance (default FW_RTOL = 1e-4) to a fraction of its tolerance, which
 * leaves larger residuals. */
#define TOL_62_CYCLE 4e-12 /* (6.2), of f(a); measured 1.2e-12 (the punch
                             at n = 120, whose initial edge element is a
                             fraction of the mesh's finest) */
#define TOL_62_ADV 1.2e-8  /* (6.2), of f(a); measured 4.1e-9 (Hertz; fw_advance
                              stops Newton at 1e-3 of FW_RTOL) */
#define TOL_64 1.5e-10     /* (6.4), of max |s|; measured 4.7e-11 */
#define TOL_63 3e-14       /* (6.3), of the cycle's largest increment of w;
                              measured 1.1e-14 */
#define TOL_LOAD_CYCLE 1e-13 /* of P/2; measured 2.6e-14 (3.0e-15 when each
                                cycle factorised its own Jacobian; the
                                chord steps on an earlier cycle's factors
                                meet the load to Newton's 1e-12) */
#define TOL_LOAD_ADV 1.5e-9  /* of P/2; measured 4.3e-10 */
#define TOL_W 4e-8 /* of W: the fine trapezoid's own error; measured 1.4e-8 */

typedef struct {
  const char *what;
  double P, Q, Kw, d, kappa, kt, gamma;
} layer_case;

/* The paper's punch with a soft thick layer, and a Hertz cylinder (d = 0)
 * with another load, slip ratio and layer. */
static const layer_case CASES[] = {
    {"punch, kappa 300, k_t 300, gamma 0.9", 0.631e-5, 0.31e-5, 0.0495,
     0.002, 300, 300, 0.9},
    {"Hertz, kappa 200, k_t 500, gamma 0.85", 1.2e-5, 0.3e-5, 0.0495, 0.0,
     200, 500, 0.85},
};

static fw_case *make(const layer_case *L, int n, double kfac, double ktfac) {
  const fwv_kv kv[] = {{FW_P_BAR, L->P},
                       {FW_Q_BAR, L->Q},
                       {FW_KW_BAR, L->Kw},
                       {FW_D_BAR, L->d},
                       {FW_KAPPA_BAR, L->kappa * kfac},
                       {FW_KT_BAR, L->kt * ktfac},
                       {FW_GAMMA, L->gamma},
                       {FW_NODES, n},
                       {FW_SCHEME, FW_SCHEME_BDF2}};
  return fwv_case(kv, sizeof kv / sizeof kv[0]);
}

typedef struct { double r62, r64, load, W, tb62, tb64; } residuals;

/* Residuals of (6.2), (6.4), the load and W of a snapshot against the
 * nominal coefficients of L (relative as documented at the top); tb62, tb64
 * the size of the third-body terms against those they modify. */
static residuals check_state(const layer_case *L, const fwv_state *S) {
  residuals r = {0, 0, 0, 0, 0, 0};
  size_t n = S->n;
  double a = S->t[n - 1], fa = fwv_punch_f(L->d, a);
  double Ia = fwv_log_int(n, S->t, S->p, a);
  double Ic = fwv_log_int(n, S->t, S->q, S->cstar);
  double smax = 0, wmax = 0;
  for (size_t i = 0; i < n; i++) {
    smax = fmax(smax, fabs(S->s[i]));
    wmax = fmax(wmax, S->w[i]);
  }
  /* the collocation nodes: all but a (the moving node b's wear is
   * interpolated by the getter on the fixed mesh, so it is left out) */
  for (size_t i = 0; i + 2 < n; i++) {
    double x = S->t[i], p = S->p[i], w = S->w[i];
    double tb = L->kappa * L->gamma * w * p;
    double R = Ia - fwv_log_int(n, S->t, S->p, x) + tb + (1 - L->gamma) * w -
               fa + fwv_punch_f(L->d, x);
    r.r62 = fmax(r.r62, fabs(R) / fa);
    if (wmax > 0) r.tb62 = fmax(r.tb62, tb / ((1 - L->gamma) * wmax));
    if (x > S->cstar && smax > 0) {
      double tbs = L->gamma * L->kt * p * w;
      double s = fwv_log_int(n, S->t, S->q, x) - Ic + tbs;
      r.r64 = fmax(r.r64, fabs(S->s[i] - s) / smax);
      r.tb64 = fmax(r.tb64, fabs(tbs) / smax);
    }
  }
  r.load = fabs(fwv_trapz(n, S->t, S->p) - 0.5 * L->P) / (0.5 * L->P);
  return r;
}

/* W(N) against the trapezoid rule of the wear getter on 20000 elements of
 * [c*, a] (relative). */
static double check_W(fw_case *c, const fwv_state *S) {
  enum { K = 20000 };
  static double x[K + 1], w[K + 1];
  for (int k = 0; k <= K; k++) x[k] = S->cstar + (S->a - S->cstar) * k / K;
  x[K] = S->a;
  assert_int_equal(fw_get_wear(c, K + 1, x, w), FW_OK);
  double W = fwv_trapz(K + 1, x, w);
  return S->W > 0 ? fabs(S->W - W) / S->W : fabs(W);
}

/* (6.3) over one cycle at the fixed nodes both states share inside their
 * active contact (not b, not a): max residual of the increment, relative. */
static double check_cycle(const layer_case *L, const fwv_state *S0,
                          const fwv_state *S1) {
  double dmax = 0, rmax = 0;
  size_t n = S0->n < S1->n ? S0->n : S1->n;
  for (size_t k = 0; k + 2 < n; k++) {
    if (S0->t[k] != S1->t[k]) break;
    double inc = S1->w[k] - S0->w[k];
    double want = L->Kw * (fabs(S1->s[k]) * S1->p[k] + fabs(S0->s[k]) * S0->p[k]);
    dmax = fmax(dmax, fabs(want));
    rmax = fmax(rmax, fabs(inc - want));
  }
  return dmax > 0 ? rmax / dmax : rmax;
}

static fwv_state S0, S1;

/* The worst residuals of a run: [0] over its single cycles, [1] over its
 * fw_advance states. */
typedef struct { double r62[2], r64, r63, load[2], W; } worst;

static void keep(worst *m, const residuals *r, int adv) {
  m->r62[adv] = fmax(m->r62[adv], r->r62);
  m->r64 = fmax(m->r64, r->r64);
  m->load[adv] = fmax(m->load[adv], r->load);
}

/* An evolution: 30 cycles of the paper's scheme (6.3), each checked, then
 * fw_advance to N = 1e3 and 3e4 (residuals of (6.2), (6.4) hold whatever
 * the time scheme). Returns the worst residuals of the run, checked against
 * the nominal coefficients of L. */
static worst evolve(const layer_case *L, int n, double kfac, double ktfac,
                    int verbose) {
  fw_case *c = make(L, n, kfac, ktfac);
  worst m = {{0, 0}, 0, 0, {0, 0}, 0};
  residuals r;
  fwv_snapshot(c, &S0);
  for (int k = 1; k <= 30; k++) {
    assert_int_equal(fw_step_cycle(c), FW_OK);
    fwv_snapshot(c, &S1);
    m.r63 = fmax(m.r63, check_cycle(L, &S0, &S1));
    r = check_state(L, &S1);
    keep(&m, &r, 0);
    m.W = fmax(m.W, check_W(c, &S1));
    S0 = S1;
  }
  const double Ns[] = {1e3, 3e4};
  for (size_t j = 0; j < 2; j++) {
    assert_int_equal(fw_advance(c, Ns[j]), FW_OK);
    fwv_snapshot(c, &S1);
    r = check_state(L, &S1);
    keep(&m, &r, 1);
    m.W = fmax(m.W, check_W(c, &S1));
    if (verbose)
      print_message("%s, n = %d, N = %g: third-body terms %.2g of (1-gamma) "
                    "w, %.2g of s\n", L->what, n, S1.N, r.tb62, r.tb64);
  }
  if (verbose)
    print_message("%s, n = %d (kappa x %g, k_t x %g): (6.2) %.2g (cycles), "
                  "%.2g (advance), (6.4) %.2g, (6.3) %.2g, load %.2g, %.2g, "
                  "W %.2g\n",
                  L->what, n, kfac, ktfac, m.r62[0], m.r62[1], m.r64, m.r63,
                  m.load[0], m.load[1], m.W);
  fw_case_destroy(c);
  return m;
}

static void test_equations_hold(void **state) {
  (void)state;
  const int ns[] = {60, 120};
  for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++)
    for (size_t j = 0; j < 2; j++) {
      worst m = evolve(&CASES[i], ns[j], 1, 1, 1);
      assert_true(m.r62[0] <= TOL_62_CYCLE);
      assert_true(m.r62[1] <= TOL_62_ADV);
      assert_true(m.r64 <= TOL_64);
      assert_true(m.r63 <= TOL_63);
      assert_true(m.load[0] <= TOL_LOAD_CYCLE);
      assert_true(m.load[1] <= TOL_LOAD_ADV);
      assert_true(m.W <= TOL_W);
    }
}

/* The same checks on cases built with kappa-bar, then k_t-bar, 1 % off:
 * against the nominal coefficients they fail by a wide margin. */
static void test_one_percent_is_seen(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++) {
    worst mk = evolve(&CASES[i], 60, 1.01, 1, 1);
    assert_true(mk.r62[0] > 10 * TOL_62_CYCLE);
    assert_true(mk.r62[1] > 10 * TOL_62_ADV);
    worst mt = evolve(&CASES[i], 60, 1, 1.01, 1);
    assert_true(mt.r64 > 10 * TOL_64);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_equations_hold),
      cmocka_unit_test(test_one_percent_is_seen),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
