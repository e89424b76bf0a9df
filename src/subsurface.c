/* Stresses below the surface of the half-plane z >= 0 under even
 * piecewise-linear normal and tangential tractions, in closed form element
 * by element (fw_cycle.h gives the formulas). Johnson's conventions
 * (Contact Mechanics, eq. 2.23): tension positive, z into the lower body,
 * the pressure p pressing it and the shear q acting on it in +x; then
 * szz(x, 0) = -p, sxz(x, 0) = -q and sxx(x, 0) = -p - (2/pi) PV int q /
 * (x - s) ds, the surface stress (4.10).
 *
 * The logarithms: ln w is the principal branch. For z > 0 the points
 * zeta - s lie in the upper half-plane; on the surface z = +0 keeps the
 * imaginary part +0, so ln(x - s) = ln|x - s| + i pi for s > x, the limit
 * from inside the body. A constant C = ln zeta is subtracted from every
 * logarithm (it cancels, sum_k J_k = sum_k J_k s_k = 0): what is summed is
 * then ln(1 - s/zeta), small far from the contact, which keeps the far
 * field (~ P / r) from drowning in the cancellation of ~ zeta ln zeta
 * terms. Far out (|zeta| > FAR times the last node) even that loses digits
 * like r/a; there, with u = s / zeta, the pairs +-s are summed as series
 * in v = u^2 with their linear parts taken out (sum J_k s_k = 0):
 *   w ln w -> zeta [chi(u) + chi(-u)] = 2 zeta sum_i v^i / (2i (2i - 1)),
 *   ln w   -> lambda(u) + lambda(-u) = -sum_i v^i / i,
 * chi(u) = (1 - u) ln(1 - u) + u, lambda(u) = ln(1 - u) + u. */
#include <math.h>
#include <stdlib.h>
#include "fw_cycle.h"

static double complex mkc(double re, double im) {
  double complex r;
  ((double *)&r)[0] = re;
  ((double *)&r)[1] = im;
  return r;
}

int fw_sub_point_alloc(fw_sub_point *pt, int n) {
  pt->n = n;
  pt->A = malloc((size_t)n * sizeof *pt->A);
  pt->B = malloc((size_t)n * sizeof *pt->B);
  if (!pt->A || !pt->B) {
    fw_sub_point_free(pt);
    return FW_ERR_NOMEM;
  }
  return FW_OK;
}

void fw_sub_point_free(fw_sub_point *pt) {
  free(pt->A);
  free(pt->B);
  pt->A = pt->B = NULL;
}

/* w (ln w - C) and ln w - C of w = zeta - s; 0 and 0 at w = 0 (only on the
 * surface, where Phi' is not used: its coefficient is z = 0). */
static void term(double complex zeta, double complex C, double s,
                 double complex *A, double complex *B) {
  double complex w = mkc(creal(zeta) - s, cimag(zeta));
  if (w == 0) {
    *A = *B = 0;
    return;
  }
  double complex l = clog(w) - C;
  *A = w * l;
  *B = l;
}

static double complex shift(double complex zeta) {
  return zeta == 0 ? 0 : clog(zeta);
}

#define FAR 4.0

/* The pair +-s far out: A and B of the series (|s / zeta| <= 1/FAR). */
static void far_pair(double complex zeta, double s, double complex *A,
                     double complex *B) {
  double complex u = s / zeta, v = u * u, vi = v, sa = 0, sb = 0;
  for (int i = 1; i < 60; i++) {
    double complex ta = vi / (2.0 * i * (2.0 * i - 1)), tb = vi / i;
    sa += ta;
    sb += tb;
    if (cabs(tb) <= 1e-17 * cabs(sb)) break;
    vi *= v;
  }
  *A = 2.0 * zeta * sa;
  *B = -sb;
}

/* A and B of the pair +-s (one node at s = 0). */
static void pair(const fw_sub_point *pt, double s, double complex *A,
                 double complex *B) {
  if (pt->far) {
    far_pair(pt->zeta, s, A, B);
    return;
  }
  double complex C = pt->C, Ap, Bp, Am, Bm;
  if (s == 0) {
    term(pt->zeta, C, 0.0, A, B);
    return;
  }
  term(pt->zeta, C, s, &Ap, &Bp);
  term(pt->zeta, C, -s, &Am, &Bm);
  *A = Ap + Am;
  *B = Bp + Bm;
}

void fw_sub_point_set(fw_sub_point *pt, const double *t, double x, double z) {
  pt->zeta = mkc(x, z + 0.0);
  pt->C = shift(pt->zeta);
  pt->far = cabs(pt->zeta) > FAR * t[pt->n - 1];
  for (int k = 0; k < pt->n; k++) pair(pt, t[k], &pt->A[k], &pt->B[k]);
}

void fw_sub_density(const fw_sub_point *pt, const double *t, const double *v,
                    int k, double tend, double complex *Phi,
                    double complex *dPhi) {
  double complex sA = 0, sB = 0;
  double s_prev = 0;
  for (int j = 0; j < k; j++) {
    double t1 = j + 1 < k ? t[j + 1] : tend, v1 = j + 1 < k ? v[j + 1] : 0.0;
    double s = (v1 - v[j]) / (t1 - t[j]);
    double J = j == 0 ? 2.0 * s : s - s_prev; /* the node 0 is counted once */
    sA += J * pt->A[j];
    sB += J * pt->B[j];
    s_prev = s;
  }
  if (k > 0) { /* the jump -s_prev at +-tend */
    double complex A, B;
    if (k < pt->n && tend == t[k]) {
      A = pt->A[k];
      B = pt->B[k];
    } else {
      pair(pt, tend, &A, &B);
    }
    sA -= s_prev * A;
    sB -= s_prev * B;
  }
  *Phi = sA / M_PI;
  *dPhi = sB / M_PI;
}

void fw_sub_singular(double complex zeta, double B, double c,
                     double complex *Phi, double complex *dPhi) {
  double complex r = csqrt(mkc(creal(zeta) - c, cimag(zeta))) *
                     csqrt(mkc(creal(zeta) + c, cimag(zeta)));
  *Phi = B / r;
  *dPhi = -B * zeta / (r * r * r);
}

void fw_sub_stress(double z, double complex Phi, double complex dPhi,
                   double complex Psi, double complex dPsi, double *sxx,
                   double *szz, double *sxz) {
  if (z == 0) dPhi = dPsi = 0; /* their coefficient; infinite at nodes */
  *sxx = cimag(Phi) + z * creal(dPhi) - 2.0 * creal(Psi) + z * cimag(dPsi);
  *szz = cimag(Phi) - z * creal(dPhi) - z * cimag(dPsi);
  *sxz = -z * cimag(dPhi) + cimag(Psi) + z * creal(dPsi);
}
