/* Generates the reference table of test_running_in.c (not a test; about 4
 * minutes on one core):
 *   build/tests/verify/running_in_reference
 * For gamma = 0 and 0.5, BDF2 runs at FW_RTOL = 1e-7 on n = 200, 400, 800
 * to N = 1e2 .. 1e5, the eight quantities of test_running_in.c extrapolated
 * by Richardson with their observed order (clipped to [1, 2]), printed with
 * the uncertainty (first- against second-order extrapolation, relative).
 * The tolerances of the table then add 3x the measured errors of the runs
 * under test. */
#include <math.h>
#include <stdio.h>
#include "fretwear.h"

#define NQ 8
#define NN 4

static void values(fw_case *c, double *v) {
  double cs, a0;
  fw_get_scalar(c, FW_SCALAR_C_STAR, &cs);
  fw_get_scalar(c, FW_SCALAR_A0, &a0);
  double x[3] = {cs + 0.3 * (a0 - cs), cs + 0.7 * (a0 - cs), 0.5 * cs}, w[2], q[3];
  fw_get_scalar(c, FW_SCALAR_A, &v[0]);
  fw_get_scalar(c, FW_SCALAR_W, &v[1]);
  fw_get_wear(c, 2, x, w);
  v[2] = w[0];
  v[3] = w[1];
  fw_get_slip(c, 1, x, &v[4]);
  fw_get_shear(c, 3, x, q);
  v[5] = q[0];
  v[6] = q[2];
  fw_get_sigma_xx(c, 1, x, &v[7]);
}

int main(void) {
  const double Ns[NN] = {1e2, 1e3, 1e4, 1e5}, gammas[2] = {0, 0.5};
  static double v[3][NN][NQ];
  for (int g = 0; g < 2; g++) {
    for (int r = 0; r < 3; r++) {
      fw_params *p = NULL;
      fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
      const struct { fw_param k; double v; } set[] = {
          {FW_P_BAR, 0.631e-5}, {FW_Q_BAR, 0.31e-5}, {FW_KW_BAR, 0.0495},
          {FW_D_BAR, 0.002}, {FW_GAMMA, gammas[g]}, {FW_KAPPA_BAR, 1.1},
          {FW_KT_BAR, 0.57}, {FW_MU, 0.5}, {FW_NODES, 200 << r},
          {FW_RTOL, 1e-7}, {FW_SCHEME, FW_SCHEME_BDF2}};
      for (size_t i = 0; i < sizeof set / sizeof set[0]; i++)
        fw_params_set(p, set[i].k, set[i].v);
      fw_case *c = NULL;
      if (fw_case_create(p, &c)) return 1;
      for (int j = 0; j < NN; j++) {
        if (fw_advance(c, Ns[j])) return 1;
        values(c, v[r][j]);
      }
      fw_case_destroy(c);
      fw_params_destroy(p);
    }
    for (int j = 0; j < NN; j++) {
      printf("gamma %g N %.0e\n  ref", gammas[g], Ns[j]);
      double unc[NQ];
      for (int q = 0; q < NQ; q++) {
        double d1 = v[0][j][q] - v[1][j][q], d2 = v[1][j][q] - v[2][j][q];
        double pw = d1 != 0 && d2 != 0 && d1 / d2 > 0 ? log2(d1 / d2) : 1;
        pw = fmin(2, fmax(1, pw));
        double lim = v[2][j][q] + d2 / (pow(2, pw) - 1);
        unc[q] = fabs(d2 / 3 - d2) / fabs(lim);
        printf(" %.10e", lim);
      }
      printf("\n  uncertainty");
      for (int q = 0; q < NQ; q++) printf(" %.1e", unc[q]);
      printf("\n");
    }
  }
  return 0;
}
