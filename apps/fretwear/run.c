/*
 * Running a case: by default fw_advance to each report N (blocks under the
 * library's local error control), in stretches that end on the ladder
 * N = 10^(k/2) so that the progress line moves (the same stretches with or
 * without it); with stepping = growing, cycle blocks
 * dN = max(1, dN_ratio N) (bounded by dN_max, by the next report N and by
 * twice the last accepted block, so that after a rejection the blocks grow
 * back gradually), halved while the library rejects them. At N = 0 and at
 * every report N a record with the error estimates (the mesh part when
 * mesh_error = yes), and a profile CSV if asked for. Report entry steady
 * goes on until the running-in has ended; inf jumps to the closed-form
 * asymptotic state.
 */
#include "run.h"
#include "number_format.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "interrupt.h"
#include "output.h"
#include "profile_staging.h"
#include "sort_doubles.h"

/* A rejected block is halved down to this size, then the run gives up. */
#define MIN_DN 1e-3
/* The progress line appears after this many seconds... */
#define PROGRESS_AFTER_S 1.0
/* ...and is redrawn at most this often. */
#define PROGRESS_EVERY_S 0.2
/* Outside the contact, sigma_xx is written up to this multiple of a(N). */
#define SIGMA_REACH 1.5
/* The slip zone [c*, a] of a profile CSV gets at least this many
 * intervals (its ends c* and a among the points). */
#define SLIP_POINTS 50
/* The wear-scar width: where w is at least this fraction of its maximum. */
#define SCAR_FRACTION 0.01
/* Stretches of stepping end on N = 10^(k / LADDER_PER_DECADE). */
#define LADDER_PER_DECADE 2.0
/* Report entry steady gives up beyond this N. */
#define STEADY_MAX_N CASE_MAX_N

typedef struct {
  fw_case *c;
  const case_file *cf;
  const run_options *opt;
  run_result *res;
  double t0;          /* CLOCK_MONOTONIC when stepping started */
  double dN_accepted; /* the last accepted block (HUGE_VAL before any) */
  double t_progress;  /* when the progress line was last drawn */
  int progress_width; /* its length, 0 while none is shown */
  double of;          /* the N the line counts to (NAN: not said) */
  char *err;
  size_t errlen;
} runner;

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "what: <the case's message>"; returns -1. */
static int case_error(runner *r, int st, const char *what) {
  const char *msg = fw_case_errmsg(r->c), *colon;
  colon = strncmp(msg, "fw_", 3) == 0 ? strstr(msg, ": ") : NULL;
  if (colon != NULL)
    msg = colon + 2; /* the library's function name left out */
  snprintf(r->err, r->errlen, "%s: %s", what,
           msg[0] != '\0' ? msg : fw_strerror(st));
  return -1;
}

static int get_scalar(runner *r, fw_scalar key, const char *name,
                      double *value) {
  int st = fw_get_scalar(r->c, key, value);
  return st == FW_OK ? 0 : case_error(r, st, name);
}

static int get_cycles(runner *r, double *N) {
  int st = fw_get_cycles(r->c, N);
  return st == FW_OK ? 0 : case_error(r, st, "the cycle count");
}

/* ------------------------------------------------------------ progress */

static void progress_clear(runner *r) {
  if (r->progress_width > 0)
    fprintf(stderr, "\r%*s\r", r->progress_width, "");
  r->progress_width = 0;
  interrupt_line_open(0);
}

/* The N the progress line of a run counts to: the last report N (NAN
 * with steady: not known). */
static double last_target(const case_file *cf) {
  if (cf->report_steady)
    return NAN;
  return cf->n_report > 0 ? cf->report[cf->n_report - 1] : 0.0;
}

/* "N = ... of <last report N>, a = ..., <elapsed> s": on a terminal after
 * PROGRESS_AFTER_S, redrawn in place; with --progress from the start, one a
 * line. */
