/* The extreme-case matrix (label extreme): one row per case with what must
 * happen, GSL's aborting default error handler in place. A row is either a
 * refusal (by fw_params_set or fw_case_create, with its status code and a
 * phrase of the message that says why or what to change), or a run whose
 * result is checked against something independent of the code under test:
 *   closed forms   a(0) and c* solve the half-width equations (C4) to the
 *                  rounding they allow, d = 0: a(0) = sqrt(2 P-bar),
 *                  c* / a(0) = sqrt(1 - Q* / (mu P)) (Mindlin-Cattaneo);
 *   finer run      the same case at twice the nodes;
 *   asymptote      a(N) -> a_inf, (1 - gamma) W(N) -> (1 - gamma) W_inf;
 *   invariance     K_w N (blocks scaled by 1/factor), gamma as a time scale
 *                  1/(1 - gamma), SI against its dimensionless twin;
 *   exact          Q* = 0: no slip, no wear, the initial contact forever.
 * Every run also checks, after every accepted step, that the results are
 * finite and that W(N) never decreases. Tolerances are the errors measured
 * on this machine (printed in the row's line) with the margin stated at the
 * row; the numbers in the comments are those measurements. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "fretwear.h"
#include "fw_test_cases.h"

#define EPS 2.220446049250313e-16
#define PI 3.14159265358979323846
#define P_BAR FWT_P_BAR
#define MAX_KV 6
#define FWT_NODES_CAP 8192

typedef enum { SET_REFUSED, CREATE_REFUSED, RUNS } expect_t;
typedef enum {
  CK_CLOSED,    /* the closed forms only (plus the run's invariants) */
  CK_FINER,     /* a(N), W(N) against the run at 2n */
  CK_ASYMPTOTE, /* a(N)/a_inf - 1, (1-gamma)W(N)/(1-gamma)W_inf - 1 */
  CK_NO_SLIP,   /* Q* = 0: exact */
  CK_KW_SCALE,  /* K_w x factor, blocks / factor: the same state */
  CK_GAMMA_TIME, /* a(N; gamma) against a((1 - gamma) N; 0) */
  CK_SI_TWIN    /* SI against the dimensionless twin */
} check_t;

typedef struct { int used; fw_param key; double value; } kv;
#define KV(k, v) {1, k, v}

typedef struct {
  const char *what;
  int si;              /* the SI base set instead of the dimensionless one */
  kv over[MAX_KV];     /* values set on top of the base set */
  expect_t expect;
  int code;            /* refusals: the status ... */
  const char *says;    /* ... and a phrase of the message */
  check_t check;
  double Nend, frac;   /* BDF2 blocks max(1, frac N) up to N = Nend */
  double arg;          /* CK_KW_SCALE: the K_w factor */
  double tol_a, tol_W; /* relative tolerances of the check */
} row;

/* The SI base: E* = E / (2 (1 - nu^2)) and the paper's dimensionless case
 * through the corrected scalings (README, correction 3), at radius R. */
#define SI_E 200e9
#define SI_NU 0.3
#define SI_MU 0.5
#define SI_ES (SI_E / (2 * (1 - SI_NU * SI_NU)))
#define SI_P_OF(R) (P_BAR * PI * (R) * SI_ES / 2)
#define SI_Q_OF(R) (SI_MU * SI_P_OF(R) * (1 - FWT_Q_BAR_HI / P_BAR))
#define SI_KW_OF (2 * FWT_KW_BAR / (PI * SI_MU * SI_ES))
#define R_SMALL 1e-7 /* m: a contact 5e-10 m wide */

