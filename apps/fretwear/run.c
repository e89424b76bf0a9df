/*
 * Running a case: by default fw_advance to each report N (blocks under the
 * library's local error control); with stepping = growing, cycle blocks
 * dN = max(1, dN_ratio N) (bounded by dN_max, by the next report N and by
 * twice the last accepted block, so that after a rejection the blocks grow
 * back gradually), halved while the library rejects them. At N = 0 and at
 * every report N a record with the error estimates (the mesh part when
 * mesh_error = yes), and a profile CSV if asked for.
 */
#include "run.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <cjson/cJSON.h>

/* A rejected block is halved down to this size, then the run gives up. */
#define MIN_DN 1e-3
/* The progress line appears after this many seconds... */
#define PROGRESS_AFTER_S 1.0
/* ...and is redrawn at most this often. */
#define PROGRESS_EVERY_S 0.2
/* Outside the contact, sigma_xx is written up to this multiple of a(N). */
#define SIGMA_REACH 1.5

typedef struct {
  fw_case *c;
  const case_file *cf;
  const run_options *opt;
  run_result *res;
  double t0;          /* CLOCK_MONOTONIC when stepping started */
  double dN_accepted; /* the last accepted block (HUGE_VAL before any) */
  double t_progress;  /* when the progress line was last drawn */
  int progress_width; /* its length, 0 while none is shown */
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
  const char *msg = fw_case_errmsg(r->c);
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
  return st == FW_OK ? 0 : case_error(r, st, "fw_get_cycles");
}

/* ------------------------------------------------------------ progress */

static void progress_clear(runner *r) {
  if (r->progress_width > 0)
    fprintf(stderr, "\r%*s\r", r->progress_width, "");
  r->progress_width = 0;
}

/* "N = ... of <last report N>", after PROGRESS_AFTER_S, on a terminal. */
static void progress_show(runner *r, double N) {
  double t = now_s(), last = r->cf->report[r->cf->n_report - 1];
  int n;
  if (!r->opt->progress || t - r->t0 < PROGRESS_AFTER_S ||
      t - r->t_progress < PROGRESS_EVERY_S)
    return;
  r->t_progress = t;
  n = fprintf(stderr, "\rfretwear: %s: N = %.0f of %.0f (%.0f s)",
              r->cf->name, N, last, t - r->t0);
  if (n < r->progress_width) /* wipe the rest of a longer line */
    fprintf(stderr, "%*s", r->progress_width - n, "");
  if (n > r->progress_width)
    r->progress_width = n;
  fflush(stderr);
}

/* ------------------------------------------------------------ CSV */

/* Shortest of %.15g and %.17g that reads back as v. */
static void format_number(char *buf, size_t cap, double v) {
  snprintf(buf, cap, "%.15g", v);
  if (strtod(buf, NULL) != v)
    snprintf(buf, cap, "%.17g", v);
}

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
    return case_error(r, st, "fw_get_nodes");
  m = r->cf->has_mu ? count / 2 + 1 : 0;
  x = malloc((count + m) * sizeof *x);
  if (x == NULL)
    return out_of_memory(r);
  st = fw_get_nodes(r->c, count, x, &got);
  if (st != FW_OK || got != count) {
    free(x);
    if (st != FW_OK)
      return case_error(r, st, "fw_get_nodes");
    snprintf(r->err, r->errlen, "fw_get_nodes: %zu nodes, then %zu", count,
             got);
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

/* The points of the profile CSV at the current state. */
static int profile_points(runner *r, double a, double **xs, size_t *n) {
  if (node_points(r, a, xs, n) != 0)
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
      return case_error(r, st, "fw_get_field");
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
      return case_error(r, st, "fw_get_field_error");
  }
  return 0;
}

static void write_rows(runner *r, FILE *fp, size_t n, const double *x,
                       const double *values, const double *errors) {
  char buf[32];
  size_t i, j;
  fputs("x,p,q,s,w,sigma_xx,p_err,w_err\n", fp);
  for (i = 0; i < n; i++) {
    format_number(buf, sizeof buf, x[i]);
    fputs(buf, fp);
    for (j = 0; j < n_columns(r); j++) {
      format_number(buf, sizeof buf, values[j * n + i]);
      fprintf(fp, ",%s", buf);
    }
    if (!r->cf->has_mu)
      fputc(',', fp);
    for (j = 0; j < N_ERROR_COLUMNS; j++) {
      format_number(buf, sizeof buf, errors[j * n + i]);
      fprintf(fp, ",%s", buf);
    }
    fputc('\n', fp);
  }
}

/* DIR/<case>_N<N>.csv */
static int csv_path(runner *r, double N, char *path, size_t cap) {
  int len = snprintf(path, cap, "%s/%s_N%.0f.csv", r->opt->csv_dir,
                     r->cf->name, N);
  if (len < 0 || (size_t)len >= cap) {
    snprintf(r->err, r->errlen, "CSV path too long in %s", r->opt->csv_dir);
    return -1;
  }
  return 0;
}

