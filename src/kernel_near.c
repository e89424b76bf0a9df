/* The kernel g(x, t) = G2(x - t) + G2(x + t) (kernel.c) for a fixed x and a
 * t that moves a little between calls: the moving nodes b and a of the
 * contact solver's rows (contact.c), which Newton's iterations and the
 * steps in N move by small amounts. The logarithms are taken once at a
 * reference t0, and g is carried to t = t0 + e by its Taylor polynomial,
 *   g(t) = sum_k c_k e^k,  c_k = g^(k)(t0) / k!,
 * to e^6, with G2' = u (ln|u| - 1), G2'' = ln|u| and G2^(k) = (-1)^(k-1)
 * (k-3)! / u^(k-2) for k >= 3 at u = x - t0 and x + t0, while |e| is at
 * most NEAR_MAX of both distances; farther away the logarithms are taken
 * again at t (the new reference), so that a call at t0 itself gives
 * fw_kernel_g's value. */
#include <math.h>
#include "fw_disc.h"

/* The terms of G2(u +- e) beyond e^3 are u^2 |z|^k / (k (k-1) (k-2)), z =
 * e / u: up to e^6 and |z| <= NEAR_MAX = 2^-8 the remainder is below
 * 2^-56 u^2 / 210, far under the rounding of G2 itself (2^-53 u^2 |ln|u| /
 * 2 - 3/4|, at least 2^-56 u^2 for the |u| < 3 of the contact). On the
 * paper's case (n = 200, N = 0 to 1e6) 2^-8 and e^6 took 157.5e6
 * instructions, 2^-11 and e^4 158.7e6: Newton's iterates move t by less,
 * the steps in N move it past either. */
#define NEAR_MAX 0x1p-8

/* The reference at t, or none where t is a singularity (G2(0) = 0: no
 * logarithm to keep); g(x, t) in *g either way. */
static void reference(fw_kernel_near *k, double x, double t, double *g) {
  double um = x - t, up = x + t;
  if (um == 0.0 || up == 0.0) {
    fw_kernel_near_reset(k);
    *g = fw_kernel_g(x, t);
    return;
  }
  double lm = log(fabs(um)), lp = log(fabs(up)), rm = 1.0 / um, rp = 1.0 / up;
  k->t0 = t;
  k->emax = NEAR_MAX * fmin(fabs(um), fabs(up));
  k->c[0] = fw_kernel_G2_log(um, lm) + fw_kernel_G2_log(up, lp);
  k->c[1] = up * (lp - 1) - um * (lm - 1);
  k->c[2] = 0.5 * (lm + lp);
  k->c[3] = (rp - rm) / 6;
  k->c[4] = -(rm * rm + rp * rp) / 24;
  k->c[5] = (rp * rp * rp - rm * rm * rm) / 60;
  k->c[6] = -(rm * rm * rm * rm + rp * rp * rp * rp) / 120;
  *g = k->c[0];
}

double fw_kernel_g_near(fw_kernel_near *k, double x, double t) {
  double e = t - k->t0;
  if (!(fabs(e) <= k->emax)) {
    double g;
    reference(k, x, t, &g);
    return g;
  }
  const double *c = k->c;
  return c[0] + e * (c[1] + e * (c[2] + e * (c[3] + e * (c[4] + e * (c[5] + e * c[6])))));
}

void fw_kernel_near_reset(fw_kernel_near *k) {
  k->t0 = NAN;
  k->emax = -1;
  for (int j = 0; j < 7; j++) k->c[j] = 0;
}

double fw_kernel_g_near_dt(const fw_kernel_near *k, double x, double t) {
  double e = t - k->t0;
  if (fabs(e) <= k->emax) {
    const double *c = k->c;
    return c[1] + e * (2 * c[2] + e * (3 * c[3] + e * (4 * c[4] + e * (5 * c[5] + e * 6 * c[6]))));
  }
  /* dg/dt = G2'(x + t) - G2'(x - t), G2'(u) = u (ln|u| - 1) */
  double um = x - t, up = x + t;
  double dm = um == 0.0 ? 0.0 : um * (log(fabs(um)) - 1);
  double dp = up == 0.0 ? 0.0 : up * (log(fabs(up)) - 1);
  return dp - dm;
}
