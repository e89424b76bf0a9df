/* The kernel g(x, t) = G2(x - t) + G2(x + t) (kernel.c) for a fixed x and a
 * t that moves a little between calls: the moving nodes b and a of the
 * contact solver's rows (contact.c), which Newton's iterations and the
 * steps in N move by small amounts. The logarithms are taken once at a
 * reference t0 and carried to t by
 *   ln|x - t| = ln|x - t0| + log1p(-(t - t0) / (x - t0)),
 *   ln|x + t| = ln|x + t0| + log1p((t - t0) / (x + t0)),
 * log1p by its series while both arguments are at most NEAR_MAX; farther
 * away the logarithms are taken again at t (the new reference), so that a
 * call at t0 itself gives fw_kernel_g's value. */
#include <math.h>
#include "fw_disc.h"

/* log1p(z) = z - z^2/2 + z^3/3 - ... to the z^N term: the remainder is at
 * most |z|^(N+1) / ((N + 1) (1 - |z|)), below 2^-54 |z| (under the rounding
 * of log1p itself) with N = 3 for |z| <= 2^-18 and N = 5 for |z| <=
 * NEAR_MAX = 2^-11. Within a Newton solve t moves by far less than that
 * share of the distances to the nodes, except next to the edge, and a
 * larger NEAR_MAX (more terms) measured no faster: the steps in N move t
 * past it anyway. */
#define NEAR_MAX 0x1p-11

static double log1p_series(double z) {
  if (fabs(z) <= 0x1p-18) return z * (1 - z * (0.5 - z * (1.0 / 3)));
  return z * (1 - z * (0.5 - z * (1.0 / 3 - z * (0.25 - z * 0.2))));
}

double fw_kernel_g_near(fw_kernel_near *k, double x, double t) {
  double um = x - t, up = x + t;
  double e = t - k->t0, zm = -e * k->rm, zp = e * k->rp;
  if (!(fabs(zm) <= NEAR_MAX && fabs(zp) <= NEAR_MAX)) {
    if (um == 0.0 || up == 0.0) { /* G2(0) = 0: no logarithm to keep */
      fw_kernel_near_reset(k);
      return fw_kernel_g(x, t);
    }
    k->t0 = t;
    k->lm = log(fabs(um));
    k->lp = log(fabs(up));
    k->rm = 1.0 / um;
    k->rp = 1.0 / up;
    return fw_kernel_G2_log(um, k->lm) + fw_kernel_G2_log(up, k->lp);
  }
  return fw_kernel_G2_log(um, k->lm + log1p_series(zm)) +
         fw_kernel_G2_log(up, k->lp + log1p_series(zp));
}

void fw_kernel_near_reset(fw_kernel_near *k) {
  k->t0 = NAN;
  k->lm = k->lp = k->rm = k->rp = 0.0;
}

double fw_kernel_g_near_dt(const fw_kernel_near *k, double x, double t) {
  double um = x - t, up = x + t;
  double e = t - k->t0, zm = -e * k->rm, zp = e * k->rp;
  int near = fabs(zm) <= NEAR_MAX && fabs(zp) <= NEAR_MAX;
  /* dg/dt = G2'(x + t) - G2'(x - t), G2'(u) = u (ln|u| - 1) */
  double dm = um == 0.0 ? 0.0
                        : um * ((near ? k->lm + log1p_series(zm)
                                      : log(fabs(um))) - 1);
  double dp = up == 0.0 ? 0.0
                        : up * ((near ? k->lp + log1p_series(zp)
                                      : log(fabs(up))) - 1);
  return dp - dm;
}
