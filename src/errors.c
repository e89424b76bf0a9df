/* The status list (one X-macro table in fretwear.h) and message formatting. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include "fw_base.h"

const char *fw_strerror(int status) {
#define FW_STATUS_CASE(name, value, text) \
  case value:                             \
    return text;
  switch (status) { FW_STATUS_LIST(FW_STATUS_CASE) default: break; }
#undef FW_STATUS_CASE
  return "unknown status";
}

int fw_error(char *buf, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, FW_MSG_LEN, fmt, ap);
  va_end(ap);
  return status;
}

const char *fw_shortest(double v, char buf[32]) {
  int digits = 1;
  for (; digits < 17; digits++) {
    snprintf(buf, 32, "%.*g", digits, v);
    if (strtod(buf, NULL) == v)
      break;
  }
  /* whole numbers below 1e17 without an exponent: -500000, not -5e+05 */
  double a = fabs(v);
  if (a >= 1 && a < 1e17) {
    int whole = (int)floor(log10(a)) + 1;
    if (whole > digits)
      digits = whole;
  }
  snprintf(buf, 32, "%.*g", digits, v);
  return buf;
}
