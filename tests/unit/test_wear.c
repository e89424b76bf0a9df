/* Unit tests of wear.c: the wear step (6.3) in blocks of cycles with the
 * trapezoid rule (the paper's scheme with dN for 1) and variable-step BDF2,
 * and the acceptance of a step.
 *
 * Independent references:
 *  - the exact invariance of the model under K_w -> 2 K_w, N -> N/2 (K_w and
 *    N enter (6.3) only as their product): with identical block sequences (every block halved)
 *    the discrete scheme sees the same products K_w dN, so the states agree
 *    to rounding;
 *  - a finer run: blocks of dN cycles against the paper's dN = 1 over
 *    N = 0..2000, and the observed order in dN from three block sizes;
 *  - a twin case that never saw a failed step (a failed step must leave the
 *    state exactly as it was);
 *  - Archard's law: dw/dN = 2 K_w |s| p >= 0, so w(x, N) and W(N) never
 *    decrease. */
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"
#include "fw_test_snapshot.h"

#define CAP 8192

static fw_case *make(double Q, double gamma, int n, int scheme, double Kw) {
  fw_params *p = fwt_paper_params(Q, gamma, n, scheme);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_KW_BAR, Kw), FW_OK);
  assert_int_equal(fw_params_set(p, FW_MU, 0.8), FW_OK); /* for sigma_xx */
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  return c;
}

/* ------------------------------------------------------------ K_w N */

static double absmax(const double *v, int n) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
  return m;
}

/* Doubling K_w and halving every block gives the same state: a, W, c*, the
 * nodes and the p, q, s, w, sigma profiles agree to 4 eps of their maxima
 * (the scheme multiplies K_w and dN once: 2 K_w x dN/2 = K_w dN exactly in
 * binary floating point, so the two runs are in fact bit-identical; 4 eps
 * allows a reassociation), N is halved exactly, and so is the last block.
 * Both schemes, gamma = 0 and 0.5, a block sequence that varies (BDF2 sees
 * changing step ratios) and reaches N = 20000. */
static void test_kw_n_invariance(void **state) {
  (void)state;
  double blocks[64];
  int nb = 0;
  const double head[] = {1, 1, 1, 2, 3, 5, 8, 10, 10, 25, 50, 40, 60};
  for (size_t i = 0; i < sizeof head / sizeof head[0]; i++) blocks[nb++] = head[i];
  for (double N = 216; N < 20000 && nb < 64; N *= 1.1) blocks[nb++] = 0.1 * N;
  static snapshot sa, sb;
  for (int scheme = 0; scheme < 2; scheme++)
    for (int g = 0; g < 2; g++) {
      fw_case *a = make(FWT_Q_BAR_HI, 0.5 * g, 60, scheme, FWT_KW_BAR);
      fw_case *b = make(FWT_Q_BAR_HI, 0.5 * g, 60, scheme, 2 * FWT_KW_BAR);
      for (int k = 0; k < nb; k++) {
        assert_int_equal(fw_step_block(a, blocks[k]), FW_OK);
        assert_int_equal(fw_step_block(b, 0.5 * blocks[k]), FW_OK);
      }
      snap(a, &sa);
      snap(b, &sb);
      assert_true(sb.scalar[FW_SCALAR_N] == 0.5 * sa.scalar[FW_SCALAR_N]);
      assert_true(sb.scalar[FW_SCALAR_DN_LAST] ==
                  0.5 * sa.scalar[FW_SCALAR_DN_LAST]);
      const fw_scalar same[] = {FW_SCALAR_A, FW_SCALAR_C_STAR, FW_SCALAR_W,
                                FW_SCALAR_W_REMOVED, FW_SCALAR_P_MAX,
                                FW_SCALAR_A_INF, FW_SCALAR_W_REMOVED_INF};
      for (size_t k = 0; k < sizeof same / sizeof same[0]; k++)
        assert_close(sb.scalar[same[k]], sa.scalar[same[k]], 4 * FW_EPS, 0);
      assert_true(sa.scalar[FW_SCALAR_W] > 0);
      assert_int_equal(sa.nnodes, sb.nnodes);
      for (size_t j = 0; j < sa.nnodes; j++)
        assert_close(sb.nodes[j], sa.nodes[j], 4 * FW_EPS, 0);
      for (int f = 0; f < 5; f++) {
        double m = absmax(sa.field[f], NX);
        for (int i = 0; i < NX; i++)
          assert_close(sb.field[f][i], sa.field[f][i], 0, 4 * FW_EPS * m);
      }
      print_message("scheme %d gamma %.1f: K_w N twin bit-identical: %s\n",
                    scheme, 0.5 * g,
                    memcmp(sa.field, sb.field, sizeof sa.field) ? "no" : "yes");
      fw_case_destroy(a);
      fw_case_destroy(b);
    }
}

