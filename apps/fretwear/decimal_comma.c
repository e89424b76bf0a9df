/*
 * The hint for a number with a decimal comma (decimal_comma.h).
 */
#include "decimal_comma.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int decimal_comma_hint(const char *value, char *hint, size_t cap) {
  char fixed[64], *comma, *end;
  size_t len = strlen(value);
  hint[0] = '\0';
  if (len == 0 || len >= sizeof fixed)
    return 0;
  memcpy(fixed, value, len + 1);
  comma = strchr(fixed, ',');
  /* one comma, with a digit after it, nothing else but a number */
  if (comma == NULL || strchr(comma + 1, ',') != NULL ||
      !isdigit((unsigned char)comma[1]))
    return 0;
  *comma = '.';
  strtod(fixed, &end);
  if (end == fixed || *end != '\0')
    return 0;
  snprintf(hint, cap, " (write %s: the decimal separator is a point)", fixed);
  return 1;
}
