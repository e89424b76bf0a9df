/* Unit tests of mesh.c: the fixed mesh on [0, xmax] in the scaled units of
 * the case (lengths over a(0), so a(0) = 1): strictly increasing nodes from
 * 0 to xmax, d, c* and a(0) = 1 exactly nodes (X[id] = d, X[ic] = c*), a
 * uniform travel segment [1, xmax] of spacing h_travel, grading towards c*
 * and a(0), the minimum elements of a thin slip zone, and the refusal of
 * meshes that cannot resolve the case, with the nodes that can.
 *
 * The geometry is taken from the paper's two cases (d = 0.002, P-bar =
 * 0.631e-5, Q-bar = 0.31e-5 or 0.788e-6) through the closed forms, scaled
 * by a(0) as case_create.c does (xmax = 1.05 a_inf / a(0)), plus the Hertz case
 * d = 0 and an O(1) one. */
#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"

typedef struct { double d, c, xmax; } geom;

static geom paper_geom(double Q, double d) {
  char msg[FW_MSG_LEN];
  double a0, c, ainf, W;
  assert_int_equal(fw_halfwidth_solve(0.631e-5, d, &a0, msg), FW_OK);
  assert_int_equal(fw_stick_solve(Q, d, &c, msg), FW_OK);
  assert_int_equal(fw_asym_solve(0.631e-5, Q, d, c, &ainf, &W, msg), FW_OK);
  geom g = {d / a0, c / a0, 1.05 * ainf / a0};
  return g;
}

/* The stick side's elements whose midpoints lie within half the slip
 * zone's width w of c* are at most ratio times the slip zone's element at
 * the same distance r from c*, pi sqrt(r (w - r)) / k for the k elements
 * of 1 - cos spacing its far end has (its last element w sin^2(pi / (2 k));
 * k is its count where its start is not graded), to rounding. */
static void check_matches_slip(const fw_mesh *mesh, geom g, int i1,
                               double ratio) {
  const double *X = mesh->X, w = 1.0 - g.c;
  double k = M_PI / (2 * asin(sqrt((X[i1] - X[i1 - 1]) / w)));
  for (int i = mesh->ic - 1; i >= 0; i--) {
    double r = g.c - 0.5 * (X[i] + X[i + 1]);
    if (r >= 0.5 * w) break;
    assert_true(X[i + 1] - X[i] <=
                ratio * M_PI * sqrt(r * (w - r)) / k * (1 + 1e-12));
  }
}

/* Where the plain spacings miss FW_MESH_SIZE_RATIO, the end grading over
 * its largest share comes close: measured at Q* / (mu P) = 1e-3, 0.99 and
 * 0.999999 and n = 60 to 2000, the stick side's elements near c* are at
 * most 3.3 to 4.12 times the slip zone's (the plain spacings up to 5.2 to
 * 14.8 at n = 200 and 1000). */
#define GRADED_RATIO_MAX 4.5

/* plain: the paper's spacings ([0, d] uniform, [d, c*] sine), which match
 * the slip zone (FW_MESH_SIZE_RATIO), and the travel segment finer than the
 * middle of [c*, 1]; else the stick side graded towards d and c* (sizes
 * that do not grow towards them) and matching the slip zone to
 * GRADED_RATIO_MAX. */
