/*
 * `fretwear plot FILE.csv... [--out PREFIX]`: PNG plots of the CSV outputs
 * with gnuplot: a(N) and (1-gamma)W(N) against N from a history CSV
 * (PREFIX-history.png), and p(x) and w(x) from profile CSVs
 * (PREFIX-profiles.png).
 */
#ifndef FRETWEAR_CLI_PLOT_H
#define FRETWEAR_CLI_PLOT_H

#include <stddef.h>

/* Plot the files; prefix NULL: "fretwear" in the first file's directory.
 * Writes the names of the PNGs made to stdout. 0, or -1 with the reason in
 * err. */
int plot_files(const char *const *files, size_t n, const char *prefix,
               char *err, size_t errlen);

#endif /* FRETWEAR_CLI_PLOT_H */
