/* Steffen's monotone cubic interpolation (M. Steffen, "A simple method for
 * monotonic interpolation in one dimension", Astron. Astrophys. 239, 443,
 * 1990), as GSL's gsl_interp_steffen computes it, on caller-owned arrays:
 * GSL's version allocates its own state and reports a failed allocation
 * through its error handler, which aborts by default, so the library does
 * its own (tests/unit/test_profile_table.c compares the two to rounding).
 * The slope at an interior knot is (sign s_{i-1} + sign s_i) min(|s_{i-1}|,
 * |s_i|, |p_i| / 2), p_i the slope of the parabola through three knots
 * (eq. 11-13 of the paper), at the ends the secant ("the simplest
 * possibility", section 2.2); between knots the Hermite cubic (eq. 2-5). */
#include <math.h>
#include "fw_profile.h"

static double sign(double s) { return s < 0 ? -1.0 : 1.0; }

void fw_cubic_slopes(size_t n, const double *x, const double *y, double *yp) {
  yp[0] = (y[1] - y[0]) / (x[1] - x[0]);
  for (size_t i = 1; i + 1 < n; i++) {
    double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    double s0 = (y[i] - y[i - 1]) / h0, s1 = (y[i + 1] - y[i]) / h1;
    double p = (s0 * h1 + s1 * h0) / (h0 + h1);
    yp[i] = (sign(s0) + sign(s1)) *
            fmin(fabs(s0), fmin(fabs(s1), 0.5 * fabs(p)));
  }
  yp[n - 1] = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
}

void fw_cubic_eval(size_t n, const double *x, const double *y,
                   const double *yp, double xq, double *f, double *fp) {
  size_t lo = 0, hi = n - 1; /* x[lo] <= xq < x[lo + 1], as GSL searches */
  while (hi > lo + 1) {
    size_t mid = (lo + hi) / 2;
    if (x[mid] > xq) hi = mid; else lo = mid;
  }
  double h = x[lo + 1] - x[lo], s = (y[lo + 1] - y[lo]) / h;
  double a = (yp[lo] + yp[lo + 1] - 2 * s) / (h * h);
  double b = (3 * s - 2 * yp[lo] - yp[lo + 1]) / h;
  double c = yp[lo], t = xq - x[lo];
  *f = y[lo] + t * (c + t * (b + t * a));
  *fp = c + t * (2 * b + t * 3 * a);
}
