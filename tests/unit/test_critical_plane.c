/* Unit tests of critical_plane.c and fw_fatigue_parameters.
 *
 * Independent references:
 *  - a proportional uniaxial history sigma_xx between s_min and s_max (the
 *    other stresses 0) against the hand formulas: SWT = s_max (s_max -
 *    s_min)(1 - nu^2) / (2E) on theta = 0; Findley = k s_max / 2 +
 *    sqrt((ds/4)^2 + (k s_max/2)^2) on tan(2 theta) = ds / (2 k s_max)
 *    (or its mirror 180 - theta); Fatemi-Socie's on gamma = 2 (1 + nu)
 *    sigma cos(theta) sin(theta) / E maximised by brute force in theta;
 *  - the plane search on the stress histories of a worn case against brute
 *    force over 180000 planes (0.001 degree);
 *  - the API's results against the module applied to the API's own
 *    stress histories, and its refusals;
 *  - Ruiz's F2 against its definition from the stress history and the
 *    slip getter. */
#include <stdlib.h>
#include <string.h>

#include "fw_cycle.h"
#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define MU 0.5
#define NU 0.3

static double angle_gap(double a, double b) { /* degrees, modulo 180 */
  double d = fmod(fabs(a - b), 180.0);
  return fmin(d, 180.0 - d);
}

static void test_uniaxial(void **state) {
  (void)state;
  const double E = 2.1e11, smin = -1.0e8, smax = 3.0e8, ds = smax - smin;
  fw_cp_constants k = {E, NU, 0.4, 0.6, 5e8,
                       FW_CP_SWT | FW_CP_FINDLEY | FW_CP_FS};
  double h[4 * 29], out[6];
  for (int t = 0; t < 29; t++) { /* up from s_min to s_max and back */
    h[4 * t] = smin + ds * (1 - fabs(t - 14.0) / 14.0);
    h[4 * t + 1] = h[4 * t + 2] = h[4 * t + 3] = 0;
  }
  fw_critical_plane(h, 29, &k, out);
  assert_close(out[0], smax * ds * (1 - NU * NU) / (2 * E), 1e-13, 0);
  assert_true(angle_gap(out[1], 0) < 1e-5);
  double F = 0.5 * k.k_findley * smax +
             sqrt(ds * ds / 16 + 0.25 * k.k_findley * k.k_findley * smax * smax);
  double thF = 0.5 * atan(ds / (2 * k.k_findley * smax)) * 180 / M_PI;
  assert_close(out[2], F, 1e-13, 0);
  assert_true(fmin(angle_gap(out[3], thF), angle_gap(out[3], 180 - thF)) < 1e-5);
  double best = 0, thb = 0;
  for (int i = 0; i < 1800000; i++) {
    double th = M_PI * i / 1800000, cs = fabs(cos(th) * sin(th));
    double v = (1 + NU) * ds * cs / E * (1 + k.k_fs * smax * cos(th) * cos(th) / k.sigma_y);
    if (v > best) {
      best = v;
      thb = th * 180 / M_PI;
    }
  }
  assert_close(out[4], best, 1e-11, 0);
  assert_true(fmin(angle_gap(out[5], thb), angle_gap(out[5], 180 - thb)) < 1e-3);
}

static fw_case *worn(void) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0.0, 100, FW_SCHEME_BDF2);
  assert_non_null(p);
  assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  assert_int_equal(fw_advance(c, 3e3), FW_OK);
  return c;
}

