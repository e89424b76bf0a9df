/*
 * The proposed smoothing cutoff (smooth_advice.h).
 */
#include "smooth_advice.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The cutoff proposed when the slip zone allows it: the middle of the
 * spacing rule. */
#define SMOOTH_SPACING 25.0

/* x rounded down to 2 significant digits, so that its %.2g is <= x. */
static double floor2(double x) {
  double unit = pow(10.0, floor(log10(x)) - 1.0);
  return floor(x / unit) * unit;
}

/* x to 2 significant digits, as %g writes it without an exponent up to
 * 1e6 (120, not %.2g's 1.2e+02). */
static double round2(double x) {
  char text[32];
  snprintf(text, sizeof text, "%.2g", x);
  return strtod(text, NULL);
}

int smooth_impossible(double spacing, double slip, const char *unit,
                      char *text, size_t cap) {
  double lo = SMOOTH_SPACING_MIN * spacing, hi = SMOOTH_SLIP * slip;
  if (!(hi < lo))
    return 0;
  snprintf(text, cap, "no cutoff is both at least %g times the spacing of "
           "the points (%.3g%s), to filter their noise, and at most %g times "
           "the slip zone's width a(0) - c* (%.3g%s), not to change the "
           "contact: give a finer trace (points at most %g%s apart), or "
           "smooth the trace in the profilometer's software and give it "
           "without smooth", SMOOTH_SPACING_MIN, lo, unit, SMOOTH_SLIP, hi,
           unit, floor2(hi / SMOOTH_SPACING_MIN), unit);
  return 1;
}

void smooth_advice(double spacing, double slip, const char *unit,
                   char *text, size_t cap) {
  double lo = SMOOTH_SPACING_MIN * spacing, hi = SMOOTH_SLIP * slip;
  double cutoff = SMOOTH_SPACING * spacing;
  if (smooth_impossible(spacing, slip, unit, text, cap))
    return;
  if (isnan(slip)) {
    snprintf(text, cap, "filter the trace with smooth = CUTOFF in "
             "[profile], the cutoff wavelength in the unit of x, %g to %g "
             "times the spacing of the points (here %.3g%s: smooth = %g) "
             "and at most %g times the slip zone's width a(0) - c* (a wider "
             "cutoff is warned of once a(0) is known)",
             SMOOTH_SPACING_MIN, SMOOTH_SPACING_MAX, spacing, unit,
             round2(cutoff), SMOOTH_SLIP);
    return;
  }
  if (cutoff > hi)
    cutoff = hi;
  cutoff = floor2(cutoff);
  if (cutoff < lo)
    cutoff = lo;
  snprintf(text, cap, "filter the trace with smooth = %g in [profile] "
           "(the cutoff wavelength in the unit of x: at least %g times the "
           "spacing of the points, %.3g%s, to filter their noise, and at "
           "most %g times the slip zone's width a(0) - c*, %.3g%s, not to "
           "change the contact)", cutoff, SMOOTH_SPACING_MIN, lo, unit,
           SMOOTH_SLIP, hi, unit);
}
