#define _POSIX_C_SOURCE 200809L /* fork, pipe, getrusage */
/*
 * work_precision: error against run time of fw_advance on the paper's four
 * cases, next to the paper's dN = 1 scheme and fixed blocks of dN = 100
 * cycles, and on the Hertz cylinder and two extreme partial slips, with run time also in units of one dgesv of the contact system's
 * size timed in the same run (issue 4, item 4).
 *
 *   work_precision OUTDIR            the full benchmark (about 10 minutes)
 *   work_precision --smoke OUTDIR    the same code on a small grid (n = 50,
 *                                    two tolerances, N to 1e4; seconds)
 *
 * Creates OUTDIR if needed, writes OUTDIR/work-precision.md and the plot
 * data (wp_report.c). Exit status 1 if a file could not be written or an
 * adaptive run failed (the failure is in the report). Run with
 * OPENBLAS_NUM_THREADS=1.
 */
#include "work_precision.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "dgesv_clock.h"
#include "fretwear.h"

const double wp_rep_N[WP_NREP] = {1e3, 1e4, 1e5, 1e6};

/* The paper's example (Q_bar = 0.310e-5, gamma = 0) first: the targets.
 * Q* / (mu P) = 1 - Q_bar / P_bar. */
#define WP_P_BAR 0.631e-5
const wp_case wp_cases[] = {
    {"g0_q310", "Q_bar = 0.310e-5, gamma = 0 (the paper's example)", 0.310e-5,
     0.0, 0.002, 1},
    {"g0_q0788", "Q_bar = 0.788e-6, gamma = 0", 0.788e-6, 0.0, 0.002, 1},
    {"g05_q310", "Q_bar = 0.310e-5, gamma = 0.5", 0.310e-5, 0.5, 0.002, 1},
    {"g05_q0788", "Q_bar = 0.788e-6, gamma = 0.5", 0.788e-6, 0.5, 0.002, 1},
    {"hertz", "the Hertz cylinder (d_bar = 0), Q_bar = 0.310e-5, gamma = 0",
     0.310e-5, 0.0, 0.0, 0},
    {"qr0.999999", "Q*/(mu P) = 0.999999 (a thin stick zone), gamma = 0",
     1e-6 * WP_P_BAR, 0.0, 0.002, 0},
    {"qr1e-3", "Q*/(mu P) = 1e-3 (a thin slip zone), gamma = 0",
     (1 - 1e-3) * WP_P_BAR, 0.0, 0.002, 0},
};
const int wp_ncases = sizeof wp_cases / sizeof wp_cases[0];

/* The constants the cases share (examples/paper_*.ini). */
static const struct { fw_param key; double value; } COMMON[] = {
    {FW_P_BAR, WP_P_BAR}, {FW_KW_BAR, 0.0495}, {FW_KAPPA_BAR, 1.1},
    {FW_KT_BAR, 0.57}};

static const wp_config FULL = {
    .smoke = 0, .ncases = 7,
    .nodes = {50, 100, 200, 400, 800}, .nnodes = 5,
    .rtol = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}, .nrtol = 5,
    .ref_nodes = {200, 400, 800}, .rtol_ref = 1e-5,
    .cut_n = 800, .cut_rtol = 1e-4,
    .mesh_est_max_n = 200, .mesh_est_min_rtol = 1e-5, .N_max = 1e6,
    .cmp_n = 200, .rtol_time_ref = 1e-7, .cycle_horizon = 1e4, .fixed_dN = 100,
    .mem_nodes = {50, 200, 800, 2000}, .nmem = 4};

static const wp_config SMOKE = {
    .smoke = 1, .ncases = 1,
    .nodes = {50}, .nnodes = 1,
    .rtol = {1e-2, 1e-3}, .nrtol = 2,
    .ref_nodes = {50, 100, 200}, .rtol_ref = 1e-4,
    .cut_n = 1 << 30, .cut_rtol = 0,
    .mesh_est_max_n = 50, .mesh_est_min_rtol = 0, .N_max = 1e4,
    .cmp_n = 50, .rtol_time_ref = 1e-5, .cycle_horizon = 1e3, .fixed_dN = 100,
    .mem_nodes = {50}, .nmem = 1};

