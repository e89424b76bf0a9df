/* The asymptotic state N -> infinity (section 5) for a general profile, by
 * quadrature (profile_general.c), scaled units; A = P-bar - Q-bar.
 *   p_inf(x) = pi-bar(x, c*) + A / (pi sqrt(c*^2 - x^2)), |x| < c*  (5.1)
 * (the form of README correction 2: (5.1) = (5.5) / mu + q_inf (5.4)).
 * The wear (5.7): for x > c*, d/dx int p_inf(t) ln|...| dt is the outer
 * Hilbert transform of p_inf, which for the pi-bar part is
 *   F(x) = (k/pi) int_{-c}^{c} f'(t) / (sqrt(c^2 - t^2) (x - t)) dt,
 * k = sqrt(x^2 - c^2), and A / k for the rest. With t = c sin(theta) and
 * the s-integral done in closed form,
 *   G(x, t) = int_c^x sqrt(s^2 - c^2) / (s - t) ds
 *           = k + t acosh(x/c) - 2 sqrt(c^2 - t^2)
 *                 atan(sqrt((c + t)(x - c) / ((c - t)(x + c)))),
 * Phi(x) - Phi(c*) = f(x) - f(c*) - H(x) - A acosh(x/c*), with
 *   H(x) = (1/pi) int_{-pi/2}^{pi/2} f'(t) G(x, t) dtheta,
 * one smooth quadrature (profile.c has the same H in closed form for (7.1)).
 * Then (1 - gamma) w_inf(x) = Phi(a_inf) - Phi(x), a_inf is the root of
 * Phi(a) = Phi(c*) (w_inf(c*) = 0), and, integrating by parts, the removed
 * volume (one side) is
 *   (1 - gamma) W_inf = int_{c*}^{a_inf} (x - c*) Phi'(x) dx
 *     = int_{c*}^{a_inf} (x - c*) f'(x) dx
 *       - (1/pi) int f'(t) (t - c*) G(a_inf, t) dtheta
 *       - A (sqrt(a_inf^2 - c*^2) - c* acosh(a_inf / c*))
 * (the sqrt(x^2 - c^2) part of (x - c)/(x - t) integrates against the odd
 * f' to 0). Nothing of the third body enters. */
#include <math.h>
#include "fw_profile.h"

typedef struct { fw_gprofile *gp; double c, x; int volume; } hint;

static double G(double x, double t, double c) {
  double k = sqrt((x - c) * (x + c));
  return k + t * acosh(x / c) -
         2.0 * sqrt((c - t) * (c + t)) *
             atan2(sqrt((c + t) * (x - c)), sqrt((c - t) * (x + c)));
}

static double H_integrand(double th, void *p) {
  const hint *h = p;
  double t = h->c * sin(th), F, Fp;
  fw_gprofile_eval(h->gp, t, &F, &Fp);
  return Fp * G(h->x, t, h->c) * (h->volume ? t - h->c : 1.0);
}

/* (1/pi) int f'(t) G(x, t) [(t - c) when volume] dtheta. Near theta =
 * +-pi/2 the atan term of G is atan(eps/phi), phi = pi/2 - |theta|,
 * eps = sqrt(2 (x - c)/c): it varies on the scale eps there. */
static int H_of(fw_gprofile *gp, double x, double c, int volume, double *H,
                char *msg) {
  hint h = {gp, c, x, volume};
  int st = fw_gprofile_integrate(gp, H_integrand, &h, c, -0.5 * M_PI,
                                 0.5 * M_PI, NAN, sqrt(2 * (x - c) / c), H,
                                 "asymptotic wear (5.7)", msg);
  *H /= M_PI;
  return st;
}

static double f_of(fw_gprofile *gp, double x) {
  double F, Fp;
  fw_gprofile_eval(gp, x, &F, &Fp);
  return F;
}

/* Phi(x) - Phi(c), x >= c. */
static int Phi_gap(fw_gprofile *gp, double x, double c, double A, double *g,
                   char *msg) {
  double H = 0;
  int st = x > c ? H_of(gp, x, c, 0, &H, msg) : FW_OK;
  *g = f_of(gp, x) - f_of(gp, c) - H - A * acosh(fmax(1.0, x / c));
  return st;
}

typedef struct { fw_gprofile *gp; double c, A; int st; char *msg; } ainf_eq;

/* Finite always (GSL's Brent); a failure is kept in st. */
static double ainf_residual(double a, void *p) {
  ainf_eq *e = p;
  double g = 0;
  if (!e->st) e->st = Phi_gap(e->gp, a, e->c, e->A, &g, e->msg);
  return e->st ? 0.0 : g;
}

typedef struct { fw_gprofile *gp; double c; } vint;

static double volume_integrand(double x, void *p) {
  const vint *v = p;
  double F, Fp;
  fw_gprofile_eval(v->gp, x, &F, &Fp);
  return (x - v->c) * Fp;
}

int fw_gasym_solve(fw_gprofile *gp, double P, double Q, double cstar,
                   double *a_inf, double *W_removed_inf, char *msg) {
  double A = P - Q, c = cstar;
  int st = fw_asym_check_ratio(P, A, msg);
  if (st) return st;
  /* Phi' = f' - F - A/k < 0 just outside c*, and f grows: one sign change */
  ainf_eq e = {gp, c, A, FW_OK, msg};
  double lo = c * (1 + 1e-9), hi = 2 * c;
  for (int k = 0; k < 60 && ainf_residual(hi, &e) < 0 && !e.st; k++) hi *= 2;
  for (int k = 0; k < 60 && ainf_residual(lo, &e) > 0 && !e.st; k++)
    lo = c + 0.5 * (lo - c);
  if (e.st) return e.st;
  st = fw_root_bracketed(ainf_residual, &e, lo, hi, a_inf, "a_inf (5.7)", msg);
  if (e.st || st) return e.st ? e.st : st;
  double a = *a_inf, V1, V2;
  vint v = {gp, c};
  if ((st = fw_gprofile_integrate(gp, volume_integrand, &v, 0.0, c, a, NAN,
                                  0.0, &V1, "asymptotic volume", msg)) ||
      (st = H_of(gp, a, c, 1, &V2, msg)))
    return st;
  *W_removed_inf =
      V1 - V2 - A * (sqrt((a - c) * (a + c)) - c * acosh(a / c));
  return FW_OK;
}

int fw_gasym_pressure(fw_gprofile *gp, double x, double P, double Q,
                      double cstar, double *p, char *msg) {
  *p = 0.0;
  if (fabs(x) >= cstar) return FW_OK;
  int st = fw_general_pressure(gp, x, cstar, p, msg);
  *p += fw_asym_shear(x, P, Q, cstar);
  return st;
}

int fw_gasym_wear_removed(fw_gprofile *gp, double x, double P, double Q,
                          double cstar, double a_inf, double *w, char *msg) {
  double ax = fabs(x), g;
  *w = 0.0;
  if (ax <= cstar || ax >= a_inf) return FW_OK;
  int st = Phi_gap(gp, ax, cstar, P - Q, &g, msg);
  *w = -g;
  return st;
}