/* ------------------------------------------------------------ time steps */

/* A state at N = NEND of the paper's case (Q_bar = 0.31e-5, gamma = 0,
 * n = 60): a, W and w, p on NP points of [0, 0.95 a0] (inside the contact
 * all the time, away from the edge element). */
#define NEND 2000.0
#define NP 41
typedef struct { double a, W, w[NP], p[NP]; } tstate;

static void run_to(int scheme, double dN, tstate *o) {
  fw_case *c = make(FWT_Q_BAR_HI, 0, 60, scheme, FWT_KW_BAR);
  long K = lround(NEND / dN);
  for (long k = 0; k < K; k++) {
    int st = (scheme == FW_SCHEME_TRAPEZOID && dN == 1) ? fw_step_cycle(c)
                                                        : fw_step_block(c, dN);
    assert_int_equal(st, FW_OK);
  }
  double N, a0, x[NP];
  assert_int_equal(fw_get_cycles(c, &N), FW_OK);
  assert_close(N, NEND, 1e-12, 0);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &a0), FW_OK);
  for (int i = 0; i < NP; i++) x[i] = 0.95 * a0 * i / (NP - 1.0);
  assert_int_equal(fw_get_half_width(c, &o->a), FW_OK);
  assert_int_equal(fw_get_wear_volume(c, &o->W), FW_OK);
  assert_int_equal(fw_get_wear(c, NP, x, o->w), FW_OK);
  assert_int_equal(fw_get_pressure(c, NP, x, o->p), FW_OK);
  fw_case_destroy(c);
}

typedef struct { double a, W, w, p; } terr;

static terr diff(const tstate *s, const tstate *ref) {
  terr e;
  e.a = fabs(s->a - ref->a) / ref->a;
  e.W = fabs(s->W - ref->W) / ref->W;
  double dw = 0, dp = 0;
  for (int i = 0; i < NP; i++) {
    dw = fmax(dw, fabs(s->w[i] - ref->w[i]));
    dp = fmax(dp, fabs(s->p[i] - ref->p[i]));
  }
  e.w = dw / absmax(ref->w, NP);
  e.p = dp / absmax(ref->p, NP);
  return e;
}

static tstate REF; /* dN = 1 (fw_step_cycle), computed once */
static int ref_setup(void **state) {
  (void)state;
  run_to(FW_SCHEME_TRAPEZOID, 1.0, &REF);
  return 0;
}

static void agree(int scheme, const terr *tol) {
  tstate s;
  run_to(scheme, 10.0, &s);
  terr e = diff(&s, &REF);
  print_message("%s dN = 10 vs dN = 1 at N = 2000: a %.3g, W %.3g, w %.3g, "
                "p %.3g\n", scheme ? "BDF2" : "trapezoid", e.a, e.W, e.w, e.p);
  assert_true(e.a <= tol->a);
  assert_true(e.W <= tol->W);
  assert_true(e.w <= tol->w);
  assert_true(e.p <= tol->p);
}

/* Trapezoid blocks dN = 10 agree with the paper's dN = 1 at N = 2000 (n = 60,
 * Q_bar = 0.31e-5, gamma = 0): relative errors of a and W, and of w, p on
 * [0, 0.95 a0] relative to their maxima. The error left is at the level
 * of the moving edge's discrete events, where its dependence on dN is no
 * longer visible (see the next tests; the orders in dN are measured in
 * tests/verify/test_orders_exits.c), so the tolerance is the measured
 * dN = 10 error times 3: measured a 7.1e-8, W 8.11e-7, w 1.4e-7,
 * p 9.05e-8. */