static void check_mesh(geom g, int n, int plain) {
  char msg[FW_MSG_LEN] = "";
  fw_mesh mesh = {0};
  assert_int_equal(fw_mesh_build(&mesh, n, 0, g.d, g.c, g.xmax, msg), FW_OK);
  assert_non_null(mesh.X);
  /* n elements: M = n (the leftover of the rounding goes to [c*, a(0)]) */
  assert_int_equal(mesh.M, n);
  const double *X = mesh.X;
  assert_true(X[0] == 0.0);
  assert_true(X[mesh.M] == g.xmax);
  for (int i = 0; i < mesh.M; i++) assert_true(X[i + 1] > X[i]);
  /* d, c* exact nodes at the advertised indices; d = 0 -> id = 0 */
  assert_true(mesh.id >= 0 && mesh.id < mesh.ic && mesh.ic < mesh.M);
  assert_true(X[mesh.id] == g.d);
  assert_true(X[mesh.ic] == g.c);
  if (g.d == 0.0) assert_int_equal(mesh.id, 0);
  /* a(0) = 1 is a node */
  int i1 = -1;
  for (int i = 0; i <= mesh.M; i++)
    if (X[i] == 1.0) i1 = i;
  assert_true(i1 > mesh.ic && i1 < mesh.M);
  /* the travel segment [1, xmax] is uniform with spacing h_travel: every
   * node there is 1 + (xmax - 1) i/k rounded (<= 2 eps xmax each), so every
   * element equals h_travel to 4 eps xmax (+ the rounding of h_travel) */
  int k = mesh.M - i1;
  assert_true(k >= 4);
  assert_close(mesh.h_travel * k, g.xmax - 1.0, 2 * FW_EPS, 0);
  for (int i = i1; i < mesh.M; i++)
    assert_close(X[i + 1] - X[i], mesh.h_travel, 0,
                 4 * FW_EPS * g.xmax + 2 * FW_EPS * mesh.h_travel);
  if (plain) {
    /* [0, d] uniform (when present), [d, c*] at d + (c* - d) sin(pi i /
     * (2 m)) (each node to 2 eps c*) */
    if (mesh.id > 0) {
      double h0 = g.d / mesh.id;
      for (int i = 0; i < mesh.id; i++)
        assert_close(X[i + 1] - X[i], h0, 0, 4 * FW_EPS * g.d);
    }
    int m = mesh.ic - mesh.id;
    for (int i = 0; i <= m; i++)
      assert_close(X[mesh.id + i], g.d + (g.c - g.d) * sin(0.5 * M_PI * i / m),
                   0, 2 * FW_EPS * g.c);
    check_matches_slip(&mesh, g, i1, FW_MESH_SIZE_RATIO);
  } else {
    for (int i = 0; i + 1 < mesh.id; i++) /* sizes do not grow towards d */
      assert_true(X[i + 2] - X[i + 1] <= X[i + 1] - X[i] + 4 * FW_EPS * g.d);
    check_matches_slip(&mesh, g, i1, GRADED_RATIO_MAX);
  }
  /* grading: [d, c*] clusters towards c* (element sizes decrease), [c*, 1]
   * towards both ends (the first and the last element are the smallest of
   * the segment, the sizes rise to the middle) */
  for (int i = mesh.id; i + 1 < mesh.ic; i++) /* sizes decrease (to rounding) */
    assert_true(X[i + 2] - X[i + 1] <= X[i + 1] - X[i] + 4 * FW_EPS * g.c);
  assert_true(X[mesh.ic] - X[mesh.ic - 1] < X[mesh.id + 1] - X[mesh.id]);
  double hmid = 0;
  for (int i = mesh.ic; i < i1; i++) hmid = fmax(hmid, X[i + 1] - X[i]);
  assert_true(X[mesh.ic + 1] - X[mesh.ic] < hmid);
  assert_true(X[i1] - X[i1 - 1] < hmid);
  if (plain) assert_true(mesh.h_travel < hmid);
  fw_mesh_free(&mesh);
  assert_null(mesh.X);
}

static void test_mesh_paper_cases(void **state) {
  (void)state;
  const double Qs[2] = {0.31e-5, 0.788e-6};
  for (int q = 0; q < 2; q++) {
    geom g = paper_geom(Qs[q], 0.002);
    /* the scaled geometry is as expected: d < c* < a(0) = 1 < xmax */
    assert_true(0 < g.d && g.d < g.c && g.c < 1.0 && 1.0 < g.xmax);
    const int ns[3] = {200, 60, 1000};
    for (int k = 0; k < 3; k++) check_mesh(g, ns[k], 1);
  }
}

static void test_mesh_hertz_and_unit_cases(void **state) {
  (void)state;
  geom h = paper_geom(0.31e-5, 0.0); /* Hertz, d = 0 */
  assert_true(h.d == 0.0);
  check_mesh(h, 200, 1);
  check_mesh(h, 40, 1);
  geom o = {0.3, 0.55, 1.4};
  check_mesh(o, 200, 1);
  check_mesh(o, 25, 1);
}

/* Too few elements for the minimums (2 + 2 + 6 + 6 = 16): FW_ERR_MESH with a
 * message naming the node count and the count that would do, and nothing
 * allocated; that count is accepted, one fewer is not. */
static int refused_needs(int n, geom g) {
  char msg[FW_MSG_LEN] = "";
  fw_mesh mesh = {0};
  assert_int_equal(fw_mesh_build(&mesh, n, 0, g.d, g.c, g.xmax, msg), FW_ERR_MESH);
  assert_null(mesh.X);
  char num[32];
  snprintf(num, sizeof num, "nodes = %d ", n);
  assert_non_null(strstr(msg, num));
  const char *r = strstr(msg, "raise nodes to ");
  assert_non_null(r);
  int need = atoi(r + strlen("raise nodes to "));
  assert_true(need > n);
  assert_int_equal(fw_mesh_build(&mesh, need, 0, g.d, g.c, g.xmax, msg), FW_OK);
  fw_mesh_free(&mesh);
  assert_int_equal(fw_mesh_build(&mesh, need - 1, 0, g.d, g.c, g.xmax, msg),
                   FW_ERR_MESH);
  return need;
}

