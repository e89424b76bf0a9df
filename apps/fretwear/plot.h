/*
 * `fretwear plot FILE.csv... [--out PREFIX]`: PNG plots of the CSV outputs
 * with gnuplot: a(N) and (1-gamma)W(N) against N from a history CSV
 * (PREFIX-history.png), and p(x), q(x), s(x) and w(x) from profile CSVs
 * (PREFIX-profiles.png).
 */
#ifndef FRETWEAR_CLI_PLOT_H
#define FRETWEAR_CLI_PLOT_H

#include <stddef.h>

typedef struct {
  const char *prefix; /* NULL: "fretwear" in the first file's directory */
  int units;          /* the case's fw_units for the axis units; -1: not
                         known (the axes say "case units") */
  double p_max;       /* top of the pressure axis; 0: 1.2 x the 99th
                         percentile of the p > 0 plotted (the singular
                         edge peaks are cut off) */
  double x_min, x_max; /* x range of the profile plot, in the unit of x;
                          NAN: the files' whole range */
} plot_options;

/* Plot the files. Writes the names of the PNGs made to stdout. 0, or -1
 * with the reason in err. */
int plot_files(const char *const *files, size_t n, const plot_options *opt,
               char *err, size_t errlen);

#endif /* FRETWEAR_CLI_PLOT_H */
