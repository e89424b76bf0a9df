/* The running-in against a converged reference built differently: the
 * paper's case (P-bar 0.631e-5, Q-bar 0.31e-5, K_w-bar 0.0495, d-bar 0.002,
 * kappa-bar 1.1, k_t-bar 0.57, mu = 0.5 for the stress), gamma = 0 and 0.5,
 * at N = 1e2, 1e3, 1e4, 1e5: a(N), W(N), w at x1 = c* + 0.3 (a(0) - c*) and
 * x2 = c* + 0.7 (a(0) - c*), s(x1), q(x1), q(x3 = c* / 2), sigma_xx(x1).
 *
 * Reference: BDF2 runs at FW_RTOL = 1e-7 on n = 200, 400 and 800 elements
 * (time errors below 1e-6 of the values), extrapolated in n by Richardson
 * with the order observed from the three (clipped to [1, 2]); its
 * uncertainty is taken as the difference of the first- and second-order
 * extrapolations (1e-4 of the values or less). The runs under test are at
 * n = 100 and 200 and FW_RTOL = 1e-6. Tolerances per entry (relative):
 * 3 x the error measured for that n and N plus 2 x the reference's
 * uncertainty. Measured errors at n = 200: a 3e-5 to 1.4e-4, W 2e-5 to
 * 1.3e-3, w 1.2e-4 to 1.4e-3, s 5.6e-4 to 1.4e-3, q 9e-6 to 3e-3, sigma_xx
 * 2e-5 to 7e-4; n = 100 2 to 8 times larger (the fields converge at order
 * 1.2 to 2, a(N) during the running-in more slowly, as docs say).
 * The reference is printed by build/tests/verify/running_in_reference
 * (running_in_reference.c; about 4 minutes on one core). */
#include "fw_verify.h"

#define NQ 8
static const char *NAMES[NQ] = {"a", "W", "w(x1)", "w(x2)", "s(x1)",
                                "q(x1)", "q(x3)", "sigma_xx(x1)"};

typedef struct {
  double gamma, N, ref[NQ], tol200[NQ], tol100[NQ];
} ref_row;

static const ref_row REF[] = {
    {0, 1e+02, {5.0071465161e-03, 1.9011297083e-12, 1.2361434629e-09, 3.1110301446e-09, 2.1650684416e-07, 5.7843449567e-04, 2.5340511441e-04, -9.2492530849e-04},
     {2.6e-04, 1.7e-03, 2.5e-03, 1.6e-03, 4.7e-03, 6.1e-05, 3.3e-03, 6.4e-05},
     {5.0e-04, 1.4e-03, 1.0e-02, 6.5e-03, 2.0e-02, 3.2e-04, 7.2e-03, 4.6e-04}},
    {0, 1e+03, {5.0375849066e-03, 1.9139258654e-11, 1.2681911069e-08, 3.0806009008e-08, 2.2795256515e-07, 5.7789585154e-04, 2.5411589981e-04, -9.4031510806e-04},
     {3.9e-04, 3.9e-04, 2.3e-03, 1.7e-03, 4.5e-03, 5.0e-05, 3.2e-03, 8.0e-05},
     {9.1e-04, 2.4e-03, 9.5e-03, 7.1e-03, 1.9e-02, 3.1e-04, 7.1e-03, 5.1e-04}},
    {0, 1e+04, {5.1856876506e-03, 2.0119484711e-10, 1.5853154986e-07, 2.7075102269e-07, 3.7380480860e-07, 5.1470737195e-04, 2.6106080095e-04, -1.0366083114e-03},
     {4.1e-04, 8.8e-05, 4.7e-04, 2.1e-03, 2.5e-03, 1.0e-04, 3.1e-03, 2.6e-04},
     {9.8e-04, 8.2e-04, 2.1e-03, 8.8e-03, 1.0e-02, 3.4e-04, 6.8e-03, 6.1e-04}},
    {0, 1e+05, {5.5355853134e-03, 1.2016426856e-09, 1.0140176648e-06, 1.0729785680e-06, 1.2292877934e-06, 6.1081686676e-06, 2.9470957795e-04, -6.4524391408e-04},
     {1.1e-04, 4.2e-03, 4.7e-03, 2.6e-03, 3.0e-03, 1.0e-02, 3.3e-03, 2.3e-03},
     {4.5e-04, 1.7e-02, 1.9e-02, 1.0e-02, 1.2e-02, 3.3e-02, 8.1e-03, 9.4e-03}},
    {0.5, 1e+02, {5.0044527904e-03, 1.9007783995e-12, 1.2343737667e-09, 3.1125536846e-09, 2.1588848564e-07, 5.7843420905e-04, 2.5336489277e-04, -9.2405160362e-04},
     {1.6e-04, 3.4e-04, 2.5e-03, 1.6e-03, 4.7e-03, 6.4e-05, 3.3e-03, 6.2e-05},
     {4.9e-04, 1.2e-03, 1.0e-02, 6.4e-03, 2.0e-02, 3.2e-04, 7.2e-03, 4.6e-04}},
    {0.5, 1e+03, {5.0229200501e-03, 1.9068580467e-11, 1.2503596345e-08, 3.0980753706e-08, 2.2152851766e-07, 5.7831584221e-04, 2.5372323581e-04, -9.3184548640e-04},
     {5.8e-04, 8.0e-04, 2.4e-03, 1.6e-03, 4.6e-03, 3.5e-05, 3.3e-03, 8.6e-05},
     {1.1e-03, 3.8e-03, 1.0e-02, 6.7e-03, 1.9e-02, 2.8e-04, 7.2e-03, 5.1e-04}},
    {0.5, 1e+04, {5.1174064066e-03, 1.9649891218e-10, 1.4131740799e-07, 2.9150155793e-07, 2.8599472683e-07, 5.6309447595e-04, 2.5722112726e-04, -9.9893040409e-04},
     {3.8e-04, 2.2e-04, 1.1e-03, 2.1e-03, 3.8e-03, 7.4e-05, 3.2e-03, 1.2e-04},
     {8.3e-04, 4.3e-04, 4.7e-03, 9.1e-03, 1.6e-02, 4.5e-04, 7.0e-03, 5.4e-04}},
    {0.5, 1e+05, {5.4570692782e-03, 1.8851093009e-09, 1.6711834796e-06, 1.7625302324e-06, 1.0509926580e-06, 9.3407289447e-05, 2.8633953093e-04, -6.9798783315e-04},
     {1.6e-04, 2.9e-03, 3.6e-03, 1.6e-03, 1.9e-03, 2.8e-03, 3.1e-03, 1.5e-03},
     {3.2e-04, 1.1e-02, 1.4e-02, 6.4e-03, 7.4e-03, 1.2e-02, 7.4e-03, 5.3e-03}},
};

