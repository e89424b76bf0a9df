/* libFuzzer target: the CLI's INI case-file reader. Invariants: a refused
 * file has a message; an accepted one gives a case that is created or
 * refused with a message, and a created case runs one cycle without NaN and
 * with non-negative pressure. Meshes are capped at 80 elements for speed. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "case_file.h"
#include "fuzz_check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  FILE *fp = fmemopen((void *)data, size, "r");
  if (!fp) return 0;
  case_file cf;
  char err[CLI_ERR_LEN] = "";
  int rc = case_file_read_stream(fp, "fuzz.ini", &cf, err, sizeof err);
  fclose(fp);
  if (rc != 0) {
    if (err[0] == '\0') abort(); /* refused without a reason */
    return 0;
  }
  fuzz_check_params(cf.prm);
  case_file_free(&cf);
  return 0;
}
