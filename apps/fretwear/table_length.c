/*
 * A length of a profile table in its unit and in m (table_length.h).
 */
#include "table_length.h"

#include <stdio.h>

const char *table_unit_name(double scale) {
  return scale == 1e-3 ? "mm" : scale == 1e-6 ? "um" : "m";
}

void table_length(int si, double v, double scale, int digits, char *buf,
                  size_t cap) {
  if (!si)
    snprintf(buf, cap, "%.*g R", digits, v);
  else if (scale != 1.0) /* in the file's unit, then in m */
    snprintf(buf, cap, "%.*g %s = %.*g m", digits, v / scale,
             table_unit_name(scale), digits, v);
  else
    snprintf(buf, cap, "%.*g m", digits, v);
}
