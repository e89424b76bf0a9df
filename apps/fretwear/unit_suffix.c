/*
 * A value written with its unit (unit_suffix.h).
 */
#include "unit_suffix.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The units a value may come with, by the SI unit of its key, and their
 * factors to it (an Archard coefficient k to Kw = 2 k). */
static const struct {
  const char *si, *unit;
  double factor;
} units[] = {
    {"m", "m", 1},          {"m", "cm", 1e-2},       {"m", "mm", 1e-3},
    {"m", "um", 1e-6},      {"m", "\xc2\xb5m", 1e-6}, {"Pa", "Pa", 1},
    {"Pa", "kPa", 1e3},     {"Pa", "MPa", 1e6},      {"Pa", "GPa", 1e9},
    {"Pa", "N/mm^2", 1e6},  {"Pa", "N/m^2", 1},      {"N/m", "N/m", 1},
    {"N/m", "N/mm", 1e3},   {"N/m", "kN/m", 1e3},    {"1/Pa", "1/Pa", 1},
    {"1/Pa", "mm^3/(N m)", 2e-9}, {"1/Pa", "mm^3/Nm", 2e-9},
    {"1/Pa", "mm3/Nm", 2e-9},     {"1/Pa", "m^3/(N m)", 2},
    {"1/Pa", "m^3/Nm", 2},
};

int unit_suffix_fix(const char *name, const char *value, const char *si_unit,
                    char *fix, size_t cap) {
  char *end;
  double v = strtod(value, &end);
  if (end == value)
    return 0;
  while (*end == ' ' || *end == '\t')
    end++;
  size_t len = strlen(end);
  while (len > 0 && (end[len - 1] == ' ' || end[len - 1] == '\t'))
    len--;
  for (size_t i = 0; i < sizeof units / sizeof *units; i++) {
    if (strcmp(units[i].si, si_unit) != 0 ||
        strlen(units[i].unit) != len || strncmp(units[i].unit, end, len) != 0)
      continue;
    if (units[i].factor == 1)
      return 0; /* the unit itself: only to be left out */
    int archard = strcmp(si_unit, "1/Pa") == 0; /* 1/Pa itself: 0 above */
    snprintf(fix, cap, "%s%.*s is %s = %.6g%s", archard ? "a measured k = " : "",
             (int)(end - value + len), value, name, v * units[i].factor,
             !archard                  ? ""
             : units[i].factor == 2e-9 ? " (Kw = 2e-9 k)"
                                       : " (Kw = 2 k)");
    return 1;
  }
  return 0;
}