static const row ROWS[] = {
    /* ---- Q* -> mu P: c* -> d, the c* equation ill-conditioned (its
     * residual is checked for every run). Finer run at N = 1e5, n = 100 vs
     * 200: measured |da|/(a_inf - a0) 6.6e-4, 1.0e-3, 1.1e-3 and |dW|/W
     * 1.8e-3, 2.6e-3, 2.8e-3 (with the stick side graded towards c* and d;
     * before, with [0, d] uniform and 2 elements in [d, c*]: 7.6e-5,
     * 5.0e-3, 7.0e-3 and 3.0e-4, 1.0e-2, 1.4e-2); asserted 1e-2, 2e-2.
     * Against n = 1600, W(1e5) of 0.999999 is 3.7e-3, 8.2e-4, 1.7e-4 off
     * at n = 100, 200, 400 (fw_advance's defaults; before: 2.9e-2, 1.5e-2,
     * 7.0e-3) */
    {"Q*/(mu P) = 0.99", 0, {KV(FW_Q_BAR, 0.01 * P_BAR)}, RUNS, 0, 0,
     CK_FINER, 1e5, 0.05, 0, 1e-2, 2e-2},
    {"Q*/(mu P) = 0.9999", 0, {KV(FW_Q_BAR, 1e-4 * P_BAR)}, RUNS, 0, 0,
     CK_FINER, 1e5, 0.05, 0, 1e-2, 2e-2},
    {"Q*/(mu P) = 0.999999", 0, {KV(FW_Q_BAR, 1e-6 * P_BAR)}, RUNS, 0, 0,
     CK_FINER, 1e5, 0.05, 0, 1e-2, 2e-2},
    /* Hertz with c* -> 0: a_inf = 2.95 a(0), beyond the log capacity of
     * the kernel ln|x^2 - t^2| (the difference form of (6.2) has none).
     * Finer run at N = 1e5, n = 200 vs 400: measured 1.7e-4 (a), 3.1e-4
     * (W) with the slip zone's start graded towards c* (2.3e-2, 6.1e-2
     * before; 5.4e-2, 2.3e-2, 6.0e-3 and 0.135, 5.7e-2, 1.5e-2 at n =
     * 100/200, 200/400, 400/800 before [0, c*] got n / 16 elements);
     * asserted 2.5e-4, 4.6e-4 */
    {"Hertz, Q*/(mu P) = 0.999999", 0,
     {KV(FW_Q_BAR, 1e-6 * P_BAR), KV(FW_D_BAR, 0.0), KV(FW_NODES, 200)}, RUNS,
     0, 0, CK_FINER, 1e5, 0.05, 0, 2.5e-4, 4.6e-4},
    /* ---- Q* -> 0: a thin slip zone (3.4e-4 a(0) at 1e-3), meshed from 38
     * nodes on (91 before the stick side's last element was graded to the
     * slip zone's width it is refused above, 110 before the stick side
     * was graded towards c*) */
    {"Q*/(mu P) = 1e-3, n = 30", 0,
     {KV(FW_Q_BAR, (1 - 1e-3) * P_BAR), KV(FW_NODES, 30)}, CREATE_REFUSED,
     FW_ERR_MESH, "raise nodes to 38", CK_CLOSED, 0, 0, 0, 0, 0},
    /* finer run at N = 1e3 (the running-in of the slip zone), n = 200 vs
     * 400: measured |da|/(a_inf - a0) 2.6e-3, |dW|/W 1.3e-2 (5.7e-2 before
     * the stick side was graded towards c*); asserted 1e-2, 0.1 (against
     * n = 1600, W(1e3) is 1.7 % off at n = 200, 0.40 % at 400; before 8.6 %
     * and 2.4 %) */
    {"Q*/(mu P) = 1e-3, n = 200", 0,
     {KV(FW_Q_BAR, (1 - 1e-3) * P_BAR), KV(FW_NODES, 200)}, RUNS, 0, 0,
     CK_FINER, 1e3, 0.05, 0, 1e-2, 0.1},
    /* the thinnest slip zone accepted (5e-5 a(0)) at the default n = 200
     * (meshed from 67 nodes on; 292 before the stick side's last element
     * was graded to the slip zone's width): finer run at N = 1e3, n = 200
     * vs 400: measured |da|/(a_inf - a0) 9.5e-3, |dW|/W 6.8e-2; asserted
     * 2e-2, 0.15 (against n = 800, W(1e3) is 9.1 % off at n = 200, 1.7 %
     * at 400, second order; the mesh-error estimate says 20 % at 200) */
    {"Q*/(mu P) = 1e-4, n = 200", 0,
     {KV(FW_Q_BAR, (1 - 1e-4) * P_BAR), KV(FW_NODES, 200)}, RUNS, 0, 0,
     CK_FINER, 1e3, 0.05, 0, 2e-2, 0.15},
    /* the bound itself, Q_bar = (1 - 1e-4) P_bar, whose P_bar - Q_bar
     * rounds to 0.99999999999e-4 P_bar: accepted */
    {"Q*/(mu P) = 1e-4, n = 400", 0,
     {KV(FW_Q_BAR, (1 - 1e-4) * P_BAR), KV(FW_NODES, 400)}, RUNS, 0, 0,
     CK_CLOSED, 30, 1.0, 0, 0, 0},
    {"Q*/(mu P) = 1e-5", 0, {KV(FW_Q_BAR, (1 - 1e-5) * P_BAR)},
     CREATE_REFUSED, FW_ERR_DOMAIN, "is below 1e-04", CK_CLOSED, 0, 0, 0, 0, 0},
    /* ---- Q* >= mu P: gross slip */
    {"Q* = mu P (SI)", 1, {KV(FW_Q_STAR, SI_MU * SI_P_OF(0.01))},
     CREATE_REFUSED, FW_ERR_BAD_PARAM, "gross slip", CK_CLOSED, 0, 0, 0, 0, 0},
    {"Q* = 2 mu P (SI)", 1, {KV(FW_Q_STAR, 2 * SI_MU * SI_P_OF(0.01))},
     CREATE_REFUSED, FW_ERR_BAD_PARAM, "gross slip", CK_CLOSED, 0, 0, 0, 0, 0},
    {"Q* = mu P (Q_bar = 0)", 0, {KV(FW_Q_BAR, 0.0)}, SET_REFUSED,
     FW_ERR_BAD_PARAM, "Q_bar = 0", CK_CLOSED, 0, 0, 0, 0, 0},
    /* ---- Q* = 0: no slip, no wear, exact (blocks 0.5 N to 1e9) */
    {"Q* = 0 (Q_bar = P_bar)", 0, {KV(FW_Q_BAR, P_BAR)}, RUNS, 0, 0,
     CK_NO_SLIP, 1e9, 0.5, 0, 0, 0},
    {"Q* = 0 (SI)", 1, {KV(FW_Q_STAR, 0.0)}, RUNS, 0, 0, CK_NO_SLIP, 1e9, 0.5,
     0, 0, 0},
    /* ---- geometry. Hertz to N = 1e6 at n = 100: measured |a/a_inf - 1|
     * 2.4e-4, |Wr/Wr_inf - 1| 4.8e-3 (second order in n; README: 6.0e-3
     * for d = 0.002); asserted 5e-4, 1.2e-2 */
    {"Hertz d = 0", 0, {KV(FW_D_BAR, 0.0)}, RUNS, 0, 0, CK_ASYMPTOTE, 1e6,
     0.02, 0, 5e-4, 1.2e-2},
    /* nearly flat punch: d = 4 a(0) of the paper's case, a(0) - d = 0.06
     * a(0); finer run at N = 1e4, n = 100 vs 200: measured 1.05e-2 (a),
     * 1.06e-2 (W); asserted 2e-2 (n = 200/400, 400/800: 1.6e-4, 2.0e-3 for
     * a, non-monotone as during any running-in; 1.5e-3, 5.7e-4 for W) */
    {"nearly flat punch d = 0.02", 0, {KV(FW_D_BAR, 0.02)}, RUNS, 0, 0,
     CK_FINER, 1e4, 0.05, 0, 2e-2, 2e-2},
    /* the flat punch d = R (a(0) - d = 4.8e-4 a(0), the slip zone 1.8e-4
     * a(0)): [0, d] graded towards d, it is meshed from 37 nodes on (it
     * was refused up to FW_NODES_MAX); finer run at N = 1e4, n = 100 vs
     * 200: measured 8.8e-3 (a), 1.75e-2 (W); asserted 2e-2, 3e-2. d = 1e5
     * (a(0) - d = 1e-10 a(0)) is beyond every mesh */
    {"flat punch d = 1", 0, {KV(FW_D_BAR, 1.0)}, RUNS, 0, 0,
     CK_FINER, 1e4, 0.05, 0, 2e-2, 3e-2},
    {"flat punch d = 1e5", 0, {KV(FW_D_BAR, 1e5)}, CREATE_REFUSED, FW_ERR_MESH,
     "no mesh up to nodes = 4000", CK_CLOSED, 0, 0, 0, 0, 0},
    /* R = 1e-7 m: the SI run agrees with its dimensionless twin to the
     * rounding of the unit conversions (measured 4.7e-15 and 1.3e-14);
     * asserted 1e-12 */
    {"R = 1e-7 m (SI)", 1, {KV(FW_R, R_SMALL)}, RUNS, 0, 0, CK_SI_TWIN, 1e4,
     0.05, 0, 1e-12, 1e-12},
    {"R = 1e-14 m, same P (SI)", 1,
     {KV(FW_R, 1e-14), KV(FW_P, SI_P_OF(1e-7)), KV(FW_Q_STAR, SI_Q_OF(1e-7))},
     CREATE_REFUSED, FW_ERR_BAD_PARAM, "the SI values give P_bar", CK_CLOSED,
     0, 0, 0, 0, 0},
    /* ---- third body. gamma as the time scale 1/(1 - gamma): a(N; gamma)
     * - a0 against a((1 - gamma) N; 0) - a0 over a_inf - a0, and the removed
     * volumes, at (1 - gamma) N = 1e4 (kappa-bar = 1.1, k_t-bar = 0.57: the
     * third-body terms modify the scaling by about 1e-3, method notes);
     * measured 6.0e-4, 8.6e-4 (0.9) and 4.5e-3, 9.1e-3 (0.99); asserted
     * 2e-2 */
    {"gamma = 0.9", 0, {KV(FW_GAMMA, 0.9)}, RUNS, 0, 0, CK_GAMMA_TIME, 1e5,
     0.05, 0, 2e-2, 2e-2},
    {"gamma = 0.99", 0, {KV(FW_GAMMA, 0.99)}, RUNS, 0, 0, CK_GAMMA_TIME, 1e6,
     0.05, 0, 2e-2, 2e-2},
    {"gamma = 1", 0, {KV(FW_GAMMA, 1.0)}, SET_REFUSED, FW_ERR_BAD_PARAM,
     "gamma = 1", CK_CLOSED, 0, 0, 0, 0, 0},
    {"gamma = 1.5", 0, {KV(FW_GAMMA, 1.5)}, SET_REFUSED, FW_ERR_BAD_PARAM,
     "gamma = 1.5", CK_CLOSED, 0, 0, 0, 0, 0},
    /* kappa-bar, k_t-bar at 1e-3 and 1e3 with gamma = 0.5: finer run at
     * N = 1e4, n = 100 vs 200: measured at most 3.4e-3 (a) and 1.2e-4 (W);
     * asserted 1e-2 */
    {"kappa 1e-3, kt 1e-3", 0,
     {KV(FW_GAMMA, 0.5), KV(FW_KAPPA_BAR, 1e-3), KV(FW_KT_BAR, 1e-3)}, RUNS, 0,
     0, CK_FINER, 1e4, 0.05, 0, 1e-2, 1e-2},
    {"kappa 1e3, kt 1e-3", 0,
     {KV(FW_GAMMA, 0.5), KV(FW_KAPPA_BAR, 1e3), KV(FW_KT_BAR, 1e-3)}, RUNS, 0,
     0, CK_FINER, 1e4, 0.05, 0, 1e-2, 1e-2},
    {"kappa 1e-3, kt 1e3", 0,
     {KV(FW_GAMMA, 0.5), KV(FW_KAPPA_BAR, 1e-3), KV(FW_KT_BAR, 1e3)}, RUNS, 0,
     0, CK_FINER, 1e4, 0.05, 0, 1e-2, 1e-2},
    {"kappa 1e3, kt 1e3", 0,
     {KV(FW_GAMMA, 0.5), KV(FW_KAPPA_BAR, 1e3), KV(FW_KT_BAR, 1e3)}, RUNS, 0,
     0, CK_FINER, 1e4, 0.05, 0, 1e-2, 1e-2},
    /* ---- K_w N invariance: the paper's run to N = 1e4 against K_w x 1e3
     * to N = 10 with every block / 1e3 (and K_w x 1e-3 to 1e7, blocks
     * x 1e3): the products K_w dN agree to rounding, measured 2.6e-14 (a)
     * and 1.5e-14 (W) relative; asserted 1e-12 */
    {"Kw_bar x 1e3", 0, {KV(FW_NODES, 100)}, RUNS, 0, 0, CK_KW_SCALE, 1e4,
     0.05, 1e3, 1e-12, 1e-12},
    {"Kw_bar x 1e-3", 0, {KV(FW_NODES, 100)}, RUNS, 0, 0, CK_KW_SCALE, 1e4,
     0.05, 1e-3, 1e-12, 1e-12},
    /* ---- mesh sizes: below the smallest, the smallest (finer run at
     * N = 1e4, n = 16 vs 32: measured 3.2e-2 (a), 0.14 (W), the coarsest
     * mesh; asserted 5e-2, 0.2), and n = 2000 (a few blocks: 30 cycles) */
    {"n = 15", 0, {KV(FW_NODES, 15)}, SET_REFUSED, FW_ERR_BAD_PARAM,
     "nodes = 15", CK_CLOSED, 0, 0, 0, 0, 0},
    {"n = 16", 0, {KV(FW_NODES, 16)}, RUNS, 0, 0, CK_FINER, 1e4, 0.05, 0, 5e-2,
     0.2},
    {"n = 2000", 0, {KV(FW_NODES, 2000)}, RUNS, 0, 0, CK_CLOSED, 30, 1.0, 0,
     0, 0},
    /* ---- N up to 1e9 (BDF2 blocks 0.1 N): the asymptote; measured at
     * n = 100 a/a_inf - 1 -1.9e-4, W -6.0e-3; asserted 5e-4, 1.2e-2 */
    {"N = 1e9", 0, {KV(FW_NODES, 100)}, RUNS, 0, 0, CK_ASYMPTOTE, 1e9, 0.1, 0,
     5e-4, 1.2e-2},
};
#define NROWS (sizeof ROWS / sizeof ROWS[0])

