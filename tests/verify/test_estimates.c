/* The error estimates (fw_get_scalar_error, fw_get_field_error) against the
 * true errors, on rows of the table that estimate_table.c measures over
 * FW_RTOL = 1e-2 .. 1e-6, n = 50 .. 100 and six cases (the table and its
 * exceptions: README, "Error estimates"). Rows here: the paper's case
 * (gamma = 0, Q-bar = 0.31e-5) and the Hertz cylinder, n = 50, BDF2,
 * FW_RTOL = 1e-3 and 1e-5, N = 1e3 and 1e4; and the trapezoid rule on the
 * paper's case (time part only). True errors: time against the same n at
 * FW_RTOL = 1e-8, mesh and total against the Richardson limit of the n-mesh
 * refined 0, 1, 2 times (FW_MESH_REFINE: 2n, 4n nested) at FW_RTOL = 1e-8
 * (observed order clipped to [1, 2]). Fields: the maximum
 * over 40 points of [0, 0.98 a(0)], 0.03 a(0) away from c*; max p only
 * at N = 1e3 (it has no mesh limit once the peak at c* forms).
 *
 * Asserted: estimate / true in [1, 10] for the mesh and total parts of
 * a, W, p, q, w and max p, [0.8, 10] where a ratio of the rows came within
 * 10 % of 1 (a on the Hertz case); for the others the measured band of these
 * rows, as the exceptions (all printed; the bands at the tests):
 *   time part of w (each node's own estimate, carried at the node's own
 *     rate): in [1, 10] on the punch, 2.5 to 12.6 on the Hertz case; it was
 *     20 to 200 times too large while the wear field had one estimate, the
 *     largest over the nodes;
 *   time part of p and q (each node's own estimate, the contact problem's
 *     response to the wear's local error): 1.4 to 10.4 here; it was 0.03
 *     to 1.3 while it was the share of the pressure's change that W's
 *     error is of W's change;
 *   time part of a: 3 to 25 here, up to 210 in the table (Milne's estimate
 *     of a sees the edge's jumps), and of max p 18.3 on the punch; of W up to 56
 *     (the trapezoid rule: 34) at N = 1e3, where the true time error is
 *     10^-3 to 10^-4 of the mesh error;
 *   (the mesh part of a at N = 1e3 was 0.75 to 1.5 with the first-order
 *     estimate alone and 2n, 4n meshes of their own, not nested; the
 *     estimate's factor of safety 1.5 and the nested meshes give 1.04 to
 *     2.15 here, and the table's remaining exceptions are the README's;
 *     the mesh part of max p on the punch was 0.165 to 0.18 while the
 *     estimate was 2n's alone: max p is not mesh-convergent once the peak
 *     at c* forms; with the n/2 companion, 2.99). */
#include "fw_verify.h"

#define NPT 40
#define NQ 7
enum { QA, QW, QWR, QPM, QP, QQ, QWF };
static const char *QN[NQ] = {"a", "W", "W_rem", "p_max", "p", "q", "w"};
static const char *KN[3] = {"time", "mesh", "total"};

typedef struct { double v[NQ][NPT]; } vals;

static fw_case *make(double d, int refine, double rtol, int scheme) {
  const fwv_kv kv[] = {{FW_P_BAR, 0.631e-5}, {FW_Q_BAR, 0.31e-5},
                       {FW_KW_BAR, 0.0495},  {FW_D_BAR, d},
                       {FW_GAMMA, 0},        {FW_NODES, 50},
                       {FW_MESH_REFINE, refine},
                       {FW_RTOL, rtol},      {FW_SCHEME, scheme}};
  return fwv_case(kv, sizeof kv / sizeof kv[0]);
}

static void points(fw_case *c, double *x, int *use) {
  double a0 = fwt_scalar(c, FW_SCALAR_A0), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  for (int k = 0; k < NPT; k++) {
    x[k] = 0.98 * a0 * k / (NPT - 1);
    use[k] = fabs(x[k] - cs) > 0.03 * a0;
  }
}