static void progress_show(runner *r, double N) {
  double t = now_s(), a = NAN;
  int forced = r->opt->progress == 2, n;
  char of[48] = "";
  if (!r->opt->progress ||
      (!forced && (t - r->t0 < PROGRESS_AFTER_S ||
                   t - r->t_progress < PROGRESS_EVERY_S)))
    return;
  r->t_progress = t;
  if (fw_get_scalar(r->c, FW_SCALAR_A, &a) != FW_OK)
    a = NAN; /* only for the line */
  if (isfinite(r->of))
    snprintf(of, sizeof of, " of %.*g", r->of < 1e9 ? 9 : 3, r->of);
  /* one a line with --progress: the line and its newline in one write,
   * so that a signal's message never lands between them */
  n = fprintf(stderr, "%sfretwear: %s: N = %.*g%s, a = %.5g %s, %.1f s%s",
              forced ? "" : "\r", r->cf->name, N < 1e9 ? 9 : 3, N, of, a,
              r->cf->units == FW_UNITS_SI ? "m" : "R", t - r->t0,
              forced ? "\n" : "");
  if (!forced) {
    if (n < r->progress_width) /* wipe the rest of a longer line */
      fprintf(stderr, "%*s", r->progress_width - n, "");
    if (n > r->progress_width)
      r->progress_width = n;
  }
  fflush(stderr);
  interrupt_line_open(!forced);
}

/* ------------------------------------------------------------ CSV */

static int out_of_memory(runner *r) {
  snprintf(r->err, r->errlen, "out of memory");
  return -1;
}

/* The mesh nodes in [0, a], and with mu more points in (a, SIGMA_REACH a],
 * graded towards a (sigma_xx has a cusp there). */
static int node_points(runner *r, double a, double **xs, size_t *n) {
  size_t count, got, m, i;
  double *x;
  int st = fw_get_nodes(r->c, 0, NULL, &count);
  if (st != FW_OK)
    return case_error(r, st, "the nodes of the mesh");
  m = r->cf->has_mu ? count / 2 + 1 : 0;
  x = malloc((count + m) * sizeof *x);
  if (x == NULL)
    return out_of_memory(r);
  st = fw_get_nodes(r->c, count, x, &got);
  if (st != FW_OK || got != count) {
    free(x);
    if (st != FW_OK)
      return case_error(r, st, "the nodes of the mesh");
    snprintf(r->err, r->errlen, "the nodes of the mesh: %zu nodes, then %zu",
             count, got);
    return -1;
  }
  for (i = 1; i <= m; i++)
    x[count + i - 1] =
        a * (1.0 + (SIGMA_REACH - 1.0) * (double)(i * i) / (double)(m * m));
  *xs = x;
  *n = count + m;
  return 0;
}

/* Ascending points x >= 0 (x[0] = 0) and their mirror images, sorted. */
static int mirror_points(runner *r, double **xs, size_t *n) {
  size_t skip = (*n > 0 && (*xs)[0] == 0.0), k;
  size_t neg = *n - skip;
  double *all = malloc((neg + *n) * sizeof *all);
  if (all == NULL)
    return out_of_memory(r);
  for (k = 0; k < neg; k++)
    all[k] = -(*xs)[*n - 1 - k];
  memcpy(all + neg, *xs, *n * sizeof *all);
  free(*xs);
  *xs = all;
  *n += neg;
  return 0;
}

/* SLIP_POINTS + 1 points from c* to a (without c* itself when
 * with_cstar is 0: p_inf is unbounded there) added to the points *xs,
 * which are then sorted, each once. */
static int add_slip_points(runner *r, double a, int with_cstar, double **xs,
                           size_t *n) {
  double cs = r->res->c_star, *x;
  size_t k, m = 0;
  if (!(cs < a))
    return 0;
  x = realloc(*xs, (*n + SLIP_POINTS + 1) * sizeof *x);
  if (x == NULL) {
    free(*xs);
    *xs = NULL;
    return out_of_memory(r);
  }
  for (k = with_cstar ? 0 : 1; k <= SLIP_POINTS; k++)
    x[*n + m++] = k == SLIP_POINTS
                      ? a
                      : cs + (a - cs) * (double)k / (double)SLIP_POINTS;
  *n += m;
  sort_doubles(x, *n);
  for (k = 0, m = 0; k < *n; k++)
    if (m == 0 || x[k] != x[m - 1])
      x[m++] = x[k];
  *n = m;
  *xs = x;
  return 0;
}

/* The points of the profile CSV at the current state: the mesh nodes and
 * the slip zone's points. */
static int profile_points(runner *r, double a, double **xs, size_t *n) {
  if (node_points(r, a, xs, n) != 0 || add_slip_points(r, a, 1, xs, n) != 0)
    return -1;
  if (r->cf->has_mu && mirror_points(r, xs, n) != 0) {
    free(*xs);
    return -1;
  }
  return 0;
}