/* The dgesv unit: enough solves to be above the clock's noise. */
#define UNIT_REPS 20
#define UNIT_SECONDS 0.02
/* Fixed blocks give up below this (as apps/paper_figures). */
#define FIXED_MIN_DN 1e-3

/* The case, or NULL with fw_case_create's status in *status and its
 * message in msg. */
static fw_case *make_case(int icase, int n, const wp_method *m, char *msg,
                          size_t cap, int *status) {
  fw_params *prm;
  fw_case *c = NULL;
  if ((*status = fw_params_create(FW_UNITS_DIMENSIONLESS, &prm))) return NULL;
  for (size_t i = 0; i < sizeof COMMON / sizeof COMMON[0]; i++)
    fw_params_set(prm, COMMON[i].key, COMMON[i].value);
  fw_params_set(prm, FW_Q_BAR, wp_cases[icase].Q_bar);
  fw_params_set(prm, FW_GAMMA, wp_cases[icase].gamma);
  fw_params_set(prm, FW_D_BAR, wp_cases[icase].d_bar);
  fw_params_set(prm, FW_NODES, n);
  fw_params_set(prm, FW_SCHEME, m->scheme);
  if (m->kind == WP_ADAPTIVE) fw_params_set(prm, FW_RTOL, m->rtol);
  *status = fw_case_create(prm, &c);
  if (*status) snprintf(msg, cap, "%s", fw_params_errmsg(prm));
  fw_params_destroy(prm);
  return c;
}

/* Step the case to N = target by the run's method; *retries counts the
 * blocks a fixed-dN run had to halve. */
static int step_to(fw_case *c, const wp_method *m, double target,
                   double *retries) {
  double N;
  fw_get_cycles(c, &N);
  if (m->kind == WP_ADAPTIVE) return fw_advance(c, target);
  double h = m->kind == WP_CYCLE ? 1.0 : m->dN;
  while (N < target) {
    double dN = fmin(h, target - N);
    int st = m->kind == WP_CYCLE ? fw_step_cycle(c) : fw_step_block(c, dN);
    if ((st == FW_ERR_STEP_REJECTED || st == FW_ERR_NO_CONVERGENCE) &&
        m->kind == WP_FIXED && dN / 2 >= FIXED_MIN_DN) {
      h = dN / 2;
      ++*retries;
      continue;
    }
    if (st) return st;
    h = m->kind == WP_CYCLE ? 1.0 : m->dN;
    fw_get_cycles(c, &N);
  }
  return FW_OK;
}

static double scalar(fw_case *c, fw_scalar key) {
  double v = NAN;
  fw_get_scalar(c, key, &v);
  return v;
}

double wp_max_abs(const double *v, int n) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
  return m;
}

/* Relative error estimates of a, W and p of one kind at the current N. */
static void estimates(fw_case *c, fw_error_kind kind, const double *x,
                      double a, double W, double pmax, double *ea, double *eW,
                      double *ep) {
  double e[WP_NPTS];
  *ea = *eW = *ep = NAN;
  if (!fw_get_scalar_error(c, FW_SCALAR_A, kind, ea)) *ea /= a;
  if (!fw_get_scalar_error(c, FW_SCALAR_W, kind, eW)) *eW /= W;
  if (!fw_get_field_error(c, FW_FIELD_PRESSURE, kind, WP_NPTS, x, e))
    *ep = wp_max_abs(e, WP_NPTS) / pmax;
}

static void dgesv_units(wp_run *r, double weight) {
  r->u_sys += weight * bench_dgesv_seconds(r->m_sys, UNIT_REPS, UNIT_SECONDS);
  r->u_200 += weight * bench_dgesv_seconds(200, UNIT_REPS, UNIT_SECONDS);
}

