/* The stick zone (section 3) and the bounded contact pressure for a general
 * profile, by quadrature (profile_general.c), dimensionless with R = 1.
 *
 * (3.7): with f' odd, sqrt((c-t)/(c+t)) f'(t) integrates to -t f'(t) /
 * sqrt(c^2 - t^2), so in the scalings (6.1) the half-width c of a bounded
 * contact carrying the load Q-bar solves
 *   load(c) = (2/pi) int_0^c t f'(t) / sqrt(c^2 - t^2) dt = Q-bar,
 * and with t = c sin(theta), load(c) = (2/pi) int_0^{pi/2} t f'(t) dtheta,
 * a smooth integrand. The flat punch (7.1) gives (7.2); the initial
 * half-width a(0) is the root for the load P-bar.
 *
 * (3.6): q*-bar(x) = pi-bar(x, c*) with
 *   pi-bar(x, a) = (1/pi^2) sqrt(a^2 - x^2) PV int_{-a}^{a} f'(t) /
 *                  ((t - x) sqrt(a^2 - t^2)) dt.
 * Since PV int_{-a}^{a} dt / ((t - x) sqrt(a^2 - t^2)) = 0 for |x| < a, the
 * principal value equals the regular integral of the divided difference
 * (f'(t) - f'(x)) / (t - x) (bounded for Lipschitz f'), and t = a sin(theta)
 * removes the endpoint square roots: no Cauchy weight (qawc) is needed.
 * The panels are cut at t = x, where the divided difference is 0/0 (never
 * evaluated by Gauss-Legendre; cquad drops the NaN of that one endpoint). */
#include <math.h>
#include "fw_profile.h"

typedef struct { fw_gprofile *gp; double a, x, fpx; } gint;

static double load_integrand(double th, void *p) {
  const gint *g = p;
  double t = g->a * sin(th), F, Fp;
  fw_gprofile_eval(g->gp, t, &F, &Fp);
  return t * Fp;
}

int fw_general_load(fw_gprofile *gp, double a, double *load, char *msg) {
  gint g = {gp, a, 0, 0};
  double r;
  int st = fw_gprofile_integrate(gp, load_integrand, &g, a, 0.0, 0.5 * M_PI,
                                 NAN, 0.0, &r, "half-width load (3.7)", msg);
  *load = 2.0 / M_PI * r;
  return st;
}

typedef struct { fw_gprofile *gp; double target; int st; char *msg; } hw_eq;

/* The residual for the root finder: finite always (GSL's Brent refuses a
 * non-finite value through the error handler); a failure is kept in st. */
static double hw_residual(double a, void *p) {
  hw_eq *e = p;
  double L = 0;
  if (!e->st) e->st = fw_general_load(e->gp, a, &L, e->msg);
  return e->st ? 0.0 : L - e->target;
}

/* load(a) grows from 0 at a = 0 (like f' near 0); the bracket starts at the
 * Hertz estimate sqrt(2 load) for f'' = 1 and is widened geometrically. */
int fw_general_halfwidth(fw_gprofile *gp, double load, double *a, char *msg) {
  if (!(load > 0) || !isfinite(load))
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "half-width equation: load %.6g must be finite and > 0",
                    load);
  hw_eq e = {gp, load, FW_OK, msg};
  double hi = sqrt(2.0 * load), lo = hi;
  for (int k = 0; hw_residual(hi, &e) < 0 && !e.st; k++) {
    if (k == 200)
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "half-width equation for the profile, load %.6g: no "
                      "bracket up to a = %.6g", load, hi);
    lo = hi;
    hi *= 2.0;
  }
  for (int k = 0; lo == hi || (hw_residual(lo, &e) > 0 && !e.st); k++) {
    if (k == 200)
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "half-width equation for the profile, load %.6g: no "
                      "bracket down to a = %.6g", load, lo);
    hi = lo;
    lo *= 0.5;
  }
  if (e.st) return e.st;
  int st = fw_root_bracketed(hw_residual, &e, lo, hi, a,
                             "half-width equation (3.7)", msg);
  return e.st ? e.st : st;
}

static double pressure_integrand(double th, void *p) {
  const gint *g = p;
  double t = g->a * sin(th), F, Fp;
  if (t == g->x) return NAN; /* 0/0: only as a cquad endpoint */
  fw_gprofile_eval(g->gp, t, &F, &Fp);
  return (Fp - g->fpx) / (t - g->x);
}

int fw_general_pressure(fw_gprofile *gp, double x, double a, double *p,
                        char *msg) {
  double ax = fabs(x), F, r;
  *p = 0.0;
  if (ax >= a) return FW_OK;
  gint g = {gp, a, ax, 0};
  fw_gprofile_eval(gp, ax, &F, &g.fpx);
  int st = fw_gprofile_integrate(gp, pressure_integrand, &g, a, -0.5 * M_PI,
                                 0.5 * M_PI, ax, 0.0, &r, "pressure (3.6)",
                                 msg);
  *p = sqrt((a - ax) * (a + ax)) * r / (M_PI * M_PI);
  return st;
}
