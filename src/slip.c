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
  int ic = c->mesh.ic, rows = n - ic - 1, one = 1;
  const double unit = 1.0, zero = 0.0;
  /* q* is 0 from c* on, so also at the moving node b (index n-1 <= M) */
  double kq = 0;
  for (int j = 0; j < n; j++) {
    q[j] = p[j] - c->qstar[j];
    kq += kc[j] * q[j];
  }
  for (int i = 0; i <= ic && i < n; i++) sig[i] = 0;
  if (rows <= 0) return;
  /* sig = K q - kc . q on the slip-zone rows */
  dgemv_("N", &rows, &n, &unit, K + ic + 1, &n, q, &one, &zero, sig + ic + 1,
         &one, 1);
  for (int i = ic + 1; i < n; i++) sig[i] -= kq;
}
