/* The slip amplitude at Q = Q* (6.4) with the shear (6.5):
 *   q = p - q* in the stick zone, q = p in the slip zones,
 *   s(x) = int_0^a ln|(x^2 - t^2)/(c*^2 - t^2)| q(t) dt + gamma k_t p w,
 * for c* <= x <= a (0 in the stick zone). The kernel is the log kernel of
 * the contact equation minus its row at x = c*, so s(c*) = 0 exactly. This
 * file gives the integral part; the third-body term is solved with the wear
 * step (wear.c), since w depends on s.
 *
 * The contact equation (6.2) needs K p at the collocation points anyway,
 * and K q = K p - K q*: q* lives on the stick nodes, whose columns of K are
 * those of the fixed mesh's table Kfix (the stick nodes are fixed nodes
 * before the last active one), so K q* is a constant of the case at the
 * fixed rows (fw_slip_setup) and a sum over the stick nodes at the row of
 * the moving node b. */
#include <stdlib.h>
#include "fw_disc.h"

int fw_slip_setup(fw_disc *c) {
  int M = c->mesh.M, ic = c->mesh.ic;
  size_t nf = (size_t)M + 1;
  c->kqstar = malloc(nf * sizeof *c->kqstar);
  if (!c->kqstar) return FW_ERR_NOMEM;
  for (size_t i = 0; i < nf; i++) {
    double sum = 0;
    for (int j = 0; j < ic; j++) sum += c->wk.Kfix[i + j * nf] * c->qstar[j];
    c->kqstar[i] = sum;
  }
  return FW_OK;
}

void fw_slip_sigma(const fw_disc *c, int n, const double *K, const double *kc,
                   const double *kp, const double *p, double *q, double *sig) {
  int ic = c->mesh.ic, m = n - 1;
  /* q* is 0 from c* on, so also at the moving node b (index n-1 <= M) */
  double kq = 0;
  for (int j = 0; j < n; j++) {
    q[j] = p[j] - c->qstar[j];
    kq += kc[j] * q[j];
  }
  for (int i = 0; i <= ic && i < n; i++) sig[i] = 0;
  /* (K q)_i - kc . q on the slip-zone rows (none unless m > ic, and then
   * the stick columns j < ic are fixed ones) */
  for (int i = ic + 1; i < n; i++) {
    double kqs = c->kqstar[i];
    if (i == m) {
      kqs = 0;
      for (int j = 0; j < ic; j++) kqs += K[m + (size_t)j * n] * c->qstar[j];
    }
    sig[i] = kp[i] - kqs - kq;
  }
}