/* ------------------------------------------------------------ parameters */

static int set_all(fw_params *p, const kv *list, size_t n, const kv **bad) {
  for (size_t i = 0; i < n; i++) {
    if (!list[i].used) continue;
    int st = fw_params_set(p, list[i].key, list[i].value);
    if (st) {
      *bad = &list[i];
      return st;
    }
  }
  return FW_OK;
}

/* The base set of a row (dimensionless paper case Q_bar = 0.31e-5, gamma
 * = 0, n = 100, BDF2; or its SI twin at R = 0.01 m) with the row's values
 * on top; *st the first refusal of fw_params_set. */
static fw_params *params_of(const row *r, int *st, const kv **bad) {
  fw_params *p = NULL;
  if (r->si) {
    const double R = 0.01;
    const kv base[] = {KV(FW_E, SI_E),           KV(FW_NU, SI_NU),
                       KV(FW_R, R),              KV(FW_D, FWT_D_BAR * R),
                       KV(FW_P, SI_P_OF(R)),     KV(FW_Q_STAR, SI_Q_OF(R)),
                       KV(FW_MU, SI_MU),         KV(FW_KW, SI_KW_OF),
                       KV(FW_GAMMA, 0),          KV(FW_NODES, 100),
                       KV(FW_SCHEME, FW_SCHEME_BDF2)};
    fw_params_create(FW_UNITS_SI, &p);
    *st = set_all(p, base, sizeof base / sizeof base[0], bad);
    /* a smaller R keeps the dimensionless case: P, Q* and d scale with R */
    for (int i = 0; i < MAX_KV && !*st; i++)
      if (r->over[i].used && r->over[i].key == FW_R) {
        double Rs = r->over[i].value;
        const kv scaled[] = {KV(FW_D, FWT_D_BAR * Rs), KV(FW_P, SI_P_OF(Rs)),
                             KV(FW_Q_STAR, SI_Q_OF(Rs))};
        *st = set_all(p, scaled, 3, bad);
      }
  } else {
    p = fwt_paper_params(FWT_Q_BAR_HI, 0, 100, FW_SCHEME_BDF2);
    *st = p ? FW_OK : FW_ERR_NOMEM;
  }
  if (!*st) *st = set_all(p, r->over, MAX_KV, bad);
  return p;
}

