/* The flat punch with rounded edges (7.1), dimensionless with R = 1, and the
 * closed forms of its contact: f, the half-width equation, the pressure
 * pi-bar(x, a) (section 7, log denominators corrected: README correction 1) and
 * two antiderivatives of the outer Hilbert transform of that pressure, which
 * give the asymptotic wear (5.7) and its volume in closed form.
 * d = 0 is the Hertz cylinder. All functions are homogeneous: scaling x, a, d
 * by L scales f by L^2 and the pressure by L. */
#include <math.h>
#include "fw_profile.h"

double fw_profile_f(double x, double d) {
  double u = fabs(x) - d;
  return u > 0 ? 0.5 * u * u : 0.0;
}

/* a^2 acos(d/a) - d sqrt(a^2 - d^2) = (a^2/2)(u - sin u), u = 2 acos(d/a),
 * with u - sin u by its series for small u: the printed form cancels as
 * a -> d (Q* -> mu P), losing all digits at a/d - 1 ~ 1e-8. */
double fw_halfwidth_lhs(double a, double d) {
  if (a <= d) return 0.0;
  double u = 2.0 * atan2(sqrt((a - d) * (a + d)), d), u_sin;
  if (u < 0.5) { /* u^3/3! - u^5/5! + ...: terms fall by u^2/90 at least */
    double term = u * u * u / 6.0, u2 = u * u;
    u_sin = 0;
    for (int k = 4; fabs(term) > 1e-18 * u_sin || k == 4; k += 2) {
      u_sin += term;
      term *= -u2 / (k * (k + 1));
    }
  } else {
    u_sin = u - sin(u);
  }
  return 0.5 * a * a * u_sin;
}

typedef struct { double d, target; } halfwidth_eq;

static double halfwidth_residual(double a, void *p) {
  const halfwidth_eq *e = p;
  return fw_halfwidth_lhs(a, e->d) - e->target;
}

/* The left side grows like (2 sqrt(2 d)/3) (a - d)^(3/2) near a = d and like
 * pi a^2/2 for large a: the upper bracket d + sqrt(2 load) + the near-d
 * estimate, doubled until it holds, brackets the root even when it is at
 * d + tiny (Q* -> mu P). */
int fw_halfwidth_solve(double load, double d, double *a, char *msg) {
  if (!(load > 0) || !isfinite(load))
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "half-width equation: load %.6g must be finite and > 0",
                    load);
  halfwidth_eq e = {d, M_PI * load};
  double near_d = d > 0 ? cbrt(pow(1.5 * M_PI * load, 2) / (8.0 * d)) : 0;
  double lo = d, hi = d + sqrt(2.0 * load) + near_d;
  for (int k = 0; halfwidth_residual(hi, &e) < 0; k++) {
    if (k == 60 || !(hi > d))
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "half-width equation for load %.6g, d = %.6g: no "
                      "bracket", load, d);
    hi = d + 2.0 * (hi - d);
  }
  int st = fw_root_bracketed(halfwidth_residual, &e, lo, hi, a,
                             "half-width equation", msg);
  if (!st && !(*a > d))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                    "half-width equation for load %.6g, d = %.6g: root at d",
                    load, d);
  return st;
}

/* pi-bar(x, a) = (1/pi^2)[2 sqrt(a^2-x^2) acos(d/a)
 *   + (x+d) ln|(y1+y)/(1+y1 y)| - (x-d) ln|(y1-y)/(1-y1 y)|],
 * y = tan(asin(x/a)/2), y1 = tan(asin(d/a)/2). The log terms are 0 x ln 0
 * at x = -d and x = d; they are taken as their limit 0 there. */
static double xlog(double coef, double num, double den) {
  if (coef == 0.0 || num == 0.0) return 0.0;
  return coef * log(fabs(num / den));
}

double fw_punch_pressure(double x, double a, double d) {
  if (fabs(x) >= a) return 0.0;
  double y = tan(0.5 * asin(x / a));
  double y1 = tan(0.5 * asin(d / a));
  double r = 2.0 * sqrt((a - x) * (a + x)) * acos(d / a);
  if (d > 0) {
    r += xlog(x + d, y1 + y, 1.0 + y1 * y);
    r -= xlog(x - d, y1 - y, 1.0 - y1 * y);
  }
  return r / (M_PI * M_PI);
}

/* The outer Hilbert transform F(x) = int_{-a}^{a} pi-bar(t,a)/(x-t) dt, for
 * x >= a, follows from the Plemelj solution
 * F(z) = (X(z)/pi) int f'(t)/(sqrt(a^2-t^2)(z-t)) dt, X = sqrt(z^2-a^2):
 * with k = sqrt(x^2-a^2), b = sqrt(a^2-d^2), al = acos(d/a),
 * psi = atan(k d/(x b)), beta = atan(b/k),
 *   F(x) = (2/pi)[-al k + x (pi/2 - psi) - d beta]      (Hertz: x - k),
 * F(a) = f'(a), F ~ (load)/x at infinity. The library needs only its
 * antiderivatives H and M (the tests check H' = F, M' = x F). */
typedef struct { double k, b, al, psi, beta, acoshx; } outer_terms;

static outer_terms outer(double x, double a, double d) {
  outer_terms o;
  o.k = sqrt((x - a) * (x + a));
  o.b = sqrt((a - d) * (a + d));
  o.al = acos(d / a);
  o.psi = atan2(o.k * d, x * o.b);
  o.beta = atan2(o.b, o.k);
  o.acoshx = acosh(x / a);
  return o;
}

/* H(x) = (2/pi)[-al (x k - a^2 acosh(x/a))/2 + pi x^2/4
 *              - (x^2 + d^2) psi/2 - d b acosh(x/a)/2 - d x beta]. */
double fw_punch_outer_H(double x, double a, double d) {
  outer_terms o = outer(x, a, d);
  return (2.0 / M_PI) *
         (-0.5 * o.al * (x * o.k - a * a * o.acoshx) + 0.25 * M_PI * x * x -
          0.5 * (x * x + d * d) * o.psi - 0.5 * d * o.b * o.acoshx -
          d * x * o.beta);
}

/* M(x) = (2/pi)[-al k^3/3 + pi x^3/6 - x^3 psi/3 - d b k/6
 *              - d^3 atan(k/b)/6 - d x^2 beta/2]. */
double fw_punch_outer_M(double x, double a, double d) {
  outer_terms o = outer(x, a, d);
  return (2.0 / M_PI) *
         (-o.al * o.k * o.k * o.k / 3.0 + M_PI * x * x * x / 6.0 -
          x * x * x * o.psi / 3.0 - d * o.b * o.k / 6.0 -
          d * d * d * atan2(o.k, o.b) / 6.0 - 0.5 * d * x * x * o.beta);
}