/* CSV columns after x; sigma_xx only when the case has mu. */
static const fw_field COLUMNS[] = {FW_FIELD_PRESSURE, FW_FIELD_SHEAR,
                                   FW_FIELD_SLIP, FW_FIELD_WEAR,
                                   FW_FIELD_SIGMA_XX};
#define N_COLUMNS (sizeof COLUMNS / sizeof COLUMNS[0])

static size_t n_columns(const runner *r) {
  return r->cf->has_mu ? N_COLUMNS : N_COLUMNS - 1;
}

/* values[j * n + i]: column j at x[i]. */
static int profile_fields(runner *r, size_t n, const double *x,
                          double *values) {
  size_t j;
  for (j = 0; j < n_columns(r); j++) {
    int st = fw_get_field(r->c, COLUMNS[j], n, x, values + j * n);
    if (st != FW_OK)
      return case_error(r, st, "a profile");
  }
  return 0;
}

/* The estimated errors written after the fields: of p and of w. */
static const fw_field ERROR_COLUMNS[] = {FW_FIELD_PRESSURE, FW_FIELD_WEAR};
#define N_ERROR_COLUMNS (sizeof ERROR_COLUMNS / sizeof ERROR_COLUMNS[0])

/* errors[j * n + i]: the estimated error of ERROR_COLUMNS[j] at x[i], of
 * the stepping and (mesh_error = yes) of the mesh. */
static int profile_errors(runner *r, size_t n, const double *x,
                          double *errors) {
  fw_error_kind kind = r->cf->mesh_error ? FW_ERROR_TOTAL : FW_ERROR_TIME;
  size_t j;
  for (j = 0; j < N_ERROR_COLUMNS; j++) {
    int st = fw_get_field_error(r->c, ERROR_COLUMNS[j], kind, n, x,
                                errors + j * n);
    if (st != FW_OK)
      return case_error(r, st, "the error of a profile");
  }
  return 0;
}

static void write_rows(runner *r, FILE *fp, size_t n, const double *x,
                       const double *values, const double *errors) {
  char buf[32];
  size_t i, j;
  fputs("x,p,q,s,w,sigma_xx,p_err,w_err\n", fp);
  for (i = 0; i < n; i++) {
    number_format(buf, sizeof buf, x[i]);
    fputs(buf, fp);
    for (j = 0; j < n_columns(r); j++) {
      number_format(buf, sizeof buf, values[j * n + i]);
      fprintf(fp, ",%s", buf);
    }
    if (!r->cf->has_mu)
      fputc(',', fp);
    for (j = 0; j < N_ERROR_COLUMNS; j++) {
      number_format(buf, sizeof buf, errors[j * n + i]);
      fprintf(fp, ",%s", buf);
    }
    fputc('\n', fp);
  }
}

int run_csv_path(const case_file *cf, const char *dir, record_kind kind,
                 double N, char *path, size_t cap) {
  int len = kind == RECORD_STEADY || kind == RECORD_INF
                ? snprintf(path, cap, "%s/%s_%s.csv", dir, cf->name,
                           run_record_kind_name(kind))
                : snprintf(path, cap, "%s/%s_N%.0f.csv", dir, cf->name, N);
  return len < 0 || (size_t)len >= cap ? -1 : 0;
}

static int csv_path(runner *r, const run_record *rec, char *path,
                    size_t cap) {
  if (run_csv_path(r->cf, r->opt->csv_dir, rec->kind, rec->N, path, cap) !=
      0) {
    snprintf(r->err, r->errlen, "CSV path too long in %s", r->opt->csv_dir);
    return -1;
  }
  return 0;
}

static int write_csv_file(runner *r, const char *path, size_t n,
                          const double *x, const double *values,
                          const double *errors) {
  out_file o;
  if (out_open(&o, path, r->err, r->errlen) != 0)
    return -1;
  write_rows(r, o.fp, n, x, values, errors);
  if (out_commit(&o, r->err, r->errlen) != 0)
    return -1;
  profile_staging_note(path);
  return 0;
}

/* The wear-scar depth (max w) and width: 2 x the largest x where w is
 * SCAR_FRACTION of its maximum or more (interpolated linearly between the
 * points), from w at the points 0 <= x <= a(N) (the contact: nothing
 * wears outside it). */
