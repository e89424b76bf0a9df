/* Surface stress (4.10), dimensionless (README, correction 7):
 *   sigma-bar(x) = -p-bar(x) + mu (2/pi) PV int_{-a}^{a} q-bar(t)/(t - x) dt,
 * on the whole line, integrated exactly for the piecewise-linear q of the
 * mesh (kernel.c). Positive is tensile; with Q = +Q* the tensile peak is on
 * the trailing side x < 0. */
#include <math.h>
#include "fw_disc.h"

/* p and q are nodal on t[0..m] with the value at t[m] = a implied 0; p(x) is
 * the linear interpolant (0 outside |x| < a). */
double fw_stress_sigma_xx(int m, const double *t, const double *p,
                          const double *q, double mu, double x) {
  double ax = fabs(x), px = 0;
  if (ax < t[m]) {
    int k = 0;
    while (t[k + 1] <= ax) k++;
    double pk1 = k + 1 < m ? p[k + 1] : 0.0;
    px = p[k] + (pk1 - p[k]) * (ax - t[k]) / (t[k + 1] - t[k]);
  }
  return -px + mu * (2.0 / M_PI) * fw_kernel_hilbert(m, t, q, x);
}
