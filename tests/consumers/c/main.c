/* A program outside the source tree: the paper's case, a few cycles. */
#include <stdio.h>
#include <fretwear.h>

int main(void) {
  fw_params *p;
  fw_case *c;
  double a;
  if (fw_version_number() != FW_VERSION_NUMBER) return 1;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
  fw_params_set(p, FW_P_BAR, 0.631e-5);
  fw_params_set(p, FW_Q_BAR, 0.31e-5);
  fw_params_set(p, FW_KW_BAR, 0.0495);
  fw_params_set(p, FW_D_BAR, 0.002);
  fw_params_set(p, FW_GAMMA, 0);
  fw_params_set(p, FW_NODES, 40);
  if (fw_case_create(p, &c) != FW_OK) return 1;
  for (int k = 0; k < 10; k++)
    if (fw_step_cycle(c) != FW_OK) return 1;
  fw_get_half_width(c, &a);
  printf("consumer C: fretwear %s, a(10) = %.6g\n", fw_version_string(), a);
  fw_case_destroy(c);
  fw_params_destroy(p);
  return 0;
}