static void scar(run_record *rec, size_t n, const double *x,
                 const double *w) {
  double level;
  size_t i, last = n;
  rec->wear_depth = 0.0;
  rec->scar_width = 0.0;
  for (i = 0; i < n; i++)
    if (x[i] >= 0 && x[i] <= rec->a && w[i] > rec->wear_depth)
      rec->wear_depth = w[i];
  if (!(rec->wear_depth > 0))
    return;
  level = SCAR_FRACTION * rec->wear_depth;
  for (i = 0; i < n; i++)
    if (x[i] >= 0 && x[i] <= rec->a && w[i] >= level)
      last = i;
  rec->scar_width = 2.0 * x[last];
  if (last + 1 < n && x[last + 1] <= rec->a && w[last + 1] < level)
    rec->scar_width = 2.0 * (x[last] + (x[last + 1] - x[last]) *
                                           (w[last] - level) /
                                           (w[last] - w[last + 1]));
}

/* At N = infinity: points over [0, a_inf] as many as the mesh has nodes,
 * without x = c* (where p_inf is unbounded), and with mu points out to
 * SIGMA_REACH a_inf. */
static int asymptote_points(runner *r, double **xs, size_t *n) {
  size_t m = (size_t)r->res->nodes, k, count = 0;
  size_t extra = r->cf->has_mu ? m / 2 + 1 : 0;
  double a = r->res->a_inf, cs = r->res->c_star;
  double *x = malloc((m + 1 + extra) * sizeof *x);
  if (x == NULL)
    return out_of_memory(r);
  for (k = 0; k <= m; k++) {
    double v = a * (double)k / (double)m;
    if (fabs(v - cs) > 1e-9 * a)
      x[count++] = v;
  }
  for (k = 1; k <= extra; k++)
    x[count++] = a * (1.0 + (SIGMA_REACH - 1.0) * (double)(k * k) /
                                (double)(extra * extra));
  *xs = x;
  *n = count;
  return add_slip_points(r, a, 0, xs, n);
}

/* The points of the profile at the current state. */
static int state_points(runner *r, const run_record *rec, double **xs,
                        size_t *n) {
  if (rec->kind == RECORD_INF) {
    if (asymptote_points(r, xs, n) != 0)
      return -1;
    if (r->cf->has_mu && mirror_points(r, xs, n) != 0) {
      free(*xs);
      return -1;
    }
    return 0;
  }
  return profile_points(r, rec->a, xs, n);
}

/* The fields at the current state: the wear scar into rec, and the
 * profile CSV if asked for. */
static int write_profile(runner *r, run_record *rec) {
  char path[4096];
  double *x = NULL, *values = NULL;
  size_t n;
  int rc = -1;
  if (state_points(r, rec, &x, &n) != 0)
    return -1;
  values = malloc(n * (n_columns(r) + N_ERROR_COLUMNS) * sizeof *values);
  if (values == NULL)
    out_of_memory(r);
  else if (profile_fields(r, n, x, values) == 0 &&
           profile_errors(r, n, x, values + n * n_columns(r)) == 0) {
    scar(rec, n, x, values + 3 * n); /* COLUMNS[3]: w */
    rc = r->opt->csv_dir == NULL ? 0
         : csv_path(r, rec, path, sizeof path) != 0
             ? -1
             : write_csv_file(r, path, n, x, values,
                              values + n * n_columns(r));
  }
  free(values);
  free(x);
  return rc;
}

/* The CSV directory, made if it does not exist (one level). */
static int make_csv_dir(runner *r) {
  if (r->opt->csv_dir == NULL)
    return 0;
  return out_make_dir(r->opt->csv_dir, r->err, r->errlen);
}

/* ------------------------------------------------------------ stepping */

/* The keys of a record's estimated results (RUN_N_ESTIMATED of them). */
static const fw_scalar ESTIMATED[RUN_N_ESTIMATED] = {
    FW_SCALAR_A, FW_SCALAR_W, FW_SCALAR_W_REMOVED, FW_SCALAR_P_MAX};

