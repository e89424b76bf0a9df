/*
 * Running a case file: cycle blocks up to each report N (then the steady
 * state and the asymptote if asked for), a record of the state with the
 * error estimates of a, W, W_removed and p_max at each, and the profiles
 * as CSV (with the error estimates of p and w). summary.h writes the
 * records out.
 */
#ifndef FRETWEAR_CLI_RUN_H
#define FRETWEAR_CLI_RUN_H

#include <stddef.h>

#include "case_file.h"

/* The results of a record that carry error estimates, in this order. */
#define RUN_N_ESTIMATED 4 /* a, W, W_removed, p_max */

/* What a record is of. */
typedef enum {
  RECORD_START,  /* N = 0 */
  RECORD_REPORT, /* a report N of the list */
  RECORD_STEADY, /* the end of the running-in (report entry steady) */
  RECORD_INF     /* the asymptotic state, N = infinity (report entry inf) */
} record_kind;

/* The state at one report N (N = 0 first). */
typedef struct {
  record_kind kind;
  double N, a, W, W_removed, p_max; /* p_max: NAN at N = infinity */
  double wear_depth; /* max w over the contact */
  double scar_width; /* 2 x the largest |x| with w > 0 */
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
  const char *csv_dir; /* write profiles there (the staging directory of
                          profile_staging.h); NULL: none */
  int progress;        /* 1: a progress line on stderr (a terminal) after
                          1 s; 2: always, from the start, one a line */
  /* Called once a(0) and c* are known, before the first record (NULL:
   * nothing): a nonzero return stops the run, with err as it left it. */
  int (*on_contact)(void *ctx, double a0, double c_star, char *err,
                    size_t errlen);
  void *ctx;
} run_options;

/* Run cf through its report list. Returns 0 and fills *res, or -1 with
 * the reason in err and in *res the records up to the failure (with
 * csv_dir, the profile CSV of each was written there and noted with
 * profile_staging_note). Free *res with run_result_free in both cases. */
int run_case(const case_file *cf, const run_options *opt, run_result *res,
             char *err, size_t errlen);

/* Step the created case c of cf from its N to N (inf: the closed-form
 * asymptote) as run does: the same stretches and stepping, and the
 * progress line of opt (counting to N). 0, or -1 with the reason in err. */
int run_advance(fw_case *c, const case_file *cf, const run_options *opt,
                double N, char *err, size_t errlen);

/* nodes = auto: set cf's nodes to the n fw_case_create_for_mesh_tol
 * chooses for cf's mesh_tol at N (nothing without nodes = auto), saying
 * so on stderr first. 0, or -1 with the reason in err. */
int run_choose_nodes(const case_file *cf, double N, char *err, size_t errlen);

/* Whether nothing wears: Kw (Kw_bar) = 0. The library's a_inf and W_inf
 * are then those of the worn limit; run reports a_inf = a(0), W_inf = 0. */
int run_no_wear(const case_file *cf);

/* The refusal of N = infinity (what: "report entry inf" or "--N inf")
 * in a case where nothing wears, with fix (what to do instead), to err. */
void run_no_wear_inf(const case_file *cf, const char *what,
                     const char *fix, char *err, size_t errlen);

/* The profile CSV of a record of cf in dir: DIR/<case>_N<N>.csv,
 * DIR/<case>_steady.csv, DIR/<case>_inf.csv. 0, or -1 if longer than cap. */
int run_csv_path(const case_file *cf, const char *dir, record_kind kind,
                 double N, char *path, size_t cap);

void run_result_free(run_result *res);

/* "start", "report", "steady" or "inf". */
const char *run_record_kind_name(record_kind kind);

/* The kind of the error estimates of a case's records: "time" (of the
 * stepping) or "total" (stepping and mesh, with mesh_error = yes). */
const char *run_error_kind(const case_file *cf);

/* The error estimate of estimated result k (RUN_N_ESTIMATED) of h: the
 * time part, plus the mesh part with mesh_error = yes. */
double run_record_error(const case_file *cf, const run_record *h, size_t k);

#endif /* FRETWEAR_CLI_RUN_H */