#define M 11
#define NP 6
static void test_search_against_brute_force(void **state) {
  (void)state;
  fw_case *c = worn();
  double a = fwt_scalar(c, FW_SCALAR_A), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  double x[NP] = {-cs, -0.9 * a, -1.02 * a, 0.5 * cs, -cs, 0.95 * a};
  double z[NP] = {0.02 * a, 0.05 * a, 0.01 * a, 0.3 * a, 0, 0.1 * a};
  static double h[NP * 8 * M];
  double out[6 * NP], ref[6];
  assert_int_equal(fw_cycle_get_stress_history(c, M, NU, NP, x, z, h), FW_OK);
  fw_fatigue_constants kc = {FW_FATIGUE_SWT | FW_FATIGUE_FINDLEY |
                             FW_FATIGUE_FATEMI_SOCIE, NU, 0.3, 0.5, 1e-3};
  assert_int_equal(fw_fatigue_parameters(c, &kc, M, NP, x, z, out), FW_OK);
  double E = 4 * (1 - NU * NU) / M_PI; /* E in sigma-bar units */
  fw_cp_constants k = {E, NU, 0.3, 0.5, 1e-3, FW_CP_SWT | FW_CP_FINDLEY | FW_CP_FS};
  for (int i = 0; i < NP; i++) {
    const double *hi = h + i * 8 * M;
    fw_critical_plane(hi, 2 * M, &k, ref);
    for (int q = 0; q < 6; q++) assert_close(out[6 * i + q], ref[q], 0, 0);
    double best[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, th[3] = {0, 0, 0};
    for (int j = 0; j < 180000; j++) {
      double v[3], t = M_PI * j / 180000;
      fw_critical_plane_at(hi, 2 * M, &k, t, v);
      for (int q = 0; q < 3; q++)
        if (v[q] > best[q]) {
          best[q] = v[q];
          th[q] = 180.0 * j / 180000;
        }
    }
    for (int q = 0; q < 3; q++) {
      /* the search is at least as good as the brute force, and the brute
       * force within its step of the search's plane */
      double v[3];
      fw_critical_plane_at(hi, 2 * M, &k, out[6 * i + 2 * q + 1] * M_PI / 180, v);
      /* (the reported angle is rounded through degrees) */
      assert_close(v[q], out[6 * i + 2 * q], 1e-12, 0);
      assert_true(out[6 * i + 2 * q] >= best[q] - 4 * FW_EPS * fabs(best[q]));
      /* ... and above it by at most the brute force's variation over one
       * of its steps at its best plane */
      double vp[3], vm[3], hb = M_PI / 180000, tb = th[q] * M_PI / 180;
      fw_critical_plane_at(hi, 2 * M, &k, tb + hb, vp);
      fw_critical_plane_at(hi, 2 * M, &k, tb - hb, vm);
      double var = fmax(fabs(vp[q] - best[q]), fabs(vm[q] - best[q]));
      assert_true(out[6 * i + 2 * q] <= best[q] + var);
      assert_true(out[6 * i + 2 * q + 1] >= 0 && out[6 * i + 2 * q + 1] < 180);
    }
  }
  fw_case_destroy(c);
}

static void test_refusals(void **state) {
  (void)state;
  fw_case *c = worn();
  double x[1] = {0}, z[1] = {0}, out[6];
  fw_fatigue_constants k = {FW_FATIGUE_FINDLEY, NU, NAN, 0, 0};
  assert_int_equal(fw_fatigue_parameters(c, &k, 5, 1, x, z, out),
                   FW_ERR_MISSING_PARAM);
  assert_non_null(strstr(fw_case_errmsg(c), "k_findley"));
  k.criteria = FW_FATIGUE_FATEMI_SOCIE;
  k.k_fs = 0.5;
  assert_int_equal(fw_fatigue_parameters(c, &k, 5, 1, x, z, out),
                   FW_ERR_MISSING_PARAM);
  assert_non_null(strstr(fw_case_errmsg(c), "sigma_y"));
  k.criteria = 0;
  assert_int_equal(fw_fatigue_parameters(c, &k, 5, 1, x, z, out),
                   FW_ERR_BAD_ARGUMENT);
  k.criteria = FW_FATIGUE_SWT;
  assert_int_equal(fw_fatigue_parameters(c, &k, 1, 1, x, z, out),
                   FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(c), "M = 1"));
  assert_int_equal(fw_fatigue_parameters(c, &k, 5, 1, x, z, out), FW_OK);
  fw_case_destroy(c);
}

/* Ruiz's F2 from its definition: the largest tensile sigma_xx(x, 0) and
 * |tau_xz(x, 0)| = |q| over the cycle, times the slip amplitude; 0 in the
 * stick zone (no slip) and where sigma_xx stays compressive. */
static void test_ruiz(void **state) {
  (void)state;
  fw_case *c = worn();
  double a = fwt_scalar(c, FW_SCALAR_A), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  double x[7] = {-1.1 * a, -0.99 * a, -0.5 * (a + cs), -cs, 0, 0.5 * (a + cs), 0.99 * a};
  double z[7] = {0, 0, 0, 0, 0, 0, 0}, f2[7], s[7];
  static double h[7 * 8 * M];
  assert_int_equal(fw_fatigue_ruiz(c, M, 7, x, f2), FW_OK);
  assert_int_equal(fw_cycle_get_stress_history(c, M, NU, 7, x, z, h), FW_OK);
  assert_int_equal(fw_get_slip(c, 7, x, s), FW_OK);
  double fmx = 0;
  for (int i = 0; i < 7; i++) {
    double smax = 0, qmax = 0;
    for (int t = 0; t < 2 * M; t++) {
      smax = fmax(smax, h[(i * 2 * M + t) * 4]);
      qmax = fmax(qmax, fabs(h[(i * 2 * M + t) * 4 + 2]));
    }
    assert_close(f2[i], smax * qmax * s[i], 4 * FW_EPS, 0);
    fmx = fmax(fmx, f2[i]);
  }
  assert_true(fmx > 0);
  assert_true(f2[3] == 0 && f2[4] == 0 && f2[0] == 0); /* stick, outside */
  fw_case_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_uniaxial),
      cmocka_unit_test(test_search_against_brute_force),
      cmocka_unit_test(test_refusals),
      cmocka_unit_test(test_ruiz),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