static int write_csv_file(runner *r, const char *path, size_t n,
                          const double *x, const double *values,
                          const double *errors) {
  FILE *fp = fopen(path, "w");
  int bad;
  if (fp == NULL) {
    snprintf(r->err, r->errlen, "%s: %s", path, strerror(errno));
    return -1;
  }
  write_rows(r, fp, n, x, values, errors);
  bad = ferror(fp);
  if (fclose(fp) != 0 || bad) {
    snprintf(r->err, r->errlen, "%s: write error", path);
    return -1;
  }
  return 0;
}

/* The profile at the current state, labelled with the report N. */
static int write_profile(runner *r, double N) {
  char path[4096];
  double a, *x = NULL, *values = NULL;
  size_t n;
  int rc = -1;
  if (r->opt->csv_dir == NULL)
    return 0;
  if (csv_path(r, N, path, sizeof path) != 0 ||
      get_scalar(r, FW_SCALAR_A, "a(N)", &a) != 0 ||
      profile_points(r, a, &x, &n) != 0)
    return -1;
  values = malloc(n * (n_columns(r) + N_ERROR_COLUMNS) * sizeof *values);
  if (values == NULL)
    out_of_memory(r);
  else if (profile_fields(r, n, x, values) == 0 &&
           profile_errors(r, n, x, values + n * n_columns(r)) == 0)
    rc = write_csv_file(r, path, n, x, values, values + n * n_columns(r));
  free(values);
  free(x);
  return rc;
}

/* The CSV directory, made if it does not exist (one level). */
static int make_csv_dir(runner *r) {
  if (r->opt->csv_dir == NULL)
    return 0;
  if (mkdir(r->opt->csv_dir, 0777) != 0 && errno != EEXIST) {
    snprintf(r->err, r->errlen, "%s: %s", r->opt->csv_dir, strerror(errno));
    return -1;
  }
  return 0;
}

/* ------------------------------------------------------------ stepping */

/* The keys of a record's estimated results (RUN_N_ESTIMATED of them). */
static const fw_scalar ESTIMATED[RUN_N_ESTIMATED] = {
    FW_SCALAR_A, FW_SCALAR_W, FW_SCALAR_W_REMOVED, FW_SCALAR_P_MAX};

/* The error estimates of the record's results. */
static int record_errors(runner *r, run_record *rec) {
  size_t k;
  int st;
  if (r->cf->mesh_error && (st = fw_estimate_mesh_error(r->c)) != FW_OK)
    return case_error(r, st, "fw_estimate_mesh_error");
  for (k = 0; k < RUN_N_ESTIMATED; k++) {
    st = fw_get_scalar_error(r->c, ESTIMATED[k], FW_ERROR_TIME,
                             &rec->err_time[k]);
    rec->err_mesh[k] = NAN;
    if (st == FW_OK && r->cf->mesh_error)
      st = fw_get_scalar_error(r->c, ESTIMATED[k], FW_ERROR_MESH,
                               &rec->err_mesh[k]);
    if (st != FW_OK)
      return case_error(r, st, "fw_get_scalar_error");
  }
  return 0;
}