/* ------------------------------------------------------------ running */

typedef struct {
  double W_prev;
  int bad;      /* an invariant broke */
  char why[160];
} watch;

#define NPTS 7
/* After every accepted step: finite results, and W not decreasing by more
 * than the block acceptance allows (fretwear.h: a block may lower the wear
 * at a node by up to 1e-4 of the largest wear; near steady state the
 * undershoot pressure next to c*, FW_SCALAR_P_MIN_RAW ~ -1e-5 of the peak,
 * wears backwards: measured W decreases of 2.5e-5 of W at N = 2.2e5 with
 * blocks 0.1 N). */
#define W_DECREASE_TOL 1e-4
static void invariants(fw_case *c, watch *w) {
  double a, W, N, x[NPTS], v[NPTS];
  fw_get_half_width(c, &a);
  fw_get_wear_volume(c, &W);
  fw_get_cycles(c, &N);
  for (int i = 0; i < NPTS; i++) x[i] = a * (-1.5 + 3.0 * i / (NPTS - 1));
  int ok = isfinite(a) && isfinite(W) && W >= w->W_prev * (1 - W_DECREASE_TOL);
  for (int f = FW_FIELD_PRESSURE; f <= FW_FIELD_WEAR && ok; f++) {
    ok = fw_get_field(c, (fw_field)f, NPTS, x, v) == FW_OK;
    for (int i = 0; i < NPTS && ok; i++) ok = isfinite(v[i]);
  }
  if (!ok && !w->bad)
    snprintf(w->why, sizeof w->why, "at N = %g: a = %g, W = %g (before %g)",
             N, a, W, w->W_prev);
  w->bad |= !ok;
  w->W_prev = W;
}

