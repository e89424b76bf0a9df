/*
 * A number written with a decimal comma (0,01 for 0.01, as spreadsheets
 * in many languages write it): the hint that names the fix.
 */
#ifndef FRETWEAR_CLI_DECIMAL_COMMA_H
#define FRETWEAR_CLI_DECIMAL_COMMA_H

#include <stddef.h>

/* If value is a number but for one decimal comma ("0,01", "-2,5e3"),
 * " (write 0.01: the decimal separator is a point)" to hint and 1; else
 * hint "" and 0. */
int decimal_comma_hint(const char *value, char *hint, size_t cap);

#endif /* FRETWEAR_CLI_DECIMAL_COMMA_H */