static void test_mesh_refuses_too_few_nodes(void **state) {
  (void)state;
  geom g = paper_geom(0.31e-5, 0.002);
  const int ns[3] = {8, 3, 1};
  for (int k = 0; k < 3; k++) assert_int_equal(refused_needs(ns[k], g), 16);
}

/* A thin slip zone (Q* / (mu P) = 1e-3: a(0) - c* = 3.4e-4 a(0)) and its
 * travel segment still get max(FW_MESH_MIN_WEAR, n / FW_MESH_WEAR_SHARE)
 * elements each, where their lengths would give them less than one (they
 * used to be refused). The stick side is graded towards c* to match the
 * slip zone (check_mesh). A mesh too coarse on the stick side of c* is
 * refused with the nodes that resolve it (the element before c* at most
 * 1/FW_MESH_RESOLVE_SLIP of the slip zone): 90 (109 before the stick side
 * was graded), which are accepted. */
static void test_mesh_thin_slip_zone(void **state) {
  (void)state;
  const double P = 0.631e-5;
  geom g = paper_geom(P * (1 - 1e-3), 0.002);
  assert_true(1 - g.c < 4e-4);
  int need = refused_needs(30, g);
  assert_int_equal(need, 36);
  const int ns[3] = {need, 400, 2000};
  for (int k = 0; k < 3; k++) {
    check_mesh(g, ns[k], 0);
    char msg[FW_MSG_LEN] = "";
    fw_mesh mesh = {0};
    assert_int_equal(fw_mesh_build(&mesh, ns[k], 0, g.d, g.c, g.xmax, msg), FW_OK);
    int i1 = 0, want = ns[k] / FW_MESH_WEAR_SHARE;
    while (mesh.X[i1] < 1.0) i1++;
    if (want < FW_MESH_MIN_WEAR) want = FW_MESH_MIN_WEAR;
    assert_true(i1 - mesh.ic >= want && mesh.M - i1 >= want);
    assert_true(mesh.X[mesh.ic] - mesh.X[mesh.ic - 1] <=
                (1 - g.c) / FW_MESH_RESOLVE_SLIP);
    fw_mesh_free(&mesh);
  }
}

/* A thin stick zone (Q* / (mu P) = 0.99 and 0.999999: c* - d = 0.035 and
 * 3.1e-5 a(0)) gets max(2, n / FW_MESH_STICK_SHARE) elements, and [0, d]
 * is graded towards d, next to c*, to match the slip zone. The slip zone's
 * first element is its plain 1 - cos one (w sin^2(pi / (2 k)), k the
 * count of the spacing its far end has) where that is at most max((c* -
 * d) / 20, 4e-5) (RESOLVE_STICK, START_H_MIN); else its start is graded,
 * the first element at most that or, where the grading is at its least
 * rate, 0.017 of the plain one. Measured: 0.99 at n = 60 (0.58 of the
 * plain one, the bound met), 0.999999 at n = 200 (0.10, the bound met)
 * and 60 (0.017, the least rate); 0.99 at n = 200 and 1000 and 0.999999 at
 * n = 1000 keep the plain one. */
static void test_mesh_thin_stick_zone(void **state) {
  (void)state;
  const double P = 0.631e-5, r[2] = {0.99, 0.999999};
  for (int q = 0; q < 2; q++) {
    geom g = paper_geom(P * (1 - r[q]), 0.002);
    const int ns[3] = {200, 60, 1000};
    for (int k = 0; k < 3; k++) {
      check_mesh(g, ns[k], 0);
      char msg[FW_MSG_LEN] = "";
      fw_mesh mesh = {0};
      assert_int_equal(fw_mesh_build(&mesh, ns[k], 0, g.d, g.c, g.xmax, msg),
                       FW_OK);
      int want = ns[k] / FW_MESH_STICK_SHARE;
      assert_true(mesh.ic - mesh.id >= (want > 2 ? want : 2));
      int i1 = mesh.ic;
      while (mesh.X[i1] < 1.0) i1++;
      double w = 1.0 - g.c, h1 = mesh.X[mesh.ic + 1] - g.c;
      double hl = mesh.X[i1] - mesh.X[i1 - 1]; /* the far end's */
      double keff = M_PI / (2 * asin(sqrt(hl / w))), sk = sin(0.5 * M_PI / keff);
      double plain = w * sk * sk, stick = fmax((g.c - g.d) / 20, 4e-5);
      /* node rounding 2 eps (of 1) in the element sizes */
      double rel = 4 * FW_EPS * (1 / hl + 1 / h1);
      if (plain <= stick) { /* not graded: its count */
        assert_close(keff, i1 - mesh.ic, rel, 0);
        assert_close(h1, plain, rel, 0);
      } else { /* measured h1 / plain: 0.577, 0.100 (bound met), 0.017 */
        assert_true(h1 <= fmax(stick, 0.018 * plain) && h1 >= 0.016 * plain);
      }
      /* [0, d] graded: its last element below its first */
      assert_true(mesh.X[mesh.id] - mesh.X[mesh.id - 1] <
                  0.5 * (mesh.X[1] - mesh.X[0]));
      fw_mesh_free(&mesh);
    }
  }
}