static fw_case *make(double gamma, int n) {
  const fwv_kv kv[] = {{FW_P_BAR, 0.631e-5}, {FW_Q_BAR, 0.31e-5},
                       {FW_KW_BAR, 0.0495},  {FW_D_BAR, 0.002},
                       {FW_GAMMA, gamma},    {FW_KAPPA_BAR, 1.1},
                       {FW_KT_BAR, 0.57},    {FW_MU, 0.5},
                       {FW_NODES, n},        {FW_RTOL, 1e-6},
                       {FW_SCHEME, FW_SCHEME_BDF2}};
  return fwv_case(kv, sizeof kv / sizeof kv[0]);
}

static void values(fw_case *c, double *v) {
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), a0 = fwt_scalar(c, FW_SCALAR_A0);
  double x[3] = {cs + 0.3 * (a0 - cs), cs + 0.7 * (a0 - cs), 0.5 * cs}, w[2], q[3];
  v[0] = fwt_scalar(c, FW_SCALAR_A);
  v[1] = fwt_scalar(c, FW_SCALAR_W);
  assert_int_equal(fw_get_wear(c, 2, x, w), FW_OK);
  v[2] = w[0];
  v[3] = w[1];
  assert_int_equal(fw_get_slip(c, 1, x, &v[4]), FW_OK);
  assert_int_equal(fw_get_shear(c, 3, x, q), FW_OK);
  v[5] = q[0];
  v[6] = q[2];
  assert_int_equal(fw_get_sigma_xx(c, 1, x, &v[7]), FW_OK);
}

static void run(double gamma, int n) {
  fw_case *c = make(gamma, n);
  int bad = 0;
  for (size_t r = 0; r < sizeof REF / sizeof REF[0]; r++) {
    if (REF[r].gamma != gamma) continue;
    assert_int_equal(fw_advance(c, REF[r].N), FW_OK);
    double v[NQ];
    values(c, v);
    const double *tol = n == 200 ? REF[r].tol200 : REF[r].tol100;
    for (int q = 0; q < NQ; q++) {
      double e = fabs(v[q] / REF[r].ref[q] - 1);
      if (!(e <= tol[q])) {
        print_error("gamma %g n %d N %g %s: error %.3g > %.3g\n", gamma, n,
                    REF[r].N, NAMES[q], e, tol[q]);
        bad = 1;
      }
    }
  }
  fw_case_destroy(c);
  assert_false(bad);
}

static void test_gamma0_n100(void **state) { (void)state; run(0.0, 100); }
static void test_gamma0_n200(void **state) { (void)state; run(0.0, 200); }
static void test_gamma05_n100(void **state) { (void)state; run(0.5, 100); }
static void test_gamma05_n200(void **state) { (void)state; run(0.5, 200); }

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_gamma0_n100),
      cmocka_unit_test(test_gamma0_n200),
      cmocka_unit_test(test_gamma05_n100),
      cmocka_unit_test(test_gamma05_n200),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
