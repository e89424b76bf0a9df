/* The invariants both fuzz targets check on a parameter set. */
#ifndef FUZZ_CHECK_H
#define FUZZ_CHECK_H
#include <math.h>
#include <stdlib.h>
#include "fretwear.h"

#define FUZZ_MAX_NODES 80

/* Create a case (mesh capped for speed): a refusal has a message; a case
 * runs one cycle (a refused cycle has a message) and its pressure is finite
 * and >= 0, its a(N) finite. */
static inline void fuzz_check_params(fw_params *prm) {
  double nodes;
  if (fw_params_get(prm, FW_NODES, &nodes) != FW_OK || nodes > FUZZ_MAX_NODES)
    fw_params_set(prm, FW_NODES, FUZZ_MAX_NODES);
  fw_case *c = NULL;
  if (fw_case_create(prm, &c) != FW_OK) {
    if (c != NULL || fw_params_errmsg(prm)[0] == '\0') abort();
    return;
  }
  if (fw_step_cycle(c) != FW_OK && fw_case_errmsg(c)[0] == '\0') abort();
  size_t n = 0;
  fw_get_nodes(c, 0, NULL, &n);
  double *x = malloc(2 * n * sizeof *x), a = NAN;
  if (!x) abort();
  fw_get_nodes(c, n, x, &n);
  if (fw_get_pressure(c, n, x, x + n) != FW_OK) abort();
  for (size_t i = 0; i < n; i++)
    if (!(x[n + i] >= 0) || !isfinite(x[n + i])) abort();
  if (fw_get_half_width(c, &a) != FW_OK || !isfinite(a)) abort();
  free(x);
  fw_case_destroy(c);
}
#endif