/* BDF2 blocks dN = max(s, frac N) (s = 1: the README's loop; s = 1/f for
 * K_w x f, so that the blocks in K_w N are the same) up to Nend; a refused
 * block is retried at half the size, at most 12 times in a row. */
static int run_blocks(fw_case *c, double Nend, double frac, double s,
                      watch *w) {
  double N = 0;
  int st = FW_OK;
  while (N < Nend) {
    double dN = fmax(s, frac * N);
    if (N + dN > Nend) dN = Nend - N;
    for (int tries = 0; (st = fw_step_block(c, dN)) != FW_OK; tries++) {
      if ((st != FW_ERR_STEP_REJECTED && st != FW_ERR_NO_CONVERGENCE) ||
          tries == 12)
        return st;
      dN *= 0.5;
    }
    fw_get_cycles(c, &N);
    invariants(c, w);
  }
  return FW_OK;
}

static double scalar(fw_case *c, fw_scalar k) {
  double v = NAN;
  return fw_get_scalar(c, k, &v) ? NAN : v;
}

/* Build and run the row's case (nodes x mult, gamma and K_w overridden when
 * given) to Nend; NULL if it was refused, the status in *st. */
static fw_case *run_case(const row *r, int mult, double Nend, double kw_mult,
                         double gamma, int *st, watch *w, char *msg) {
  const kv *bad = NULL;
  fw_params *p = params_of(r, st, &bad);
  double n = 100, kw = FWT_KW_BAR;
  fw_params_get(p, FW_NODES, &n);
  fw_params_get(p, FW_KW_BAR, &kw);
  if (!*st) *st = fw_params_set(p, FW_NODES, n * mult);
  if (!*st && kw_mult != 1) *st = fw_params_set(p, FW_KW_BAR, kw * kw_mult);
  if (!*st && gamma >= 0) *st = fw_params_set(p, FW_GAMMA, gamma);
  fw_case *c = NULL;
  if (!*st) *st = fw_case_create(p, &c);
  snprintf(msg, 200, "%s", fw_params_errmsg(p));
  fw_params_destroy(p);
  if (*st) return NULL;
  memset(w, 0, sizeof *w);
  *st = run_blocks(c, Nend, r->frac, 1.0 / kw_mult, w);
  if (*st) snprintf(msg, 200, "%s", fw_case_errmsg(c));
  return c;
}

