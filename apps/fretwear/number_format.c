/*
 * Numbers at full precision, as short as reads back (number_format.h).
 */
#include "number_format.h"

#include <stdio.h>
#include <stdlib.h>

void number_format(char *buf, size_t cap, double v) {
  snprintf(buf, cap, "%.15g", v);
  if (strtod(buf, NULL) != v)
    snprintf(buf, cap, "%.17g", v);
}
