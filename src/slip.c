/* The slip amplitude at Q = Q* (6.4) with the shear (6.5):
 *   q = p - q* in the stick zone, q = p in the slip zones,
 *   s(x) = int_0^a ln|(x^2 - t^2)/(c*^2 - t^2)| q(t) dt + gamma k_t p w,
 * for c* <= x <= a (0 in the stick zone). The kernel is the log kernel of
 * the contact equation minus its row at x = c*, so s(c*) = 0 exactly. This
 * file gives the integral part; the third-body term is solved with the wear
 * step (wear.c), since w depends on s. */
#include "fw_disc.h"

void fw_slip_sigma(const fw_disc *c, int n, const double *K, const double *kc,
                   const double *p, double *q, double *sig) {
  int ic = c->mesh.ic;
  /* q* is 0 from c* on, so also at the moving node b (index n-1 <= M) */
  for (int j = 0; j < n; j++) q[j] = p[j] - c->qstar[j];
  for (int i = 0; i < n; i++) {
    double sum = 0;
    if (i > ic)
      for (int j = 0; j < n; j++) sum += (K[i + (size_t)j * n] - kc[j]) * q[j];
    sig[i] = sum;
  }
}
