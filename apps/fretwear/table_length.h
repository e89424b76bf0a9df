/*
 * A length of a profile table said in the table's unit and in m, as the
 * user wrote the file and as the case computes: "2.5 mm = 0.0025 m".
 */
#ifndef FRETWEAR_CLI_TABLE_LENGTH_H
#define FRETWEAR_CLI_TABLE_LENGTH_H

#include <stddef.h>

/* The name of a table column's unit scale (x_unit, f_unit in m): "m",
 * "mm" or "um". */
const char *table_unit_name(double scale);

/* v (in m; in R when si is 0) of a column of unit scale, with digits
 * significant digits, into buf: "2.5 mm = 0.0025 m" (scale not 1),
 * "0.0025 m", or "0.3 R" (dimensionless cases). */
void table_length(int si, double v, double scale, int digits, char *buf,
                  size_t cap);

#endif /* FRETWEAR_CLI_TABLE_LENGTH_H */
