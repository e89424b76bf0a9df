/* Critical-plane fatigue parameters of a stress history at one material
 * point, over the planes normal to the x-z plane (plane strain: the
 * out-of-plane shears vanish). On the plane with normal n = (cos theta,
 * sin theta), with phi = 2 theta:
 *   sigma_n = (sxx + szz)/2 + (sxx - szz)/2 cos phi + sxz sin phi,
 *   tau     = (szz - sxx)/2 sin phi + sxz cos phi,
 *   eps_n   = (exx + ezz)/2 + (exx - ezz)/2 cos phi + gxz/2 sin phi,
 *   gamma   = (ezz - exx) sin phi + gxz cos phi (engineering shear),
 * with plane-strain Hooke's law exx = ((1 - nu^2) sxx - nu (1 + nu) szz)/E,
 * ezz likewise, gxz = 2 (1 + nu) sxz / E. Over the history:
 *   SWT          = max_theta sigma_n,max (eps_n,max - eps_n,min)/2,
 *   Findley      = max_theta (tau_max - tau_min)/2 + k_F sigma_n,max,
 *   Fatemi-Socie = max_theta (gamma_max - gamma_min)/2
 *                            (1 + k_FS sigma_n,max / sigma_y).
 * The search: every plane of a grid of GRID steps over [0, 180) degrees,
 * then golden-section search on the grid step either side of the best one
 * down to TOL degrees (the parameter is a max over instants of smooth
 * functions: piecewise smooth in theta, unimodal on so short a bracket). */
#include <math.h>
#include <stdlib.h>
#include "fw_cycle.h"

#define GRID 360   /* 0.5 degree */
#define TOL 1e-6   /* degrees */

/* Per instant, the coefficients of sigma_n = A + B cos phi + C sin phi and
 * eps_n = Ae + Be cos phi + Ce sin phi (then tau = C cos phi - B sin phi,
 * gamma = 2 (Ce cos phi - Be sin phi)). */
typedef struct { double A, B, C, Ae, Be, Ce; } coef;

static void coefficients(const double *hist, int T, const fw_cp_constants *k,
                         coef *cf) {
  double nu = k->nu, E = k->E;
  for (int t = 0; t < T; t++) {
    double sxx = hist[4 * t], szz = hist[4 * t + 1], sxz = hist[4 * t + 2];
    double exx = ((1 - nu * nu) * sxx - nu * (1 + nu) * szz) / E;
    double ezz = ((1 - nu * nu) * szz - nu * (1 + nu) * sxx) / E;
    double gxz = 2 * (1 + nu) * sxz / E;
    cf[t].A = 0.5 * (sxx + szz);
    cf[t].B = 0.5 * (sxx - szz);
    cf[t].C = sxz;
    cf[t].Ae = 0.5 * (exx + ezz);
    cf[t].Be = 0.5 * (exx - ezz);
    cf[t].Ce = 0.5 * gxz;
  }
}

static void plane(const coef *cf, int T, const fw_cp_constants *k,
                  double theta, double v[3]) {
  double cp = cos(2 * theta), sp = sin(2 * theta);
  double snmax = -HUGE_VAL, emax = -HUGE_VAL, emin = HUGE_VAL;
  double tmax = -HUGE_VAL, tmin = HUGE_VAL, gmax = -HUGE_VAL, gmin = HUGE_VAL;
  for (int t = 0; t < T; t++) {
    const coef *c = cf + t;
    double sn = c->A + c->B * cp + c->C * sp, tau = c->C * cp - c->B * sp;
    double en = c->Ae + c->Be * cp + c->Ce * sp;
    double g = 2 * (c->Ce * cp - c->Be * sp);
    snmax = fmax(snmax, sn);
    emax = fmax(emax, en);
    emin = fmin(emin, en);
    tmax = fmax(tmax, tau);
    tmin = fmin(tmin, tau);
    gmax = fmax(gmax, g);
    gmin = fmin(gmin, g);
  }
  v[0] = snmax * 0.5 * (emax - emin);
  v[1] = 0.5 * (tmax - tmin) + k->k_findley * snmax;
  v[2] = 0.5 * (gmax - gmin) * (1 + k->k_fs * snmax / k->sigma_y);
}

void fw_critical_plane_at(const double *hist, int T, const fw_cp_constants *k,
                          double theta, double v[3]) {
  coef *cf = malloc((size_t)T * sizeof *cf);
  if (!cf) {
    v[0] = v[1] = v[2] = NAN;
    return;
  }
  coefficients(hist, T, k, cf);
  plane(cf, T, k, theta, v);
  free(cf);
}

static double value(const coef *cf, int T, const fw_cp_constants *k,
                    double deg, int which) {
  double v[3];
  plane(cf, T, k, deg * (M_PI / 180), v);
  return v[which];
}

/* Golden-section search for the maximum on [lo, hi] (degrees). */
static double golden(const coef *hist, int T, const fw_cp_constants *k,
                     int which, double lo, double hi, double *best) {
  const double g = 0.5 * (sqrt(5.0) - 1);
  double a = lo, b = hi, x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = value(hist, T, k, x1, which), f2 = value(hist, T, k, x2, which);
  while (b - a > TOL) {
    if (f1 >= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = value(hist, T, k, x1, which);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = value(hist, T, k, x2, which);
    }
  }
  *best = f1 >= f2 ? f1 : f2;
  return f1 >= f2 ? x1 : x2;
}

int fw_critical_plane(const double *hist, int T, const fw_cp_constants *k,
                      double out[6]) {
  coef *cf = malloc((size_t)T * sizeof *cf);
  if (!cf) return FW_ERR_NOMEM;
  coefficients(hist, T, k, cf);
  double best[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  int ib[3] = {0, 0, 0};
  for (int i = 0; i < GRID; i++) {
    double v[3];
    plane(cf, T, k, M_PI * i / GRID, v);
    for (int c = 0; c < 3; c++)
      if (v[c] > best[c]) {
        best[c] = v[c];
        ib[c] = i;
      }
  }
  const unsigned bits[3] = {FW_CP_SWT, FW_CP_FINDLEY, FW_CP_FS};
  for (int c = 0; c < 3; c++) {
    if (!(k->which & bits[c])) continue;
    double step = 180.0 / GRID, th0 = ib[c] * step, v;
    double th = golden(cf, T, k, c, th0 - step, th0 + step, &v);
    if (!(v >= best[c])) { /* the grid plane itself (a kink at it) */
      v = best[c];
      th = th0;
    }
    th = fmod(th, 180.0);
    if (th < 0) th += 180.0;
    if (th > 180.0 - TOL) th = 0.0; /* the same plane */
    out[2 * c] = v;
    out[2 * c + 1] = th;
  }
  free(cf);
  return FW_OK;
}