/* The error estimates of the record's results. */
static int record_errors(runner *r, run_record *rec) {
  size_t k;
  int st;
  if (r->cf->mesh_error && rec->kind != RECORD_INF &&
      (st = fw_estimate_mesh_error(r->c)) != FW_OK)
    return case_error(r, st, "the estimate of the mesh error");
  for (k = 0; k < RUN_N_ESTIMATED; k++) {
    rec->err_mesh[k] = NAN;
    if (rec->kind == RECORD_INF && ESTIMATED[k] == FW_SCALAR_P_MAX) {
      rec->err_time[k] = NAN; /* p_inf has no maximum */
      continue;
    }
    st = fw_get_scalar_error(r->c, ESTIMATED[k], FW_ERROR_TIME,
                             &rec->err_time[k]);
    if (st == FW_OK && r->cf->mesh_error && rec->kind != RECORD_INF)
      st = fw_get_scalar_error(r->c, ESTIMATED[k], FW_ERROR_MESH,
                               &rec->err_mesh[k]);
    if (st != FW_OK)
      return case_error(r, st, "the error of a result");
  }
  return 0;
}

/* Append the record of the current state and its CSV. */
static int record(runner *r, record_kind kind) {
  run_record *rec = &r->res->history[r->res->n_history];
  rec->kind = kind;
  rec->wall_s = r->res->n_history == 0 ? 0.0 : now_s() - r->t0;
  rec->p_max = NAN;
  if (get_cycles(r, &rec->N) != 0 ||
      get_scalar(r, FW_SCALAR_A, "a(N)", &rec->a) != 0 ||
      get_scalar(r, FW_SCALAR_W, "W(N)", &rec->W) != 0 ||
      get_scalar(r, FW_SCALAR_W_REMOVED, "W_removed(N)", &rec->W_removed) !=
          0 ||
      (kind != RECORD_INF &&
       get_scalar(r, FW_SCALAR_P_MAX, "p_max(N)", &rec->p_max) != 0) ||
      record_errors(r, rec) != 0 || write_profile(r, rec) != 0)
    return -1;
  r->res->n_history++;
  return 0;
}

/* One block of at most dN cycles, halved while it is rejected. */
static int step_block(runner *r, double dN) {
  for (;;) {
    int st = fw_step_block(r->c, dN);
    if (st == FW_OK) {
      r->res->steps++;
      r->dN_accepted = dN;
      return 0;
    }
    if (st != FW_ERR_STEP_REJECTED && st != FW_ERR_NO_CONVERGENCE)
      return case_error(r, st, "a block of cycles");
    r->res->rejections++;
    dN *= 0.5;
    if (dN < MIN_DN) {
      char what[96];
      double N;
      if (fw_get_cycles(r->c, &N) != FW_OK)
        N = NAN; /* only for the message */
      snprintf(what, sizeof what,
               "at N = %.10g even blocks of %g cycles were rejected", N,
               2.0 * dN);
      return case_error(r, st, what);
    }
  }
}

/* from in text (of cap chars) replaced by to, once, if it fits. */
static void replace(char *text, size_t cap, const char *from, const char *to) {
  char *at = strstr(text, from);
  size_t lf = strlen(from), lt = strlen(to), n = strlen(text);
  if (at == NULL || n - lf + lt + 1 > cap)
    return;
  memmove(at + lt, at + lf, n - (size_t)(at - text) - lf + 1);
  memcpy(at, to, lt);
}

/* The library's refusal to step on, in words: "the stepping could not go
 * on beyond N = ...: <the library's detail>" (its "fw_advance: " left
 * out, its advice in the case file's keys); returns -1. */
static int stepping_error(runner *r, int st) {
  const char *msg = fw_case_errmsg(r->c), *colon;
  char at[32], detail[CLI_ERR_LEN], advice[CLI_ERR_LEN];
  double N;
  if (msg[0] == '\0')
    msg = fw_strerror(st);
  colon = strncmp(msg, "fw_", 3) == 0 ? strstr(msg, ": ") : NULL;
  if (colon != NULL)
    msg = colon + 2;
  if (fw_get_cycles(r->c, &N) != FW_OK)
    N = NAN; /* only for the message */
  number_format_cycles(at, sizeof at, N);
  snprintf(detail, sizeof detail, "%s", msg);
  snprintf(advice, sizeof advice, ": a looser rtol in [solver] (1e-4 unless "
           "given) takes fewer blocks; or re-run with a report list ending "
           "at N = %s or earlier, which this run reached", at);
  replace(detail, sizeof detail, ": a looser FW_RTOL takes fewer blocks; "
          "call fw_advance again to go on", advice);
  replace(detail, sizeof detail, "use FW_SCHEME_BDF2",
          "write scheme = bdf2 in [solver]");
  snprintf(r->err, r->errlen, "the stepping could not go on beyond N = %s "
           "(%s); in the library's words: %s", at,
           strstr(detail, "blocks did not reach") != NULL
               ? "it needed more blocks of cycles than a run may take"
               : "the blocks of cycles it needed became too short",
           detail);
  return -1;
}