/* ------------------------------------------------------------ checks */

/* |got - want| <= tol |scale| or the row fails, printing the measurement. */
static int within(const char *what, double got, double want, double scale,
                  double tol) {
  double e = fabs(got - want) / fabs(scale);
  printf("    %-34s %.3e (tol %.1e)\n", what, e, tol);
  return e <= tol;
}

/* (C4): a^2 acos(d/a) - d sqrt(a^2 - d^2) = pi load, in long double, to
 * the rounding a double root allows: the root is good to 4 eps relative
 * (the bracketing tolerance), so the left side to 4 eps a |dLHS/da| / LHS
 * = 4 eps 2 a^2 acos(d/a) / LHS, plus the long double evaluation. */
static int halfwidth_ok(const char *what, double a, double d, double load) {
  long double A = a, D = d, ac = acosl(D / A);
  long double lhs = A * A * ac - D * sqrtl(A * A - D * D);
  double tol = 4 * (4 * EPS * 2 * (double)(A * A * ac) / (double)lhs) +
               1e-15L * (double)(A * A * ac) / (double)lhs;
  return within(what, (double)lhs, PI * load, PI * load, tol);
}

/* The closed forms every created case must satisfy (caller's units). */
static int closed_ok(fw_case *c, const row *r) {
  double L = r->si ? 0.01 : 1, Pb = P_BAR, Qb = FWT_Q_BAR_HI, d = FWT_D_BAR;
  for (int i = 0; i < MAX_KV; i++) {
    if (!r->over[i].used) continue;
    fw_param k = r->over[i].key;
    if (k == FW_R) L = r->over[i].value;
    if (k == FW_Q_BAR) Qb = r->over[i].value;
    if (k == FW_D_BAR) d = r->over[i].value;
    if (k == FW_Q_STAR) Qb = Pb; /* the SI rows that run set Q* = 0 only */
  }
  double a0 = scalar(c, FW_SCALAR_A0) / L, cs = scalar(c, FW_SCALAR_C_STAR) / L;
  double a0d = scalar(c, FW_SCALAR_A0_DISCRETE) / L;
  int ok = halfwidth_ok("a(0) in (C4), residual", a0, d, Pb);
  if (Qb < Pb) ok &= halfwidth_ok("c* in (C4), residual", cs, d, Qb) && cs > d;
  if (d == 0) {
    ok &= within("a(0) vs sqrt(2 P_bar)", a0, sqrt(2 * Pb), a0, 4 * EPS);
    ok &= within("c*/a(0) vs sqrt(1 - Q*/(mu P))", cs / a0,
                 sqrt(Qb / Pb), 1, 8 * EPS);
  }
  /* the discrete a(0) within its second-order error (README, accuracy):
   * relative error times n^2 measured over the matrix at most 0.754 (from
   * n = 16 to 2000), 4.53 for the Hertz cylinder with c* -> 0, whose
   * graded slip zone spends half its nodes at x = 0; asserted 6 (the
   * first-order edge element of before gave 2.7 at n = 100, 5.6 at n = 200
   * and 11 at n = 400; the order itself is measured in test_contact). And within 2 % of the slip zone's width (the
   * paper's case: 1.4e-3 at n = 100, 1.1e-2 at n = 16; the thin zone of
   * Q* / (mu P) = 1e-3: 3.0e-3 at n = 200) */
  double n = 100; /* the base set's (base_params) */
  for (int i = 0; i < MAX_KV; i++)
    if (r->over[i].used && r->over[i].key == FW_NODES) n = r->over[i].value;
  ok &= within("discrete a(0) vs closed form x n^2", a0d, a0, a0 / (n * n),
               6.0);
  if (Qb < Pb) ok &= within("... of the slip width", a0d, a0, a0 - cs, 2e-2);
  return ok;
}