static void values(fw_case *c, const double *x, vals *V) {
  V->v[QA][0] = fwt_scalar(c, FW_SCALAR_A);
  V->v[QW][0] = fwt_scalar(c, FW_SCALAR_W);
  V->v[QWR][0] = fwt_scalar(c, FW_SCALAR_W_REMOVED);
  V->v[QPM][0] = fwt_scalar(c, FW_SCALAR_P_MAX);
  assert_int_equal(fw_get_pressure(c, NPT, x, V->v[QP]), FW_OK);
  assert_int_equal(fw_get_shear(c, NPT, x, V->v[QQ]), FW_OK);
  assert_int_equal(fw_get_wear(c, NPT, x, V->v[QWF]), FW_OK);
}

static void estimates(fw_case *c, const double *x, fw_error_kind k, vals *E) {
  const fw_scalar sk[4] = {FW_SCALAR_A, FW_SCALAR_W, FW_SCALAR_W_REMOVED,
                           FW_SCALAR_P_MAX};
  for (int q = 0; q < 4; q++)
    assert_int_equal(fw_get_scalar_error(c, sk[q], k, &E->v[q][0]), FW_OK);
  const fw_field fk[3] = {FW_FIELD_PRESSURE, FW_FIELD_SHEAR, FW_FIELD_WEAR};
  for (int q = 0; q < 3; q++)
    assert_int_equal(fw_get_field_error(c, fk[q], k, NPT, x, E->v[4 + q]), FW_OK);
}

static double qmax(int q, const double *v, const int *use) {
  if (q < 4) return fabs(v[0]);
  double m = 0;
  for (int k = 0; k < NPT; k++)
    if (use[k]) m = fmax(m, fabs(v[k]));
  return m;
}

/* Accepted band [lo, hi] of estimate / true per quantity and kind; lo = 0:
 * not asserted (a time part that is exactly 0, or a value not resolved). */
typedef struct { double lo, hi; } band;

#define NNS 2
static const double NS[NNS] = {1e3, 1e4};
static vals REF[3][NNS];

/* Measure the rows of one case (d) and scheme; check against bands[q][k];
 * kinds: 1 time only, 3 all. Returns the number of ratios outside. */
static int rows(double d, int scheme, int kinds, const band bands[NQ][3]) {
  double x[NPT];
  int use[NPT], bad = 0;
  for (int r = 0; r < 3; r++) {
    if (kinds == 1 && r > 0) break;
    fw_case *c = make(d, r, 1e-8, scheme);
    if (r == 0) points(c, x, use);
    for (int j = 0; j < NNS; j++) {
      assert_int_equal(fw_advance(c, NS[j]), FW_OK);
      values(c, x, &REF[r][j]);
    }
    fw_case_destroy(c);
  }
  const double rtols[2] = {1e-3, 1e-5};
  for (int ir = 0; ir < 2; ir++) {
    fw_case *c = make(d, 0, rtols[ir], scheme);
    for (int j = 0; j < NNS; j++) {
      assert_int_equal(fw_advance(c, NS[j]), FW_OK);
      if (kinds == 3) assert_int_equal(fw_estimate_mesh_error(c), FW_OK);
      vals V, E[3];
      values(c, x, &V);
      for (int k = 0; k < kinds; k++) estimates(c, x, (fw_error_kind)k, &E[k]);
      for (int q = 0; q < NQ; q++) {
        if (q == QPM && NS[j] > 1e3) continue;
        int np = q < 4 ? 1 : NPT;
        double tt[NPT], tm[NPT], tl[NPT], spread = 0;
        for (int k = 0; k < np; k++) {
          double y1 = REF[0][j].v[q][k];
          tt[k] = V.v[q][k] - y1;
          if (kinds == 1) continue;
          double y2 = REF[1][j].v[q][k], y4 = REF[2][j].v[q][k];
          double d1 = y1 - y2, d2 = y2 - y4;
          double pw = d1 != 0 && d2 != 0 && d1 / d2 > 0 ? log2(d1 / d2) : 1;
          pw = fmin(2, fmax(1, pw));
          double lim = y4 - d2 / (pow(2, pw) - 1);
          tm[k] = y1 - lim;
          tl[k] = V.v[q][k] - lim;
          spread = fmax(spread, fabs(d2));
        }
        const double *tr[3] = {tt, tm, tl};
        double resol[3] = {1e-7 * qmax(q, V.v[q], use), spread / 3, spread / 3};
        for (int k = 0; k < kinds; k++) {
          double t = qmax(q, tr[k], use), e = qmax(q, E[k].v[q], use);
          const band *b = &bands[q][k];
          if (!(t > resol[k]) || b->lo == 0) continue;
          double ratio = e / t;
          int out = !(ratio >= b->lo && ratio <= b->hi);
          bad += out;
          print_message("%s%s d %g rtol %g N %g %s %s: estimate %.3g true "
                        "%.3g ratio %.3g%s\n", out ? "OUTSIDE " : "",
                        scheme ? "BDF2" : "trapezoid", d, rtols[ir], NS[j],
                        QN[q], KN[k], e, t, ratio,
                        out ? " (band below)" : "");
          if (out) print_message("  band [%g, %g]\n", b->lo, b->hi);
        }
      }
    }
    fw_case_destroy(c);
  }
  return bad;
}

