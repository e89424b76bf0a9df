/* libFuzzer target: the parameter setters. The input is read as a unit
 * system and a sequence of (key, value) pairs; with bit 1 of the first byte
 * the pairs' values are also a profile table (x, f alternating); every set
 * either succeeds or leaves a message, and the invariants of
 * fuzz_check_params hold. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "fuzz_check.h"

static const fw_param KEYS[] = {
    FW_P_BAR, FW_Q_BAR, FW_KW_BAR, FW_D_BAR, FW_KAPPA_BAR, FW_KT_BAR,
    FW_GAMMA, FW_MU, FW_E, FW_NU, FW_R, FW_D, FW_P, FW_Q_STAR, FW_KW,
    FW_KAPPA, FW_KT, FW_NODES, FW_SCHEME};
#define NK (sizeof KEYS / sizeof KEYS[0])

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1) return 0;
  fw_params *prm;
  if (fw_params_create(data[0] & 1 ? FW_UNITS_SI : FW_UNITS_DIMENSIONLESS, &prm))
    abort();
  double xf[2 * 64];
  size_t nv = 0;
  for (size_t i = 1; i + 9 <= size; i += 9) {
    double v;
    memcpy(&v, data + i + 1, sizeof v);
    int st = fw_params_set(prm, KEYS[data[i] % NK], v);
    if (st != FW_OK && fw_params_errmsg(prm)[0] == '\0') abort();
    if (nv < 2 * 64) xf[nv++] = v;
  }
  if (data[0] & 2) {
    double x[64], f[64];
    size_t n = nv / 2;
    for (size_t k = 0; k < n; k++) {
      x[k] = xf[2 * k];
      f[k] = xf[2 * k + 1];
    }
    int st = fw_params_set_profile_table(prm, n, x, f);
    if (st != FW_OK && fw_params_errmsg(prm)[0] == '\0') abort();
  }
  fuzz_check_params(prm);
  fw_params_destroy(prm);
  return 0;
}