/* The next N of the ladder 10^(k / LADDER_PER_DECADE), rounded to whole
 * cycles (3, 10, 32, 100, ...), above N. */
static double ladder_after(double N) {
  double k = floor(LADDER_PER_DECADE * log10(fmax(N, 1.0)));
  double next;
  do {
    k += 1.0;
    next = floor(pow(10.0, k / LADDER_PER_DECADE) + 0.5);
  } while (!(next > N));
  return next;
}

static int steady(runner *r);

/* Whether Ctrl-C or SIGTERM came (then the reason in err, -1 to return). */
static int interrupted(runner *r) {
  char at[32];
  double N;
  if (!interrupt_caught())
    return 0;
  if (fw_get_cycles(r->c, &N) != FW_OK)
    N = NAN; /* only for the message */
  number_format_cycles(at, sizeof at, N);
  snprintf(r->err, r->errlen, "interrupted by %s at N = %s",
           interrupt_name(), at);
  return 1;
}

/* Growing cycle blocks from the current N up to target; until_steady:
 * stop after the block in which the running-in was seen to end. */
static int grow_to(runner *r, double target, int until_steady) {
  const case_file *cf = r->cf;
  double N, before;
  if (get_cycles(r, &N) != 0)
    return -1;
  while (N < target && !(until_steady && steady(r))) {
    double dN = fmax(1.0, cf->dN_ratio * N);
    dN = fmin(fmin(dN, cf->dN_max), fmin(target - N, 2.0 * r->dN_accepted));
    before = N;
    if (interrupted(r) || step_block(r, dN) != 0)
      return -1;
    if (get_cycles(r, &N) != 0)
      return -1;
    if (!(N > before)) {
      snprintf(r->err, r->errlen, "N did not advance from %.17g", before);
      return -1;
    }
  }
  return 0;
}

/* Whether the running-in has ended (FW_SCALAR_N_STEADY exists). */
static int steady(runner *r) {
  double Ns;
  return fw_get_scalar(r->c, FW_SCALAR_N_STEADY, &Ns) == FW_OK;
}

/* From the current N up to target, stretch by stretch along the ladder;
 * until_steady: stop at the end of the block in which the running-in was
 * seen to end (a(N) and W(N) within rtol over the decade from N_steady:
 * the first block to end at or after about 10 N_steady), not at the end
 * of its stretch. */
static int step_to(runner *r, double target, int until_steady) {
  double N;
  if (get_cycles(r, &N) != 0)
    return -1;
  while (N < target && !(until_steady && steady(r))) {
    double next = fmin(target, ladder_after(N));
    char where[96], at[32];
    if (interrupted(r))
      return -1;
    number_format_cycles(at, sizeof at, next);
    snprintf(where, sizeof where, r->cf->adaptive
             ? "at N = %s, where the current stretch of stepping ends"
             : "after the current block of cycles (at N = %s at the latest)",
             at);
    interrupt_stopping_at(where);
    if (r->cf->adaptive && until_steady) {
      int st = fw_advance_to_steady_state(r->c, next);
      double reached;
      /* not yet steady by next: the case is at next, go on */
      if (st != FW_OK &&
          !(st == FW_ERR_NO_CONVERGENCE &&
            fw_get_cycles(r->c, &reached) == FW_OK && reached == next &&
            !steady(r)))
        return stepping_error(r, st);
    } else if (r->cf->adaptive) {
      int st = fw_advance(r->c, next);
      if (st != FW_OK)
        return stepping_error(r, st);
    } else if (grow_to(r, next, until_steady) != 0) {
      return -1;
    }
    if (get_cycles(r, &N) != 0)
      return -1;
    progress_show(r, N);
  }
  if (until_steady && !steady(r)) {
    char at[32];
    number_format_cycles(at, sizeof at, target);
    snprintf(r->err, r->errlen, "report entry steady: the running-in had "
             "not ended by N = %s (a(N) and W(N) still changed by more than "
             "rtol over a decade); raise rtol or report a fixed N", at);
    return -1;
  }
  return 0;
}

