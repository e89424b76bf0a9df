/*
 * Running a case file: cycle blocks up to each report N, profiles as CSV
 * (with the error estimates of p and w), the summary as JSON (with those of
 * a, W, W_removed and p_max).
 */
#ifndef FRETWEAR_CLI_RUN_H
#define FRETWEAR_CLI_RUN_H

#include <stddef.h>

#include "case_file.h"

/* The results of a record that carry error estimates, in this order. */
#define RUN_N_ESTIMATED 4 /* a, W, W_removed, p_max */

/* The state at one report N (N = 0 first). */
typedef struct {
  double N, a, W, W_removed, p_max;
  double err_time[RUN_N_ESTIMATED]; /* estimated errors of a, W, W_removed,
                                       p_max: of the stepping in N */
  double err_mesh[RUN_N_ESTIMATED]; /* of the mesh (NAN unless mesh_error) */
  double wall_s; /* seconds since the start of stepping */
} run_record;

typedef struct {
  double nodes, a0, a0_discrete, c_star, a_inf, W_inf, W_removed_inf;
  double N_steady; /* where the running-in ended to rtol (NAN: not seen) */
  run_record *history; /* 1 + n_report records */
  size_t n_history;
  size_t steps;      /* accepted cycle blocks */
  size_t rejections; /* blocks rejected and retried smaller */
} run_result;

typedef struct {
  const char *csv_dir; /* write profiles there; NULL: none */
  int progress;        /* nonzero: a progress line on stderr is allowed */
} run_options;

/* Run cf through its report list. Returns 0 and fills *res (free with
 * run_result_free), or -1 with the reason in err. */
int run_case(const case_file *cf, const run_options *opt, run_result *res,
             char *err, size_t errlen);

void run_result_free(run_result *res);

/* Write the JSON summary of a run to path ("-": standard output). */
int run_write_json(const case_file *cf, const run_result *res,
                   const char *path, char *err, size_t errlen);

#endif /* FRETWEAR_CLI_RUN_H */