/* The bands: IN = [1, 10] where every ratio of the rows measured 1.1 or
 * more (and at most 10); NEAR = [0.8, 10] where the lowest was 0.9 to 1.1;
 * else the measured range (in the comments, min - max) widened by 2 at
 * each end, or as stated. */
#define IN {1, 10}
#define NEAR {0.8, 10}
#define OFF {0, 0}

static void test_paper_case(void **state) {
  (void)state;
  /* rows a, W, W_rem, p_max, p, q, w; columns time, mesh, total */
  const band b[NQ][3] = {
      {{3.2, 51} /* 6.5 - 25.4 */, IN /* 1.43 - 2.15 */, IN /* 1.49 - 3.23 */},
      {{2, 111} /* 4.04 - 55.5 */, IN /* 2.19 - 2.64 */, IN /* 2.4 - 4.65 */},
      {{2, 111}, IN, IN},
      {{9, 37} /* 18.3 */, IN /* 2.99 */, IN /* 2.99 - 3 */},
      {IN /* 1.4 - 4.08 */, IN /* 2.71 */, IN},
      {IN, IN /* 2.47 - 2.54 */, IN},
      {IN /* 1.71 - 6.31 */, IN /* 1.25 - 3.37 */, IN}};
  assert_int_equal(rows(0.002, FW_SCHEME_BDF2, 3, b), 0);
}

static void test_hertz(void **state) {
  (void)state;
  const band b[NQ][3] = {
      {{1.5, 60} /* 3.15 - 23.2 */, NEAR /* 1.04 - 1.39 */, NEAR /* 1.09 - 2.61 */},
      {{0.8, 40} /* 1.61 - 6.69 */, IN /* 2.1 - 4.19 */, IN /* 2.1 - 4.67 */},
      {{0.8, 40}, IN, IN},
      {IN /* 3.07 */, IN /* 2.23 */, IN},
      {{1, 21} /* 2.13 - 10.4 */, IN, IN},
      {{1, 21}, IN, IN},
      {{1.25, 25} /* 2.5 - 12.6 */, IN, IN /* 1.41 - 2.16 */}};
  assert_int_equal(rows(0.0, FW_SCHEME_BDF2, 3, b), 0);
}

static void test_trapezoid_time(void **state) {
  (void)state;
  const band b[NQ][3] = {{{1.6, 40} /* 3.3 - 20.2 */, OFF, OFF},
                         {{0.86, 70} /* 1.72 - 34.1 */, OFF, OFF},
                         {{0.86, 70}, OFF, OFF},
                         {OFF, OFF, OFF}, /* not resolved in these rows */
                         {IN /* 3.02 - 6.69 */, OFF, OFF},
                         {IN, OFF, OFF},
                         {IN /* 1.99 - 2.8 */, OFF, OFF}};
  assert_int_equal(rows(0.002, FW_SCHEME_TRAPEZOID, 1, b), 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_paper_case),
      cmocka_unit_test(test_hertz),
      cmocka_unit_test(test_trapezoid_time),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