/* The scalars of the case that do not change with N. */
static int case_scalars(runner *r) {
  run_result *res = r->res;
  const struct {
    fw_scalar key;
    const char *name;
    double *out;
  } want[] = {
      {FW_SCALAR_A0, "a0", &res->a0},
      {FW_SCALAR_A0_DISCRETE, "a0_discrete", &res->a0_discrete},
      {FW_SCALAR_C_STAR, "c_star", &res->c_star},
      {FW_SCALAR_A_INF, "a_inf", &res->a_inf},
      {FW_SCALAR_W_INF, "W_inf", &res->W_inf},
      {FW_SCALAR_W_REMOVED_INF, "W_removed_inf", &res->W_removed_inf},
  };
  size_t i;
  int st = fw_params_get(r->cf->prm, FW_NODES, &res->nodes);
  if (st != FW_OK) {
    snprintf(r->err, r->errlen, "nodes: %s", fw_strerror(st));
    return -1;
  }
  for (i = 0; i < sizeof want / sizeof want[0]; i++)
    if (get_scalar(r, want[i].key, want[i].name, want[i].out) != 0)
      return -1;
  if (run_no_wear(r->cf)) { /* the library's limit assumes wear */
    res->a_inf = res->a0;
    res->W_inf = res->W_removed_inf = 0.0;
  }
  return 0;
}

/* The whole run on a created case. */
static int run_created(runner *r) {
  size_t k;
  if (interrupted(r) || case_scalars(r) != 0 || make_csv_dir(r) != 0)
    return -1;
  if (r->opt->on_contact != NULL &&
      r->opt->on_contact(r->opt->ctx, r->res->a0, r->res->c_star, r->err,
                         r->errlen) != 0)
    return -1;
  if (record(r, RECORD_START) != 0)
    return -1;
  r->t0 = now_s(); /* stepping starts */
  r->t_progress = -HUGE_VAL;
  for (k = 0; k < r->cf->n_report; k++)
    if (step_to(r, r->cf->report[k], 0) != 0 || record(r, RECORD_REPORT) != 0)
      return -1;
  if (r->cf->report_steady && r->cf->n_report > 0 && steady(r))
    /* the running-in had ended by the last report N: that state is the
     * steady one, reported once */
    r->res->history[r->res->n_history - 1].kind = RECORD_STEADY;
  else if (r->cf->report_steady &&
           (step_to(r, STEADY_MAX_N, 1) != 0 || record(r, RECORD_STEADY) != 0))
    return -1;
  /* the steady state, if the run got to where it shows */
  if (fw_get_scalar(r->c, FW_SCALAR_N_STEADY, &r->res->N_steady) != FW_OK)
    r->res->N_steady = NAN;
  if (r->cf->adaptive) { /* the library counted the blocks */
    double steps, rejected;
    if (get_scalar(r, FW_SCALAR_STEPS, "steps", &steps) != 0 ||
        get_scalar(r, FW_SCALAR_REJECTED, "rejected", &rejected) != 0)
      return -1;
    r->res->steps = (size_t)steps;
    r->res->rejections = (size_t)rejected;
  }
  if (r->cf->report_inf) {
    int st;
    if (interrupted(r))
      return -1;
    st = fw_advance(r->c, INFINITY);
    if (st != FW_OK)
      return case_error(r, st, "report entry inf");
    if (record(r, RECORD_INF) != 0)
      return -1;
  }
  return 0;
}

int run_choose_nodes(const case_file *cf, double N, char *err,
                     size_t errlen) {
  fw_case *c = NULL;
  double n = 0;
  if (!cf->nodes_auto)
    return 0;
  /* one library call, with no progress of its own: said before it */
  char at[32];
  number_format_cycles(at, sizeof at, N);
  fprintf(stderr, "fretwear: %s: nodes = auto: choosing n from mesh_tol = "
          "%g at N = %s; this runs the case about 2 to 3 times before the "
          "run itself (Ctrl-C ends the program at once)...\n", cf->path,
          cf->mesh_tol, at);
  interrupt_at_once(cf->path, "nodes = auto chose n (a search that cannot "
                    "stop part way, so the program ended at once; its "
                    "temporary files removed)");
  if (interrupt_caught()) { /* caught before the line above */
    interrupt_at_once(NULL, NULL);
    snprintf(err, errlen, "interrupted by %s before nodes = auto chose n",
             interrupt_name());
    return -1;
  }
  int st = fw_case_create_for_mesh_tol(cf->prm, N, cf->mesh_tol, &c);
  interrupt_at_once(NULL, NULL);
  if (st == FW_OK)
    st = fw_get_scalar(c, FW_SCALAR_NODES, &n);
  if (st == FW_OK)
    st = fw_params_set(cf->prm, FW_NODES, n);
  if (st != FW_OK) {
    const char *msg = fw_params_errmsg(cf->prm);
    snprintf(err, errlen, "nodes = auto: %s",
             msg[0] != '\0' ? msg : fw_strerror(st));
  }
  fw_case_destroy(c);
  return st == FW_OK ? 0 : -1;
}