/* Append the record of the current state and its CSV. */
static int record(runner *r, double report_N) {
  run_record *rec = &r->res->history[r->res->n_history];
  rec->wall_s = r->res->n_history == 0 ? 0.0 : now_s() - r->t0;
  if (get_cycles(r, &rec->N) != 0 ||
      get_scalar(r, FW_SCALAR_A, "a(N)", &rec->a) != 0 ||
      get_scalar(r, FW_SCALAR_W, "W(N)", &rec->W) != 0 ||
      get_scalar(r, FW_SCALAR_W_REMOVED, "W_removed(N)", &rec->W_removed) !=
          0 ||
      get_scalar(r, FW_SCALAR_P_MAX, "p_max(N)", &rec->p_max) != 0 ||
      record_errors(r, rec) != 0)
    return -1;
  r->res->n_history++;
  return write_profile(r, report_N);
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
      return case_error(r, st, "fw_step_block");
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

/* Cycle blocks from the current N up to target. */
static int step_to(runner *r, double target) {
  const case_file *cf = r->cf;
  double N, before;
  if (cf->adaptive) {
    int st = fw_advance(r->c, target);
    return st == FW_OK ? 0 : case_error(r, st, "fw_advance");
  }
  if (get_cycles(r, &N) != 0)
    return -1;
  while (N < target) {
    double dN = fmax(1.0, cf->dN_ratio * N);
    dN = fmin(fmin(dN, cf->dN_max), fmin(target - N, 2.0 * r->dN_accepted));
    before = N;
    if (step_block(r, dN) != 0)
      return -1;
    if (get_cycles(r, &N) != 0)
      return -1;
    if (!(N > before)) {
      snprintf(r->err, r->errlen, "N did not advance from %.17g", before);
      return -1;
    }
    progress_show(r, N);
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
  return 0;
}

/* The whole run on a created case. */
static int run_created(runner *r) {
  size_t k;
  if (case_scalars(r) != 0 || make_csv_dir(r) != 0)
    return -1;
  if (record(r, 0.0) != 0)
    return -1;
  r->t0 = now_s(); /* stepping starts */
  for (k = 0; k < r->cf->n_report; k++)
    if (step_to(r, r->cf->report[k]) != 0 || record(r, r->cf->report[k]) != 0)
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
  return 0;
}

int run_case(const case_file *cf, const run_options *opt, run_result *res,
             char *err, size_t errlen) {
  runner r;
  int st, rc;
  memset(res, 0, sizeof *res);
  memset(&r, 0, sizeof r);
  r.cf = cf;
  r.opt = opt;
  r.res = res;
  r.err = err;
  r.errlen = errlen;
  r.dN_accepted = HUGE_VAL;
  st = fw_case_create(cf->prm, &r.c);
  if (st != FW_OK) {
    const char *msg = fw_params_errmsg(cf->prm);
    snprintf(err, errlen, "%s", msg[0] != '\0' ? msg : fw_strerror(st));
    return -1;
  }
  res->history = malloc((cf->n_report + 1) * sizeof *res->history);
  rc = res->history == NULL ? out_of_memory(&r) : run_created(&r);
  progress_clear(&r);
  fw_case_destroy(r.c);
  if (rc != 0)
    run_result_free(res);
  return rc;
}

void run_result_free(run_result *res) {
  free(res->history);
  memset(res, 0, sizeof *res);
}

/* ------------------------------------------------------------ JSON */

/* Number members named names[i] with values[i]; 0 on success. */
static int add_numbers(cJSON *obj, const char *const *names,
                       const double *values, size_t n) {
  size_t i;
  for (i = 0; i < n; i++)
    if (cJSON_AddNumberToObject(obj, names[i], values[i]) == NULL)
      return -1;
  return 0;
}

static int add_history(cJSON *root, const run_result *res) {
  static const char *const names[] = {
      "N",           "a",           "W",           "W_removed",
      "p_max",       "wall_s",      "a_err_time",  "W_err_time",
      "W_removed_err_time",         "p_max_err_time",
      "a_err_mesh",  "W_err_mesh",  "W_removed_err_mesh", "p_max_err_mesh"};
  cJSON *arr = cJSON_AddArrayToObject(root, "history");
  size_t k;
  if (arr == NULL)
    return -1;
  for (k = 0; k < res->n_history; k++) {
    const run_record *h = &res->history[k];
    const double values[] = {
        h->N,           h->a,           h->W,           h->W_removed,
        h->p_max,       h->wall_s,      h->err_time[0], h->err_time[1],
        h->err_time[2], h->err_time[3], h->err_mesh[0], h->err_mesh[1],
        h->err_mesh[2], h->err_mesh[3]};
    cJSON *item = cJSON_CreateObject();
    if (item == NULL)
      return -1;
    if (!cJSON_AddItemToArray(arr, item)) {
      cJSON_Delete(item);
      return -1;
    }
    if (add_numbers(item, names, values, sizeof values / sizeof values[0]))
      return -1;
  }
  return 0;
}

static cJSON *summary_json(const case_file *cf, const run_result *res) {
  static const char *const names[] = {
      "nodes", "a0",           "a0_discrete", "c_star", "a_inf", "W_inf",
      "W_removed_inf", "steps", "rejected_steps", "N_steady"};
  const double values[] = {res->nodes,  res->a0,    res->a0_discrete,
                           res->c_star, res->a_inf, res->W_inf,
                           res->W_removed_inf, (double)res->steps,
                           (double)res->rejections, res->N_steady};
  cJSON *root = cJSON_CreateObject();
  if (root == NULL ||
      cJSON_AddStringToObject(root, "case", cf->name) == NULL ||
      cJSON_AddStringToObject(root, "units",
                              case_file_units_name(cf->units)) == NULL ||
      add_numbers(root, names, values, sizeof values / sizeof values[0]) ||
      add_history(root, res) != 0) {
    cJSON_Delete(root);
    return NULL;
  }
  return root;
}

static int write_text(const char *path, const char *text, char *err,
                      size_t errlen) {
  int to_stdout = strcmp(path, "-") == 0, bad;
  FILE *fp = to_stdout ? stdout : fopen(path, "w");
  if (fp == NULL) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return -1;
  }
  fputs(text, fp);
  fputc('\n', fp);
  bad = to_stdout ? fflush(fp) != 0 || ferror(fp) : ferror(fp);
  if (!to_stdout && fclose(fp) != 0)
    bad = 1;
  if (bad) {
    snprintf(err, errlen, "%s: write error", path);
    return -1;
  }
  return 0;
}

int run_write_json(const case_file *cf, const run_result *res,
                   const char *path, char *err, size_t errlen) {
  cJSON *root = summary_json(cf, res);
  char *text = root != NULL ? cJSON_Print(root) : NULL;
  int rc = -1;
  if (text == NULL)
    snprintf(err, errlen, "out of memory building the JSON summary");
  else
    rc = write_text(path, text, err, errlen);
  cJSON_free(text);
  cJSON_Delete(root);
  return rc;
}