static void run_one(wp_run *r) {
  fw_case *c =
      make_case(r->icase, r->n, &r->m, r->msg, sizeof r->msg, &r->status);
  if (!c) return;
  size_t count;
  fw_get_nodes(c, 0, NULL, &count); /* unknowns: count - 1 pressures and a */
  r->m_sys = (int)count;
  r->a0 = scalar(c, FW_SCALAR_A0);
  r->a0_disc = scalar(c, FW_SCALAR_A0_DISCRETE);
  r->a_inf = scalar(c, FW_SCALAR_A_INF);
  r->W_inf = scalar(c, FW_SCALAR_W_INF);
  double x[WP_NPTS];
  for (int k = 0; k < WP_NPTS; k++) x[k] = 0.95 * r->a0 * k / (WP_NPTS - 1);
  dgesv_units(r, 0.5);
  double t = 0;
  for (int i = 0; i < WP_NREP && wp_rep_N[i] <= r->m.horizon; i++) {
    double t0 = bench_now();
    r->status = step_to(c, &r->m, wp_rep_N[i], &r->retries);
    t += bench_now() - t0;
    if (r->status) {
      snprintf(r->msg, sizeof r->msg, "%s", fw_case_errmsg(c));
      break;
    }
    r->t[i] = t;
    fw_get_half_width(c, &r->a[i]);
    fw_get_wear_volume(c, &r->W[i]);
    fw_get_pressure(c, WP_NPTS, x, r->p[i]);
    double pmax = wp_max_abs(r->p[i], WP_NPTS);
    estimates(c, FW_ERROR_TIME, x, r->a[i], r->W[i], pmax, &r->et_a[i],
              &r->et_W[i], &r->et_p[i]);
    r->em_a[i] = r->em_W[i] = r->em_p[i] = NAN;
    if (r->m.mesh_est) {
      t0 = bench_now();
      int st = fw_estimate_mesh_error(c);
      r->t_est += bench_now() - t0;
      if (!st)
        estimates(c, FW_ERROR_MESH, x, r->a[i], r->W[i], pmax, &r->em_a[i],
                  &r->em_W[i], &r->em_p[i]);
    }
    r->nrep = i + 1;
  }
  fw_get_cycles(c, &r->N_end);
  r->steps = scalar(c, FW_SCALAR_STEPS);
  if (r->m.kind == WP_ADAPTIVE) r->retries = scalar(c, FW_SCALAR_REJECTED);
  dgesv_units(r, 0.5);
  fw_case_destroy(c);
}

/* ---------------------------------------------------------------- the plan */

static void add(wp_study *s, int cap, int icase, int n, wp_method m) {
  if (s->nruns == cap) return;
  wp_run *r = &s->runs[s->nruns++];
  memset(r, 0, sizeof *r);
  r->icase = icase;
  r->n = n;
  r->m = m;
}

static int in_list(const int *v, int n, int x) {
  for (int i = 0; i < n; i++)
    if (v[i] == x) return 1;
  return 0;
}

static void add_tol(double *tols, int *nt, double rtol) {
  for (int k = 0; k < *nt; k++)
    if (tols[k] == rtol) return;
  tols[(*nt)++] = rtol;
}

/* Every run of the study, in the order they are run. */
static int plan(wp_study *s, int cap) {
  const wp_config *g = s->cfg;
  for (int ic = 0; ic < g->ncases; ic++) {
    int nodes[2 * WP_MAXLIST], nn = 0;
    for (int i = 0; i < g->nnodes; i++) nodes[nn++] = g->nodes[i];
    for (int i = 0; i < 3; i++)
      if (!in_list(nodes, nn, g->ref_nodes[i])) nodes[nn++] = g->ref_nodes[i];
    for (int i = 0; i < nn; i++) {
      int n = nodes[i], in_grid = in_list(g->nodes, g->nnodes, n);
      double tols[WP_MAXLIST + 2];
      int nt = 0;
      for (int k = 0; in_grid && k < g->nrtol; k++)
        if (n < g->cut_n || g->rtol[k] >= g->cut_rtol)
          add_tol(tols, &nt, g->rtol[k]);
      if (in_list(g->ref_nodes, 3, n)) add_tol(tols, &nt, g->rtol_ref);
      if (n == g->cmp_n) add_tol(tols, &nt, g->rtol_time_ref);
      for (int k = 0; k < nt; k++) {
        wp_method m = {WP_ADAPTIVE, FW_SCHEME_BDF2, tols[k], 0, g->N_max,
                       in_grid && n <= g->mesh_est_max_n &&
                           tols[k] >= g->mesh_est_min_rtol};
        add(s, cap, ic, n, m);
      }
    }
    wp_method cmp[] = {
        {WP_CYCLE, FW_SCHEME_TRAPEZOID, 0, 1, g->cycle_horizon, 0},
        {WP_FIXED, FW_SCHEME_BDF2, 0, g->fixed_dN, g->N_max, 0},
        {WP_FIXED, FW_SCHEME_TRAPEZOID, 0, g->fixed_dN, g->N_max, 0}};
    for (size_t k = 0; wp_cases[ic].paper && k < sizeof cmp / sizeof cmp[0];
         k++)
      add(s, cap, ic, g->cmp_n, cmp[k]);
  }
  return s->nruns < cap;
}