static void test_trapezoid_blocks_agree_with_cycles(void **state) {
  (void)state;
  const terr tol = {3 * 7.1e-8, 3 * 8.11e-7, 3 * 1.4e-7, 3 * 9.05e-8};
  agree(FW_SCHEME_TRAPEZOID, &tol);
}

/* BDF2 blocks dN = 10 likewise (first step a trapezoid step, then BDF2 with
 * ratio 1): measured a 1.1e-7, W 1.29e-6, w 2.77e-7, p 1.26e-7; tolerance 3x
 * measured. */
static void test_bdf2_blocks_agree_with_cycles(void **state) {
  (void)state;
  const terr tol = {3 * 1.1e-7, 3 * 1.29e-6, 3 * 2.77e-7, 3 * 1.26e-7};
  agree(FW_SCHEME_BDF2, &tol);
}

/* Block errors against dN = 1 at N = 2000 for dN = 20, 10, 5, both schemes.
 * Both schemes are second order for a smooth solution, but here the error
 * left is at the level of the moving edge's discrete events (fixed nodes
 * joining the unknowns at step boundaries), about 1e-7 of a, where the
 * dN-dependence is no longer visible: measured trapezoid 1.16e-7, 7.1e-8,
 * 3.3e-8, BDF2 7.0e-8, 1.1e-7, 4.2e-8 (relative). (Before the wear history
 * at the moving node b was read back consistently, the errors were 1.1e-4,
 * 6.4e-5, 2.0e-5: first order, from a jump at every step start.) Asserted:
 * every error below 3e-7, 2.5x the largest measured, which still fails by
 * two orders of magnitude on that inconsistency. */
static void test_block_errors_at_event_floor(void **state) {
  (void)state;
  const double dns[3] = {20, 10, 5};
  for (int scheme = 0; scheme < 2; scheme++) {
    double e[3];
    for (int k = 0; k < 3; k++) {
      tstate s;
      run_to(scheme, dns[k], &s);
      e[k] = diff(&s, &REF).a;
    }
    print_message("%s: a(2000) errors dN = 20, 10, 5: %.3g %.3g %.3g\n",
                  scheme ? "BDF2" : "trapezoid", e[0], e[1], e[2]);
    for (int k = 0; k < 3; k++) assert_true(e[k] <= 3e-7);
  }
}

/* ------------------------------------------------------------ failed steps */

/* A refused step leaves every getter's output bit for bit as it was, and the
 * case steps on afterwards exactly like a twin that never saw the refusal.
 * Provoked: (a) a trapezoid block dN = 2e4 at N = 2e4 (n = 80, Q_bar =
 * 0.788e-6): Newton fails, FW_ERR_NO_CONVERGENCE; (b) dN = 1e8: likewise,
 * FW_ERR_NO_CONVERGENCE; (c) gamma = 0.5, dN = 1e10: the third-body term
 * makes the pointwise wear equation unsolvable, FW_ERR_STEP_REJECTED;
 * (d) dN = 0, -1, NaN, +inf: FW_ERR_BAD_ARGUMENT. */
static void refused_then_twin(double gamma, double N0, const double *bad,
                              const int *want, int nbad) {
  static snapshot before, after, twin_snap;
  fw_case *c = make(FWT_Q_BAR_LO, gamma, 80, FW_SCHEME_TRAPEZOID, FWT_KW_BAR);
  fw_case *twin = make(FWT_Q_BAR_LO, gamma, 80, FW_SCHEME_TRAPEZOID, FWT_KW_BAR);
  assert_int_equal(fwt_run_blocks(c, N0, 0.02, 0, NULL, NULL, NULL), FW_OK);
  assert_int_equal(fwt_run_blocks(twin, N0, 0.02, 0, NULL, NULL, NULL), FW_OK);
  snap(c, &before);
  for (int k = 0; k < nbad; k++) {
    int st = fw_step_block(c, bad[k]);
    if (st != want[k])
      print_error("dN = %g: status %d (%s), want %d\n", bad[k], st,
                  fw_case_errmsg(c), want[k]);
    assert_int_equal(st, want[k]);
    assert_true(strlen(fw_case_errmsg(c)) > 0);
    snap(c, &after);
    same_bits(&before, &after);
  }
  /* it still steps, exactly as the twin does */
  const double next[4] = {1, 50, 100, 200};
  for (int k = 0; k < 4; k++) {
    assert_int_equal(fw_step_block(c, next[k]), FW_OK);
    assert_int_equal(fw_step_block(twin, next[k]), FW_OK);
  }
  assert_string_equal(fw_case_errmsg(c), "");
  snap(c, &after);
  snap(twin, &twin_snap);
  same_bits(&after, &twin_snap);
  fw_case_destroy(c);
  fw_case_destroy(twin);
}

