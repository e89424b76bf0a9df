/* The asymptotic state N -> infinity (section 5) for the flat punch with
 * rounded edges, in closed form. With A = P-bar - Q-bar (= 2 Q* / (pi mu R E*)):
 *   p_inf = pi-bar(x, c*) + A / (pi sqrt(c*^2 - x^2)), |x| < c*   (5.1), C2
 *   q_inf = A / (pi sqrt(c*^2 - x^2)),                |x| < c*   (5.4)
 *   sigma_inf = -p_inf (|x| < c*),
 *             = -(2 mu/pi) A sign(x) / sqrt(x^2 - c*^2) (|x| > c*) (5.6)
 * The wear (5.7) needs int_{-c*}^{c*} p_inf(t) ln|...| dt; its derivative in
 * x > c* is the outer Hilbert transform F(x) + A/sqrt(x^2 - c*^2) of the
 * punch pressure of half-width c* (profile.c). So with
 *   Phi(x) = f(x) - H(x) - A acosh(x/c*),  Phi' = f' - F - A/sqrt(x^2-c*^2),
 *   (1 - gamma) w_inf(x) = Phi(a_inf) - Phi(x),  c* <= |x| <= a_inf,
 * a_inf is the root of Phi(a) = Phi(c*) (w_inf(c*) = 0) and, integrating by
 * parts, the removed volume (one side) is
 *   (1 - gamma) W_inf = int_{c*}^{a_inf} x Phi'(x) dx
 *                     = [x^3/3 - d x^2/2 - M(x) - A sqrt(x^2 - c*^2)].
 * Phi' < 0 just outside c* and increases, so the root is unique. Nothing of
 * the third body (gamma, kappa, k_t) enters, as section 5 states. */
#include <float.h>
#include <math.h>
#include "fw_profile.h"

#define ASYM_MIN_RATIO 1e-4 /* Q* / (mu P): W_inf still good to 1e-4 there */
/* A = P - Q-bar carries the rounding of that difference, 2 eps P: the bound
 * itself, given as Q-bar = (1 - 1e-4) P-bar, is accepted */
#define ASYM_RATIO_SLACK (4 * DBL_EPSILON / ASYM_MIN_RATIO)

int fw_asym_check_ratio(double P, double A, char *msg) {
  /* Phi and the volume are differences of O(c^2), O(c^3) terms taken at
   * a_inf and c*: below this Q* / (mu P) = A / P they lose all digits */
  if (!(A >= ASYM_MIN_RATIO * P * (1 - ASYM_RATIO_SLACK)))
    return fw_error(msg, FW_ERR_DOMAIN,
                    "Q*/(mu P) = %.3g is below %.0e: the asymptotic state "
                    "loses its accuracy there (Q* = 0, no slip, is exact: "
                    "Q_bar = P_bar or Q_star = 0)",
                    A / P, ASYM_MIN_RATIO);
  return FW_OK;
}

typedef struct { double A, d, c; } asym;

static double Phi(double x, const asym *s) {
  return fw_profile_f(x, s->d) - fw_punch_outer_H(x, s->c, s->d) -
         s->A * acosh(x / s->c);
}

static double Phi_gap(double x, void *p) {
  const asym *s = p;
  return Phi(x, s) - Phi(s->c, s);
}

static double volume_primitive(double x, const asym *s) {
  return x * x * x / 3.0 - 0.5 * s->d * x * x -
         fw_punch_outer_M(x, s->c, s->d) - s->A * sqrt((x - s->c) * (x + s->c));
}

int fw_asym_solve(double P, double Q, double d, double cstar, double *a_inf,
                  double *W_removed_inf, char *msg) {
  asym s = {P - Q, d, cstar};
  int st = fw_asym_check_ratio(P, s.A, msg);
  if (st) return st;
  double lo = cstar * (1 + 1e-9), hi = 2 * cstar;
  for (int k = 0; k < 60 && Phi_gap(hi, &s) < 0; k++) hi *= 2;
  for (int k = 0; k < 60 && Phi_gap(lo, &s) > 0; k++)
    lo = cstar + 0.5 * (lo - cstar);
  st = fw_root_bracketed(Phi_gap, &s, lo, hi, a_inf, "a_inf", msg);
  if (st) return st;
  *W_removed_inf = volume_primitive(*a_inf, &s) - volume_primitive(cstar, &s);
  return FW_OK;
}

double fw_asym_shear(double x, double P, double Q, double cstar) {
  double ax = fabs(x);
  if (ax >= cstar) return 0.0;
  return (P - Q) / (M_PI * sqrt((cstar - ax) * (cstar + ax)));
}

double fw_asym_pressure(double x, double P, double Q, double d, double cstar) {
  if (fabs(x) >= cstar) return 0.0;
  return fw_punch_pressure(x, cstar, d) + fw_asym_shear(x, P, Q, cstar);
}

double fw_asym_sigma(double x, double P, double Q, double d, double cstar,
                     double mu) {
  double ax = fabs(x);
  if (ax < cstar) return -fw_asym_pressure(x, P, Q, d, cstar);
  if (P == Q) return 0.0; /* Q* = 0: no shear, nothing outside the contact */
  double sg = x > 0 ? 1.0 : -1.0;
  return -(2.0 * mu / M_PI) * (P - Q) * sg / sqrt((ax - cstar) * (ax + cstar));
}

double fw_asym_wear_removed(double x, double P, double Q, double d,
                            double cstar, double a_inf) {
  double ax = fabs(x);
  if (ax <= cstar || ax >= a_inf) return 0.0;
  asym s = {P - Q, d, cstar};
  return Phi(a_inf, &s) - Phi(ax, &s);
}
