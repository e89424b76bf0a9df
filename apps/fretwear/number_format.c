/*
 * Numbers at full precision, as short as reads back, and cycle counts
 * (number_format.h).
 */
#include "number_format.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void number_format(char *buf, size_t cap, double v) {
  if (v == 0)
    v = 0.0; /* -0 (a q of sign -1 times 0) written as 0 */
  snprintf(buf, cap, "%.15g", v);
  if (strtod(buf, NULL) != v)
    snprintf(buf, cap, "%.17g", v);
}

void number_format_cycles(char *buf, size_t cap, double N) {
  double m = N;
  int k = 0;
  char *e;
  if (!isfinite(N)) {
    snprintf(buf, cap, "%s", isnan(N) ? "?" : "inf");
    return;
  }
  while (m >= 10.0 && fmod(m, 10.0) == 0.0) {
    m /= 10.0;
    k++;
  }
  if (m == floor(m) && m < 1e3 && k >= 3) {
    snprintf(buf, cap, "%.0fe%d", m, k);
    return;
  }
  if (N == floor(N) && fabs(N) < 1e15) {
    snprintf(buf, cap, "%.0f", N);
    return;
  }
  snprintf(buf, cap, "%.3g", N);
  e = strchr(buf, 'e');
  if (e != NULL) { /* "e+05" -> "e5" */
    char *d = e + 1, *from = e + 1;
    if (*from == '+')
      from++;
    else if (*from == '-')
      *d++ = *from++;
    while (*from == '0' && from[1] != '\0')
      from++;
    memmove(d, from, strlen(from) + 1);
  }
}