static void test_refused_step_leaves_state_unchanged(void **state) {
  (void)state;
  const double bad0[] = {2e4, 1e8, 0, -1, NAN, HUGE_VAL, -HUGE_VAL};
  const int want0[] = {FW_ERR_NO_CONVERGENCE, FW_ERR_NO_CONVERGENCE,
                       FW_ERR_BAD_ARGUMENT,  FW_ERR_BAD_ARGUMENT,
                       FW_ERR_BAD_ARGUMENT,  FW_ERR_BAD_ARGUMENT,
                       FW_ERR_BAD_ARGUMENT};
  refused_then_twin(0.0, 2e4, bad0, want0, 7);
  const double bad1[] = {1e10};
  const int want1[] = {FW_ERR_STEP_REJECTED};
  refused_then_twin(0.5, 200, bad1, want1, 1);
  /* NULL handle */
  assert_int_equal(fw_step_block(NULL, 1), FW_ERR_NULL);
  assert_int_equal(fw_step_cycle(NULL), FW_ERR_NULL);
}

/* ------------------------------------------------------------ monotone */

/* Wear at every fixed mesh node (fw_disc.h: the nodes the wear lives on)
 * and W after every step, against the previous step.
 * Tolerance, per node and step: the solver accepts a step when its Newton
 * updates stagnate below FW_NEWTON_FLOOR (fw_disc.h) in the scaled pressure
 * (p-bar / a0), and the wear responds to a pressure error dp through
 * w = B + h |s| p with h <= 2 K_w dN (both schemes), so a converged step may
 * move w by up to 2 K_w-bar dN |s-bar| 1e-8 a0 (the slip taken at both ends
 * of the step), plus 1e-13 of w_max for rounding. W: the same bound
 * integrated, taken as the largest nodal bound times the slip-zone width. */
typedef struct {
  double *x, *w0, *w1, *s0, *s1;
  size_t n;
  double a0, W0, worst_w, worst_W, N_worst, worst_ratio;
} mono;

static int mono_hook(fw_case *c, void *ctx) {
  mono *m = ctx;
  double W, N, dN, Kw = FWT_KW_BAR, ainf;
  assert_int_equal(fw_get_wear(c, m->n, m->x, m->w1), FW_OK);
  assert_int_equal(fw_get_slip(c, m->n, m->x, m->s1), FW_OK);
  assert_int_equal(fw_get_wear_volume(c, &W), FW_OK);
  assert_int_equal(fw_get_cycles(c, &N), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_DN_LAST, &dN), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A_INF, &ainf), FW_OK);
  double wmax = absmax(m->w1, (int)m->n), tmax = 0;
  for (size_t i = 0; i < m->n; i++) {
    double tol = 2 * Kw * dN * fmax(fabs(m->s0[i]), fabs(m->s1[i])) *
                     FW_NEWTON_FLOOR * m->a0 + 1e-13 * wmax;
    tmax = fmax(tmax, tol);
    double d = m->w1[i] - m->w0[i];
    if (d < 0 && -d / tol > m->worst_ratio) {
      m->worst_ratio = -d / tol;
      m->worst_w = d / wmax;
      m->N_worst = N;
    }
    m->w0[i] = m->w1[i];
    m->s0[i] = m->s1[i];
  }
  double Wtol = tmax * ainf;
  if (W - m->W0 < 0) m->worst_W = fmax(m->worst_W, (m->W0 - W) / Wtol);
  m->W0 = W;
  return 0;
}