/* ---------------------------------------------------------------- memory */

static double maxrss_bytes(void) {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * u.ru_maxrss; /* Linux: kilobytes */
}

/* The growth of the max resident set of a child process that builds the
 * paper's example on n elements and runs its first cycles (the work arrays
 * are all touched by then). */
static void measure_memory(wp_mem *out, int n) {
  int fd[2];
  out->n = n;
  out->array_bytes = 4.0 * sizeof(double) * (n + 3.0) * (n + 3.0);
  out->rss_bytes = NAN;
  if (pipe(fd)) return;
  pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    double before = maxrss_bytes(), grown = NAN;
    wp_method m = {WP_ADAPTIVE, FW_SCHEME_BDF2, 1e-3, 0, 10, 0};
    char msg[160];
    int st;
    fw_case *c = make_case(0, n, &m, msg, sizeof msg, &st);
    if (c && !fw_advance(c, m.horizon)) grown = maxrss_bytes() - before;
    fw_case_destroy(c);
    ssize_t ok = write(fd[1], &grown, sizeof grown);
    _exit(ok == (ssize_t)sizeof grown ? 0 : 1);
  }
  close(fd[1]);
  if (pid > 0) {
    if (read(fd[0], &out->rss_bytes, sizeof out->rss_bytes) !=
        (ssize_t)sizeof out->rss_bytes)
      out->rss_bytes = NAN;
    waitpid(pid, NULL, 0);
  }
  close(fd[0]);
}

/* ---------------------------------------------------------------- main */

int main(int argc, char **argv) {
  int smoke = argc == 3 && !strcmp(argv[1], "--smoke");
  if (argc != 2 + smoke) {
    fprintf(stderr, "usage: work_precision [--smoke] OUTDIR\n");
    return 2;
  }
  const char *outdir = argv[1 + smoke];
  mkdir(outdir, 0777); /* may exist; the probe below reports a problem */
  char path[1024];
  snprintf(path, sizeof path, "%s/work-precision.md", outdir);
  FILE *probe = fopen(path, "w");
  if (!probe) {
    fprintf(stderr, "work_precision: cannot write %s\n", path);
    return 1;
  }
  fclose(probe);
  const char *threads = getenv("OPENBLAS_NUM_THREADS");
  wp_study s = {.cfg = smoke ? &SMOKE : &FULL,
                .blas_threads = threads ? threads : "unset"};
  double t0 = bench_now();
  bench_dgesv_seconds(8, 1, 0); /* OpenBLAS's buffers: before the probes */
  for (int i = 0; i < s.cfg->nmem; i++)
    measure_memory(&s.mem[i], s.cfg->mem_nodes[i]);
  enum { CAP = 256 };
  s.runs = malloc(CAP * sizeof *s.runs);
  if (!s.runs || !plan(&s, CAP)) {
    fprintf(stderr, "work_precision: the plan does not fit %d runs\n", CAP);
    return 1;
  }
  int failed = 0;
  for (int i = 0; i < s.nruns; i++) {
    wp_run *r = &s.runs[i];
    run_one(r);
    /* a mesh too coarse for the case is refused, not failed */
    failed |= r->status && r->status != FW_ERR_MESH &&
              r->m.kind == WP_ADAPTIVE;
    fprintf(stderr, "[%3d/%d %6.0f s] %-9s n=%-4d kind=%d scheme=%d rtol=%-6g"
            " N=%-8g %.2f s%s%s\n", i + 1, s.nruns, bench_now() - t0,
            wp_cases[r->icase].name, r->n, r->m.kind, r->m.scheme, r->m.rtol,
            r->N_end, r->nrep ? r->t[r->nrep - 1] : 0.0,
            r->status ? ": " : "", r->status ? r->msg : "");
  }
  s.wall_seconds = bench_now() - t0;
  int bad = wp_report(&s, outdir);
  free(s.runs);
  return bad || failed;
}