int run_no_wear(const case_file *cf) {
  double kw = NAN;
  return fw_params_get(cf->prm, cf->units == FW_UNITS_SI ? FW_KW : FW_KW_BAR,
                       &kw) == FW_OK && kw == 0.0;
}

void run_no_wear_inf(const case_file *cf, const char *what,
                     const char *fix, char *err, size_t errlen) {
  snprintf(err, errlen, "%s: %s = 0, nothing wears: the state at every N, "
           "also as N -> infinity, is the unworn one of N = 0 (a_inf = a(0), "
           "W_inf = 0); %s", what,
           cf->units == FW_UNITS_SI ? "Kw" : "Kw_bar", fix);
}

int run_case(const case_file *cf, const run_options *opt, run_result *res,
             char *err, size_t errlen) {
  runner r;
  int st, rc;
  if (cf->report_inf && run_no_wear(cf)) {
    char what[CLI_ERR_LEN];
    run_no_wear_inf(cf, "report entry inf", "leave inf out of report", what,
                    sizeof what);
    snprintf(err, errlen, "line %d: %s",
             case_file_key_line(cf, "solver", "report"), what);
    return -1;
  }
  if (run_choose_nodes(cf, cf->n_report > 0 ? cf->report[cf->n_report - 1] : 0,
                       err, errlen) != 0)
    return -1;
  memset(res, 0, sizeof *res);
  memset(&r, 0, sizeof r);
  r.cf = cf;
  r.opt = opt;
  r.res = res;
  r.err = err;
  r.errlen = errlen;
  r.dN_accepted = HUGE_VAL;
  r.of = last_target(cf);
  st = fw_case_create(cf->prm, &r.c);
  if (st != FW_OK) {
    const char *msg = fw_params_errmsg(cf->prm);
    snprintf(err, errlen, "%s", msg[0] != '\0' ? msg : fw_strerror(st));
    return -1;
  }
  res->history = calloc(case_file_n_records(cf), sizeof *res->history);
  rc = res->history == NULL ? out_of_memory(&r) : run_created(&r);
  progress_clear(&r);
  fw_case_destroy(r.c);
  return rc;
}

int run_advance(fw_case *c, const case_file *cf, const run_options *opt,
                double N, char *err, size_t errlen) {
  runner r;
  run_result res;
  int rc;
  if (!isfinite(N) && run_no_wear(cf)) {
    run_no_wear_inf(cf, "--N inf", "give --N 0", err, errlen);
    return -1;
  }
  if (!isfinite(N)) { /* the closed-form asymptote: no stepping */
    int st = fw_advance(c, N);
    if (st == FW_OK)
      return 0;
    snprintf(err, errlen, "the state at N = inf: %s", fw_case_errmsg(c));
    return -1;
  }
  memset(&r, 0, sizeof r);
  memset(&res, 0, sizeof res);
  r.c = c;
  r.cf = cf;
  r.opt = opt;
  r.res = &res;
  r.err = err;
  r.errlen = errlen;
  r.dN_accepted = HUGE_VAL;
  r.of = N;
  r.t0 = now_s();
  r.t_progress = -HUGE_VAL;
  rc = step_to(&r, N, 0);
  progress_clear(&r);
  return rc;
}

void run_result_free(run_result *res) {
  free(res->history);
  memset(res, 0, sizeof *res);
}

const char *run_record_kind_name(record_kind kind) {
  switch (kind) {
  case RECORD_START: return "start";
  case RECORD_REPORT: return "report";
  case RECORD_STEADY: return "steady";
  case RECORD_INF: return "inf";
  }
  return "";
}

const char *run_error_kind(const case_file *cf) {
  return cf->mesh_error ? "total" : "time";
}

double run_record_error(const case_file *cf, const run_record *h, size_t k) {
  return cf->mesh_error && h->kind != RECORD_INF
             ? h->err_time[k] + h->err_mesh[k]
             : h->err_time[k];
}
