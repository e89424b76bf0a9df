/* The work-precision benchmark (issue 4, item 4): what a run is, what it
 * records, and the two halves of the program that share them:
 * work_precision.c runs the cases, wp_report.c turns the runs into the
 * Markdown report and the plot data. */
#ifndef FW_BENCH_WORK_PRECISION_H
#define FW_BENCH_WORK_PRECISION_H

#include <stdio.h>

enum {
  WP_NREP = 4,   /* reported N: 1e3, 1e4, 1e5, 1e6 */
  WP_NPTS = 25,  /* pressure sample points, uniform on [0, 0.95 a(0)] */
  WP_MAXLIST = 8 /* longest list of nodes or tolerances */
};
extern const double wp_rep_N[WP_NREP];

/* The paper's four cases (examples/paper_<name>.ini), then the Hertz
 * cylinder and two extreme partial slips on the paper's punch (run on the
 * adaptive grid only, without the fixed-step comparisons). */
typedef struct {
  const char *name, *label;
  double Q_bar, gamma, d_bar;
  int paper; /* the fixed-step comparisons run too */
} wp_case;
extern const wp_case wp_cases[];
extern const int wp_ncases;

/* How a run steps in N. */
typedef enum {
  WP_ADAPTIVE, /* fw_advance with FW_RTOL = rtol */
  WP_CYCLE,    /* fw_step_cycle: the paper's dN = 1 trapezoid rule */
  WP_FIXED     /* fw_step_block(dN), halved on a rejection, then dN again */
} wp_kind;

typedef struct {
  wp_kind kind;
  int scheme;     /* FW_SCHEME */
  double rtol;    /* WP_ADAPTIVE */
  double dN;      /* WP_FIXED */
  double horizon; /* the run stops at this N */
  int mesh_est;   /* fw_estimate_mesh_error at every reported N */
} wp_method;

/* One run: the results at the reported N it reached, its cost, and the
 * library's own error estimates (relative: divided by a, W, max p). */
typedef struct {
  int icase, n;
  wp_method m;
  int status;       /* fw_status of the failure; FW_OK if it ran through */
  char msg[160];    /* the case's message on a failure */
  double N_end;     /* N reached */
  int nrep;         /* reported N reached */
  double a[WP_NREP], W[WP_NREP], p[WP_NREP][WP_NPTS];
  double t[WP_NREP]; /* seconds of stepping from N = 0 to wp_rep_N[i] */
  double t_est;      /* seconds spent in fw_estimate_mesh_error */
  double et_a[WP_NREP], et_W[WP_NREP], et_p[WP_NREP]; /* FW_ERROR_TIME */
  double em_a[WP_NREP], em_W[WP_NREP], em_p[WP_NREP]; /* FW_ERROR_MESH */
  double steps, retries; /* accepted steps; rejected or halved blocks */
  int m_sys;             /* unknowns of the contact system at N = 0 */
  double u_sys, u_200;   /* seconds of one dgesv(m_sys), dgesv(200), timed
                            just before and after the run */
  double a0, a0_disc, a_inf, W_inf; /* closed forms; discrete a(0) */
} wp_run;

/* What one invocation runs (the full benchmark or the smoke test). */
typedef struct {
  int smoke;
  int ncases;
  int nodes[WP_MAXLIST], nnodes;       /* the grid of n */
  double rtol[WP_MAXLIST]; int nrtol;     /* the grid of FW_RTOL */
  int ref_nodes[3];                    /* reference runs, finest last */
  double rtol_ref;                     /* their tolerance */
  int cut_n;                           /* at n >= cut_n ... */
  double cut_rtol;                     /* ... only rtol >= cut_rtol run */
  int mesh_est_max_n;                  /* mesh estimates for n <= this */
  double mesh_est_min_rtol;            /* ... and rtol >= this */
  double N_max;                        /* last reported N run */
  int cmp_n;                           /* n of the fixed-dN comparisons */
  double rtol_time_ref;                /* a run at cmp_n with this rtol is
                                          the reference of the time error */
  double cycle_horizon, fixed_dN;
  int mem_nodes[4], nmem;              /* memory probes */
} wp_config;

/* Memory of a case, measured in a child process. */
typedef struct {
  int n;
  double rss_bytes;   /* growth of the max resident set over the run */
  double array_bytes; /* the four (n+3)^2 work matrices, computed */
} wp_mem;

/* Everything the report needs. */
typedef struct {
  const wp_config *cfg;
  wp_run *runs;
  int nruns;
  wp_mem mem[4];
  double wall_seconds;
  const char *blas_threads; /* OPENBLAS_NUM_THREADS as set, or "unset" */
} wp_study;

/* max |v[i]| over n values, NAN ignored (work_precision.c). */
double wp_max_abs(const double *v, int n);
/* Write OUTDIR/work-precision.md and the plot data OUTDIR/wp_<case>.dat,
 * OUTDIR/wp_<case>_cmp.dat. Returns 0, or 1 if a file could not be written. */
int wp_report(const wp_study *s, const char *outdir);

#endif
