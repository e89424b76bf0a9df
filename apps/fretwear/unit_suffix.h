/*
 * A value written with its unit ("R = 50 mm", "E = 210 GPa", "Kw = 1e-4
 * mm^3/(N m)"): the number in the key's SI unit, for the refusal's fix
 * (a case file's values are numbers alone, in SI units).
 */
#ifndef FRETWEAR_CLI_UNIT_SUFFIX_H
#define FRETWEAR_CLI_UNIT_SUFFIX_H

#include <stddef.h>

/* If value is a number followed by a unit of the quantity of si_unit (m,
 * Pa, N/m or 1/Pa; a measured Archard coefficient in mm^3/(N m) or
 * m^3/(N m) for 1/Pa, as Kw = 2 k), the fix into fix (cap bytes): "50 mm
 * is R = 0.05" (name: the key), "a measured k = 1e-4 mm^3/(N m) is Kw =
 * 2e-13 (Kw = 2e-9 k)", and 1; else (also for si_unit itself) 0. */
int unit_suffix_fix(const char *name, const char *value, const char *si_unit,
                    char *fix, size_t cap);

#endif /* FRETWEAR_CLI_UNIT_SUFFIX_H */