/* Q* = 0: the state after N = 1e9 is the initial contact bit for bit, with
 * no shear, slip or wear at any node or between them. */
#define NNS 4096
static int no_slip_ok(fw_case *c) {
  double a = scalar(c, FW_SCALAR_A), a0d = scalar(c, FW_SCALAR_A0_DISCRETE);
  static double x[NNS], p[NNS], q[NNS], s[NNS], w[NNS];
  size_t nn = 0;
  fw_get_nodes(c, NNS / 2, x, &nn);
  if (2 * nn > NNS) return 0;
  for (size_t i = 0; i < nn; i++) /* the midpoints and a bit beyond a */
    x[nn + i] = i + 1 < nn ? 0.5 * (x[i] + x[i + 1]) : 1.5 * a;
  const size_t NPT = 2 * nn;
  int ok = a == a0d && scalar(c, FW_SCALAR_W) == 0 &&
           scalar(c, FW_SCALAR_C_STAR) == scalar(c, FW_SCALAR_A0) &&
           scalar(c, FW_SCALAR_A_INF) == scalar(c, FW_SCALAR_A0) &&
           scalar(c, FW_SCALAR_W_INF) == 0 &&
           scalar(c, FW_SCALAR_N) == 1e9;
  ok &= !fw_get_pressure(c, NPT, x, p) && !fw_get_shear(c, NPT, x, q) &&
        !fw_get_slip(c, NPT, x, s) && !fw_get_wear(c, NPT, x, w);
  for (size_t i = 0; i < NPT; i++) ok &= q[i] == 0 && s[i] == 0 && w[i] == 0;
  printf("    a(1e9) == discrete a(0), W == 0, q = s = w = 0: %s\n",
         ok ? "yes" : "NO");
  return ok;
}

