/*
 * The summaries of a run: the JSON summary (the version, the inputs as read
 * with their units, the derived dimensionless set, the profile kind, the
 * case's constants and the history) and the history CSV (one row per
 * record, for gnuplot and spreadsheets).
 */
#ifndef FRETWEAR_CLI_SUMMARY_H
#define FRETWEAR_CLI_SUMMARY_H

#include <stdio.h>

#include "case_file.h"
#include "run.h"

/* The header line of the history CSV (without the newline). */
#define HISTORY_HEADER                                                     \
  "N,a,W,W_removed,p_max,wear_depth,scar_width,a_err,W_err,W_removed_err," \
  "p_max_err,err_kind,state"

/* Write the JSON summary to fp, with "warnings", the lines of warnings
 * (NULL: none); 0, or -1 if out of memory. */
int summary_write_json(const case_file *cf, const run_result *res,
                       const char *warnings, FILE *fp);

/* Write the history CSV to fp. */
void summary_write_history(const case_file *cf, const run_result *res,
                           FILE *fp);

#endif /* FRETWEAR_CLI_SUMMARY_H */