/* The nearly flat punch d = 1 (a(0) - d = 4.8e-4 a(0)): [0, d] graded
 * towards d, it is meshed from 37 nodes (it used to need more than
 * FW_NODES_MAX); d = 1e5 (a(0) - d = 1e-10 a(0)) is still refused, saying
 * that no mesh up to FW_NODES_MAX resolves it. */
static void test_mesh_flat_punch(void **state) {
  (void)state;
  geom f = paper_geom(0.31e-5, 1.0);
  assert_true(1 - f.d < 5e-4);
  assert_int_equal(refused_needs(20, f), 37);
  const int ns[3] = {37, 200, 1000};
  for (int k = 0; k < 3; k++) check_mesh(f, ns[k], 0);
  char msg[FW_MSG_LEN] = "";
  fw_mesh mesh = {0};
  geom e = paper_geom(0.31e-5, 1e5);
  assert_int_equal(fw_mesh_build(&mesh, 4000, 0, e.d, e.c, e.xmax, msg),
                   FW_ERR_MESH);
  assert_null(mesh.X);
  assert_non_null(strstr(msg, "no mesh up to nodes = 4000"));
}

/* refine = 1 splits every element of the n-mesh in two in its segment's
 * spacing: 2n elements whose even nodes are the n-mesh's (to the rounding
 * of the spacing's argument, 2 eps), d, c* and a(0) at twice the indices;
 * refine = -1 joins pairs, rounding a segment's odd count up, so that its
 * refine = 1 is the n-mesh itself where the counts are even. More than
 * FW_NODES_MAX elements are refused naming them. */
static void test_mesh_refine_nests(void **state) {
  (void)state;
  /* the last: Q* / (mu P) = 1e-4, its stick side's last element graded to
   * the slip zone's width at n = 200 */
  const geom gs[6] = {paper_geom(0.31e-5, 0.002), paper_geom(0.631e-7, 0.002),
                      paper_geom(0.31e-5, 0.0), paper_geom(0.631e-11, 0.002),
                      paper_geom(0.631e-11, 0.0),
                      paper_geom(0.631e-5 * (1 - 1e-4), 0.002)};
  for (int k = 0; k < 6; k++) {
    char msg[FW_MSG_LEN] = "";
    fw_mesh m0 = {0}, m1 = {0}, mc = {0};
    geom g = gs[k];
    assert_int_equal(fw_mesh_build(&m0, 200, 0, g.d, g.c, g.xmax, msg), FW_OK);
    assert_int_equal(fw_mesh_build(&m1, 200, 1, g.d, g.c, g.xmax, msg), FW_OK);
    assert_int_equal(fw_mesh_build(&mc, 200, -1, g.d, g.c, g.xmax, msg), FW_OK);
    assert_int_equal(m1.M, 2 * m0.M);
    assert_int_equal(m1.ic, 2 * m0.ic);
    assert_int_equal(m1.id, 2 * m0.id);
    for (int i = 0; i <= m0.M; i++)
      assert_close(m1.X[2 * i], m0.X[i], 0, 2 * FW_EPS * g.xmax);
    for (int i = 0; i < m1.M; i++) assert_true(m1.X[i + 1] > m1.X[i]);
    assert_close(m1.h_travel, 0.5 * m0.h_travel, 4 * FW_EPS, 0);
    /* the coarse one: about n/2 elements, the same features as nodes */
    assert_true(mc.M >= m0.M / 2 && mc.M <= m0.M / 2 + 4);
    assert_true(mc.X[mc.ic] == g.c && mc.X[mc.id] == g.d);
    assert_true(mc.X[mc.M] == g.xmax);
    fw_mesh_free(&m0);
    fw_mesh_free(&m1);
    fw_mesh_free(&mc);
  }
  char msg[FW_MSG_LEN] = "";
  fw_mesh m = {0};
  geom g = gs[0];
  assert_int_equal(fw_mesh_build(&m, 1001, 2, g.d, g.c, g.xmax, msg),
                   FW_ERR_MESH);
  assert_null(m.X);
  assert_non_null(strstr(msg, "nodes = 1001 refined 2 times is 4004 elements"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_mesh_paper_cases),
      cmocka_unit_test(test_mesh_hertz_and_unit_cases),
      cmocka_unit_test(test_mesh_refuses_too_few_nodes),
      cmocka_unit_test(test_mesh_thin_slip_zone),
      cmocka_unit_test(test_mesh_thin_stick_zone),
      cmocka_unit_test(test_mesh_flat_punch),
      cmocka_unit_test(test_mesh_refine_nests),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
