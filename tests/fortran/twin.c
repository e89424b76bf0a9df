/* The C twin of twin.f90: the same case and steps, the same output format. */
#include <stdio.h>
#include "fretwear.h"

/* Fortran's es24.16e3: " 1.2345678901234567E+003" (width 24). */
static void es(double v) {
  char buf[40];
  snprintf(buf, sizeof buf, "%.16E", v);
  /* C prints E+03; Fortran e3 prints E+003 */
  char *e = buf;
  while (*e && *e != 'E') e++;
  int expo = 0;
  sscanf(e + 1, "%d", &expo);
  *e = '\0';
  printf("%*s%sE%c%03d", v < 0 ? 0 : 1, "", buf, expo < 0 ? '-' : '+',
         expo < 0 ? -expo : expo);
}

int main(void) {
  fw_params *prm;
  fw_case *c;
  double x[5] = {0.0, 1.0e-3, 2.5e-3, 4.0e-3, 4.9e-3}, p[5], v;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &prm);
  fw_params_set(prm, FW_P_BAR, 0.631e-5);
  fw_params_set(prm, FW_Q_BAR, 0.31e-5);
  fw_params_set(prm, FW_KW_BAR, 0.0495);
  fw_params_set(prm, FW_D_BAR, 0.002);
  fw_params_set(prm, FW_GAMMA, 0.5);
  fw_params_set(prm, FW_KAPPA_BAR, 1.1);
  fw_params_set(prm, FW_KT_BAR, 0.57);
  fw_params_set(prm, FW_NODES, 60);
  fw_params_set(prm, FW_SCHEME, FW_SCHEME_BDF2);
  if (fw_case_create(prm, &c)) return 1;
  for (int k = 1; k <= 40; k++) {
    if (fw_step_block(c, 10.0 * k)) return 1;
    if (k % 10 == 0) {
      fw_get_pressure(c, 5, x, p);
      const fw_scalar keys[3] = {FW_SCALAR_N, FW_SCALAR_A, FW_SCALAR_W};
      for (int i = 0; i < 3; i++) {
        fw_get_scalar(c, keys[i], &v);
        es(v);
      }
      printf("\n");
      for (int i = 0; i < 5; i++) es(p[i]);
      printf("\n");
    }
  }
  /* then adaptive blocks, with the error estimates and the mesh part */
  if (fw_advance(c, 2e4) || fw_estimate_mesh_error(c)) return 1;
  const fw_scalar ekeys[2] = {FW_SCALAR_A, FW_SCALAR_W};
  for (int i = 0; i < 2; i++)
    for (int k = FW_ERROR_TIME; k <= FW_ERROR_TOTAL; k++) {
      if (fw_get_scalar_error(c, ekeys[i], (fw_error_kind)k, &v)) return 1;
      es(v);
    }
  printf("\n");
  if (fw_get_field_error(c, FW_FIELD_PRESSURE, FW_ERROR_TOTAL, 5, x, p))
    return 1;
  for (int i = 0; i < 5; i++) es(p[i]);
  printf("\n");
  fw_case_destroy(c);
  fw_params_destroy(prm);
  return 0;
}
