/* Extreme but accepted parameter values, with GSL's default error handler in
 * place (it aborts the process): every fw_case_create either succeeds and
 * the case steps and reports finite results, or refuses with a status and a
 * message. Nothing may abort, hang or hand out NaN. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "fretwear.h"

typedef struct {
  const char *what;
  double P, Q, d, Kw, gamma, nodes;
} extreme;

static const extreme CASES[] = {
    {"paper case", 0.631e-5, 0.31e-5, 0.002, 0.0495, 0.5, 60},
    {"Q* -> mu P (Q_bar tiny)", 0.631e-5, 1e-12, 0.002, 0.0495, 0, 60},
    {"Q_bar at its lower bound", 0.631e-5, 4.9406564584124654e-324, 0.002, 0.0495, 0, 60},
    {"Q* = 0 (Q_bar = P_bar)", 0.631e-5, 0.631e-5, 0.002, 0.0495, 0, 60},
    {"Q*/(mu P) = 1e-3", 0.631e-5, 0.631e-5 * (1 - 1e-3), 0.002, 0.0495, 0, 60},
    {"Hertz d = 0", 0.631e-5, 0.31e-5, 0, 0.0495, 0, 60},
    {"nearly flat punch d = 1", 0.631e-5, 0.31e-5, 1.0, 0.0495, 0, 60},
    {"d at its upper bound", 0.631e-5, 0.31e-5, 1e6, 0.0495, 0, 60},
    {"P_bar at its upper bound", 1.0, 0.5, 0.002, 0.0495, 0, 60},
    {"P_bar tiny", 1e-300, 0.5e-300, 0.002, 0.0495, 0, 60},
    {"no wear", 0.631e-5, 0.31e-5, 0.002, 0, 0, 60},
    {"Kw_bar at its upper bound", 0.631e-5, 0.31e-5, 0.002, 1e6, 0, 60},
    {"gamma just below 1", 0.631e-5, 0.31e-5, 0.002, 0.0495, 0.99999999999999989, 60},
    {"smallest mesh", 0.631e-5, 0.31e-5, 0.002, 0.0495, 0, 16},
    {"a large mesh", 0.631e-5, 0.31e-5, 0.002, 0.0495, 0, 2000},
};

int main(void) {
  int bad = 0;
  double x[5] = {-0.01, -0.004, 0, 0.004, 0.01}, v[5];
  for (size_t k = 0; k < sizeof CASES / sizeof CASES[0]; k++) {
    const extreme *e = &CASES[k];
    fw_params *p;
    fw_case *c = NULL;
    fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
    fw_params_set(p, FW_P_BAR, e->P);
    fw_params_set(p, FW_Q_BAR, e->Q);
    fw_params_set(p, FW_D_BAR, e->d);
    fw_params_set(p, FW_KW_BAR, e->Kw);
    fw_params_set(p, FW_GAMMA, e->gamma);
    fw_params_set(p, FW_KAPPA_BAR, 1.1);
    fw_params_set(p, FW_KT_BAR, 0.57);
    fw_params_set(p, FW_MU, 0.5);
    fw_params_set(p, FW_NODES, e->nodes);
    fw_params_set(p, FW_SCHEME, FW_SCHEME_BDF2);
    int st = fw_case_create(p, &c);
    if (st) {
      int ok = c == NULL && strlen(fw_params_errmsg(p)) > 0;
      printf("%-28s refused (%s): %s%s\n", e->what, fw_strerror(st),
             fw_params_errmsg(p), ok ? "" : "  <-- no message");
      bad |= !ok;
    } else {
      int steps = 0;
      for (double dN = 1; steps < 20; steps++, dN *= 2)
        if ((st = fw_step_block(c, dN))) break;
      double a = NAN, W = NAN;
      fw_get_half_width(c, &a);
      fw_get_wear_volume(c, &W);
      int finite = isfinite(a) && isfinite(W);
      for (int f = FW_FIELD_PRESSURE; f <= FW_FIELD_SIGMA_XX; f++) {
        int gs = fw_get_field(c, (fw_field)f, 5, x, v);
        for (int i = 0; i < 5; i++) finite &= gs == FW_OK && isfinite(v[i]);
      }
      printf("%-28s created; %d blocks%s%s; a = %.6g, W = %.6g%s\n", e->what,
             steps, st ? ", then " : "", st ? fw_case_errmsg(c) : "", a, W,
             finite ? "" : "  <-- non-finite result");
      bad |= !finite || (st && strlen(fw_case_errmsg(c)) == 0);
    }
    fw_case_destroy(c);
    fw_params_destroy(p);
  }
  puts(bad ? "FAILED" : "every extreme case ran or was refused with a message");
  return bad;
}