static void mono_init(fw_case *c, mono *m) {
  memset(m, 0, sizeof *m);
  m->n = (size_t)c->disc.mesh.M + 1;
  double **v[] = {&m->x, &m->w0, &m->w1, &m->s0, &m->s1};
  for (int k = 0; k < 5; k++) {
    *v[k] = malloc(m->n * sizeof(double));
    assert_non_null(*v[k]);
  }
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &m->a0), FW_OK);
  for (size_t i = 0; i < m->n; i++) m->x[i] = c->disc.mesh.X[i] * m->a0;
  assert_int_equal(fw_get_wear(c, m->n, m->x, m->w0), FW_OK);
  assert_int_equal(fw_get_slip(c, m->n, m->x, m->s0), FW_OK);
}

static void mono_free(mono *m) {
  free(m->x);
  free(m->w0);
  free(m->w1);
  free(m->s0);
  free(m->s1);
}

/* 3000 paper cycles (fw_step_cycle), n = 60, gamma = 0 and 0.5: no node's
 * wear and not W ever decrease (measured: no decrease at all). */
static void test_wear_non_decreasing_cycles(void **state) {
  (void)state;
  for (int g = 0; g < 2; g++) {
    fw_case *c = make(FWT_Q_BAR_HI, 0.5 * g, 60, FW_SCHEME_TRAPEZOID, FWT_KW_BAR);
    mono m;
    mono_init(c, &m);
    for (int k = 0; k < 3000; k++) {
      assert_int_equal(fw_step_cycle(c), FW_OK);
      mono_hook(c, &m);
    }
    print_message("cycles, gamma %.1f: worst decrease %.3g of w_max (%.3g of "
                  "its tolerance), W: %.3g of its tolerance\n",
                  0.5 * g, m.worst_w, m.worst_ratio, m.worst_W);
    assert_true(m.worst_ratio <= 1);
    assert_true(m.worst_W <= 1);
    mono_free(&m);
    fw_case_destroy(c);
  }
}

/* BDF2 blocks dN = max(1, 0.02 N) to N = 1e6, n = 200, gamma = 0, both Q.
 * Measured worst decrease 2.9e-10 (Q_bar = 0.31e-5) and 1.0e-10 (0.788e-6)
 * of w_max, 0.003 and 0.001 of the bound. (Found: with a shorter edge
 * element the wear once dropped by 8.2e-7 of w_max, 14 times the bound,
 * where the raw slip-zone pressure went negative next to the edge.) */
static void test_wear_non_decreasing_blocks(void **state) {
  (void)state;
  const double Qs[2] = {FWT_Q_BAR_HI, FWT_Q_BAR_LO};
  double worst_w[2], worst_W[2];
  for (int iq = 0; iq < 2; iq++) {
    fw_case *c = make(Qs[iq], 0, 200, FW_SCHEME_BDF2, FWT_KW_BAR);
    mono m;
    mono_init(c, &m);
    assert_int_equal(fwt_run_blocks(c, 1e6, 0.02, 8, NULL, mono_hook, &m),
                     FW_OK);
    print_message("BDF2 blocks, Q_bar %.3g: worst decrease %.3g of w_max at "
                  "N = %.4g (%.3g of its tolerance), W: %.3g of its "
                  "tolerance\n", Qs[iq], m.worst_w, m.N_worst, m.worst_ratio,
                  m.worst_W);
    worst_w[iq] = m.worst_ratio;
    worst_W[iq] = m.worst_W;
    mono_free(&m);
    fw_case_destroy(c);
  }
  for (int iq = 0; iq < 2; iq++) {
    assert_true(worst_w[iq] <= 1);
    assert_true(worst_W[iq] <= 1);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_kw_n_invariance),
      cmocka_unit_test(test_trapezoid_blocks_agree_with_cycles),
      cmocka_unit_test(test_bdf2_blocks_agree_with_cycles),
      cmocka_unit_test(test_block_errors_at_event_floor),
      cmocka_unit_test(test_refused_step_leaves_state_unchanged),
      cmocka_unit_test(test_wear_non_decreasing_cycles),
      cmocka_unit_test(test_wear_non_decreasing_blocks),
  };
  return cmocka_run_group_tests(tests, ref_setup, NULL);
}
