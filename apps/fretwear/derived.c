/*
 * The derived dimensionless set (derived.h), from the scalings (6.1) with
 * the corrected slip and k_t scalings: E* = E/(2(1 - nu^2)),
 * P_bar = 2P/(pi R E*), Q_bar = 2(mu P - Q*)/(pi mu R E*),
 * Kw_bar = pi mu E* Kw/2, d_bar = d/R, kappa_bar = pi E* / (2 kappa),
 * kt_bar = pi E* / (2 kt); a tabulated profile's length unit R is 1 m.
 */
#include "derived.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The input named name, or NAN. */
static double input(const case_file *cf, const char *name) {
  size_t i;
  for (i = 0; i < cf->n_inputs; i++)
    if (strcmp(cf->inputs[i].name, name) == 0)
      return cf->inputs[i].value;
  return NAN;
}

static void put(derived_set *d, const char *name, double value) {
  if (d->n < DERIVED_MAX && !isnan(value)) {
    d->name[d->n] = name;
    d->value[d->n++] = value;
  }
}

void derived_compute(const case_file *cf, derived_set *out) {
  memset(out, 0, sizeof *out);
  if (cf->units == FW_UNITS_SI) {
    double E = input(cf, "E"), nu = input(cf, "nu"), P = input(cf, "P");
    double Qs = input(cf, "Q_star"), mu = input(cf, "mu");
    double R = cf->profile_table ? 1.0 : input(cf, "R");
    double Es = E / (2.0 * (1.0 - nu * nu)), gamma = input(cf, "gamma");
    put(out, "E_star", Es);
    put(out, "P_bar", 2.0 * P / (M_PI * R * Es));
    put(out, "Q_bar", 2.0 * (mu * P - Qs) / (M_PI * mu * R * Es));
    put(out, "Kw_bar", M_PI * mu * Es * input(cf, "Kw") / 2.0);
    if (!cf->profile_table)
      put(out, "d_bar", input(cf, "d") / R);
    if (gamma > 0) {
      put(out, "kappa_bar", M_PI * Es / (2.0 * input(cf, "kappa")));
      put(out, "kt_bar", M_PI * Es / (2.0 * input(cf, "kt")));
    }
    put(out, "Q_star_over_mu_P", Qs / (mu * P));
  } else {
    static const char *const keys[] = {"P_bar", "Q_bar", "Kw_bar", "d_bar",
                                       "kappa_bar", "kt_bar"};
    size_t i;
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++)
      put(out, keys[i], input(cf, keys[i]));
    put(out, "Q_star_over_mu_P",
        1.0 - input(cf, "Q_bar") / input(cf, "P_bar"));
  }
}