static int check_row(const row *r, fw_case *c, char *msg) {
  int st, ok = closed_ok(c, r);
  watch w2;
  double a = scalar(c, FW_SCALAR_A), W = scalar(c, FW_SCALAR_W);
  double a0 = scalar(c, FW_SCALAR_A0), ainf = scalar(c, FW_SCALAR_A_INF);
  fw_case *o = NULL;
  switch (r->check) {
  case CK_CLOSED: break;
  case CK_NO_SLIP: ok &= no_slip_ok(c); break;
  case CK_ASYMPTOTE:
    ok &= within("a(N)/a_inf - 1", a, ainf, ainf, r->tol_a);
    ok &= within("Wr(N)/Wr_inf - 1", scalar(c, FW_SCALAR_W_REMOVED),
                 scalar(c, FW_SCALAR_W_REMOVED_INF),
                 scalar(c, FW_SCALAR_W_REMOVED_INF), r->tol_W);
    break;
  case CK_FINER:
    o = run_case(r, 2, r->Nend, 1, -1, &st, &w2, msg);
    if (st) break;
    ok &= within("a: |n - 2n| / (a_inf - a0)", a, scalar(o, FW_SCALAR_A),
                 ainf - a0, r->tol_a);
    ok &= within("W: |n - 2n| / W", W, scalar(o, FW_SCALAR_W), W, r->tol_W);
    break;
  case CK_KW_SCALE: { /* K_w x arg, N / arg, blocks / arg vs this run */
    o = run_case(r, 1, r->Nend / r->arg, r->arg, -1, &st, &w2, msg);
    if (st) break;
    ok &= within("a: K_w x f, N / f vs paper", a, scalar(o, FW_SCALAR_A),
                 ainf - a0, r->tol_a);
    ok &= within("W: K_w x f, N / f vs paper", W, scalar(o, FW_SCALAR_W), W,
                 r->tol_W);
    break;
  }
  case CK_GAMMA_TIME: {
    double g = 0;
    for (int i = 0; i < MAX_KV; i++)
      if (r->over[i].used && r->over[i].key == FW_GAMMA) g = r->over[i].value;
    o = run_case(r, 1, (1 - g) * r->Nend, 1, 0.0, &st, &w2, msg);
    if (st) break;
    ok &= within("a(N; g) vs a((1-g) N; 0)", a - a0,
                 scalar(o, FW_SCALAR_A) - a0, ainf - a0, r->tol_a);
    ok &= within("Wr(N; g) vs Wr((1-g) N; 0)", scalar(c, FW_SCALAR_W_REMOVED),
                 scalar(o, FW_SCALAR_W_REMOVED), scalar(o, FW_SCALAR_W_REMOVED),
                 r->tol_W);
    break;
  }
  case CK_SI_TWIN: {
    row twin = {0};
    twin.frac = r->frac;
    o = run_case(&twin, 1, r->Nend, 1, -1, &st, &w2, msg);
    if (st) break;
    double L = R_SMALL;
    ok &= within("a_SI / R vs a_bar", a / L, scalar(o, FW_SCALAR_A),
                 scalar(o, FW_SCALAR_A), r->tol_a);
    ok &= within("W_SI / R^2 vs W_bar", W / (L * L), scalar(o, FW_SCALAR_W),
                 scalar(o, FW_SCALAR_W), r->tol_W);
    break;
  }
  }
  if (o == NULL && r->check != CK_CLOSED && r->check != CK_NO_SLIP &&
      r->check != CK_ASYMPTOTE) {
    printf("    reference run failed: %s\n", msg);
    ok = 0;
  }
  if (o && w2.bad) {
    printf("    reference run broke an invariant %s\n", w2.why);
    ok = 0;
  }
  fw_case_destroy(o);
  return ok;
}

int main(void) {
  int failed = 0;
  for (size_t k = 0; k < NROWS; k++) {
    const row *r = &ROWS[k];
    char msg[200] = "";
    int st = FW_OK, ok;
    const kv *bad = NULL;
    if (r->expect == SET_REFUSED) {
      fw_params *p = params_of(r, &st, &bad);
      ok = st == r->code && strstr(fw_params_errmsg(p), r->says);
      printf("%-28s set refused (%s): %s\n", r->what, fw_strerror(st),
             fw_params_errmsg(p));
      fw_params_destroy(p);
    } else {
      watch w;
      fw_case *c = run_case(r, 1, r->expect == RUNS ? r->Nend : 0, 1, -1, &st,
                            &w, msg);
      if (r->expect == CREATE_REFUSED) {
        ok = c == NULL && st == r->code && strstr(msg, r->says);
        printf("%-28s create refused (%s): %s\n", r->what, fw_strerror(st),
               msg);
      } else if (!c || st) {
        ok = 0;
        printf("%-28s FAILED to run (%s): %s\n", r->what, fw_strerror(st), msg);
      } else {
        printf("%-28s ran to N = %g: a = %.9g, W = %.6g\n", r->what,
               scalar(c, FW_SCALAR_N), scalar(c, FW_SCALAR_A),
               scalar(c, FW_SCALAR_W));
        ok = !w.bad && check_row(r, c, msg);
        if (w.bad) printf("    invariant broken %s\n", w.why);
      }
      fw_case_destroy(c);
    }
    if (!ok) printf("    ^^^ row \"%s\" FAILED\n", r->what);
    failed += !ok;
  }
  printf("%d of %zu rows failed\n", failed, NROWS);
  return failed != 0;
}
