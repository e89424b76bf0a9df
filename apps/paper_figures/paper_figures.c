/*
 * paper_figures: the paper's section 7 example, rerun with fretwear, and the
 * numbers behind the claims of its sections 5 and 7 (issue 6).
 *
 *   paper_figures [--nodes N] OUTDIR
 *       data files for docs/figures (profiles, histories, stresses, the
 *       asymptotic state, vars.gp for gnuplot) and OUTDIR/numbers.md.
 *   paper_figures [--nodes N] --check EXPECTED
 *       reruns every number of the table (default N = 100) and compares it
 *       with EXPECTED (key value tolerance); exit status 1 on any mismatch.
 *   paper_figures --write-expected EXPECTED
 *       runs at n = 200 (the report's values) and n = 100, writes the n = 200
 *       values with the tolerance max(2 |v100 - v200|, floor).
 *
 * The case set-up (CASES, the stepping policy, the sample grids) exists only
 * here; all three modes use it. Everything is in the paper's dimensionless
 * units (6.1). mu = 0.5 (the paper does not give it; it only enters sigma_xx).
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <fretwear.h>

/* ---------------------------------------------------------------- cases */

#define P_BAR 0.631e-5
#define KW_BAR 0.0495
#define D_BAR 0.002
#define KAPPA_BAR 1.1
#define KT_BAR 0.57
#define MU 0.5
#define N_END 1e6
#define DN_RATIO 0.02
#define MIN_DN 1e-3

typedef struct {
  const char *name;  /* file names and keys */
  const char *label; /* human-readable */
  double gamma, Q_bar, Kw_bar;
} case_def;

/* The paper's four cases first, then the two extra runs for the claims. */
enum { G0_Q0788, G0_Q310, G05_Q0788, G05_Q310, G025_Q310, G0_Q310_KW2, NCASES };
#define NPAPER 4
static const case_def CASES[NCASES] = {
    {"g0_q0788", "gamma = 0, Q_bar = 0.788e-6", 0.0, 0.788e-6, KW_BAR},
    {"g0_q310", "gamma = 0, Q_bar = 0.310e-5", 0.0, 0.310e-5, KW_BAR},
    {"g05_q0788", "gamma = 0.5, Q_bar = 0.788e-6", 0.5, 0.788e-6, KW_BAR},
    {"g05_q310", "gamma = 0.5, Q_bar = 0.310e-5", 0.5, 0.310e-5, KW_BAR},
    {"g025_q310", "gamma = 0.25, Q_bar = 0.310e-5 (extra)", 0.25, 0.310e-5,
     KW_BAR},
    {"g0_q310_kw2", "gamma = 0, Q_bar = 0.310e-5, Kw_bar = 0.099 (extra)", 0.0,
     0.310e-5, 2.0 * KW_BAR},
};

/* Profiles, stresses and the point values of the claims are taken at these N
 * (the stepping lands on each exactly). */
#define NPROF 6
static const double PROF_N[NPROF] = {0, 1e3, 1e4, 3e4, 1e5, 1e6};
static const char *const PROF_LABEL[NPROF] = {"0",     "1e3", "1e4",
                                              "3e4",   "1e5", "1e6"};

/* Sample grids. */
#define NGRID_P 801    /* profiles on [-a_inf, a_inf] */
#define NGRID_S 1201   /* sigma_xx on [-1.5 a_inf, 1.5 a_inf] */
#define NGRID_ARG 4001 /* argmax searches */

/* ---------------------------------------------------------------- results */

typedef struct {
  const case_def *def;
  int nodes;
  double a0, a0d, cs, ainf, Winf, Wrinf;
  size_t nh, caph;
  double *hN, *ha, *hWr, *hW; /* after every accepted block, N = 0 first */
  int steps, rejections;
  /* at PROF_N */
  double a[NPROF], Wr[NPROF], W[NPROF], p0[NPROF], S[NPROF], xiw[NPROF],
      wmax[NPROF], wslope[NPROF], xsig[NPROF], sigmax[NPROF], pmax[NPROF];
  double xiw_inf, wslope_inf, wmax_inf;
  double N1;       /* cycles to come within 1 % of a_inf - a(0) */
  double *sig_end; /* sigma_xx(x, 1e6) on the comparison grid */
  double *sig_inf; /* sigma_inf on the comparison grid */
  double *xcmp;
  size_t ncmp;
} case_run;

static void die(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("paper_figures: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(2);
}

static void *xmalloc(size_t n) {
  void *p = malloc(n ? n : 1);
  if (!p)
    die("out of memory");
  return p;
}

#define FW(call, c)                                                            \
  do {                                                                         \
    int st_ = (call);                                                          \
    if (st_ != FW_OK)                                                          \
      die("%s: %s (%s)", #call, fw_strerror(st_), (c) ? fw_case_errmsg(c) : ""); \
  } while (0)

static double scalar(fw_case *c, fw_scalar k) {
  double v;
  FW(fw_get_scalar(c, k, &v), c);
  return v;
}

/* ---------------------------------------------------------------- grids */

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Sort and drop near-duplicates (relative to scale). Returns the new count. */
static size_t sort_unique(double *x, size_t n, double scale) {
  size_t k = 0;
  qsort(x, n, sizeof *x, cmp_double);
  for (size_t i = 0; i < n; i++)
    if (k == 0 || x[i] - x[k - 1] > 1e-12 * scale)
      x[k++] = x[i];
  return k;
}

static void linspace(double *x, size_t n, double lo, double hi) {
  for (size_t i = 0; i < n; i++)
    x[i] = lo + (hi - lo) * (double)i / (double)(n - 1);
}

/* Uniform grid on [lo, hi] plus the current mesh nodes and their mirror
 * images inside it. *n receives the count; the caller frees. */
static double *grid_with_nodes(fw_case *c, size_t nuni, double lo, double hi,
                               size_t *n) {
  size_t nn;
  FW(fw_get_nodes(c, 0, NULL, &nn), c);
  double *x = xmalloc((nuni + 2 * nn) * sizeof *x);
  double *nodes = xmalloc(nn * sizeof *nodes);
  FW(fw_get_nodes(c, nn, nodes, &nn), c);
  linspace(x, nuni, lo, hi);
  size_t k = nuni;
  for (size_t i = 0; i < nn; i++) {
    if (nodes[i] >= lo && nodes[i] <= hi)
      x[k++] = nodes[i];
    if (-nodes[i] >= lo && -nodes[i] <= hi)
      x[k++] = -nodes[i];
  }
  free(nodes);
  *n = sort_unique(x, k, hi - lo);
  return x;
}

/* A grid for the asymptotic fields on [lo, hi] that avoids x = +-c* (p_inf
 * and sigma_inf are unbounded there) and clusters geometrically towards it
 * from both sides. */
static double *grid_asymptotic(double cs, size_t nuni, double lo, double hi,
                               size_t *n) {
  const int nclust = 25; /* c* (1 -+ 10^-k), k = 1.5 .. 7.5 */
  double *x = xmalloc((nuni + 4 * (size_t)nclust) * sizeof *x);
  size_t k = 0;
  linspace(x, nuni, lo, hi);
  for (size_t i = 0; i < nuni; i++)
    if (fabs(fabs(x[i]) - cs) > 1e-9 * cs)
      x[k++] = x[i];
  for (int j = 0; j < nclust; j++) {
    double t = pow(10.0, -1.5 - 0.25 * j);
    double pts[4] = {cs * (1 - t), cs * (1 + t), -cs * (1 - t), -cs * (1 + t)};
    for (int m = 0; m < 4; m++)
      if (pts[m] >= lo && pts[m] <= hi)
        x[k++] = pts[m];
  }
  *n = sort_unique(x, k, hi - lo);
  return x;
}

/* ---------------------------------------------------------------- output */

static FILE *open_out(const char *dir, const char *stem, const char *name) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s%s.dat", dir, stem, name);
  FILE *f = fopen(path, "w");
  if (!f)
    die("cannot write %s (does the directory exist?)", path);
  return f;
}

/* ---------------------------------------------------------------- one case */

static fw_case *make_case(const case_def *d, int nodes) {
  fw_params *prm;
  fw_case *c;
  if (fw_params_create(FW_UNITS_DIMENSIONLESS, &prm) != FW_OK)
    die("fw_params_create failed");
  const struct {
    fw_param k;
    double v;
  } set[] = {{FW_P_BAR, P_BAR},        {FW_Q_BAR, d->Q_bar},
             {FW_KW_BAR, d->Kw_bar},   {FW_D_BAR, D_BAR},
             {FW_GAMMA, d->gamma},     {FW_KAPPA_BAR, KAPPA_BAR},
             {FW_KT_BAR, KT_BAR},      {FW_MU, MU},
             {FW_NODES, (double)nodes}, {FW_SCHEME, FW_SCHEME_BDF2}};
  for (size_t i = 0; i < sizeof set / sizeof set[0]; i++)
    if (fw_params_set(prm, set[i].k, set[i].v) != FW_OK)
      die("%s: %s", d->name, fw_params_errmsg(prm));
  if (fw_case_create(prm, &c) != FW_OK)
    die("%s: %s", d->name, fw_params_errmsg(prm));
  fw_params_destroy(prm);
  return c;
}

static void record(case_run *r, fw_case *c) {
  if (r->nh == r->caph) {
    r->caph = r->caph ? 2 * r->caph : 1024;
    r->hN = realloc(r->hN, r->caph * sizeof *r->hN);
    r->ha = realloc(r->ha, r->caph * sizeof *r->ha);
    r->hWr = realloc(r->hWr, r->caph * sizeof *r->hWr);
    r->hW = realloc(r->hW, r->caph * sizeof *r->hW);
    if (!r->hN || !r->ha || !r->hWr || !r->hW)
      die("out of memory");
  }
  r->hN[r->nh] = scalar(c, FW_SCALAR_N);
  r->ha[r->nh] = scalar(c, FW_SCALAR_A);
  r->hWr[r->nh] = scalar(c, FW_SCALAR_W_REMOVED);
  r->hW[r->nh] = scalar(c, FW_SCALAR_W);
  r->nh++;
}

/* Blocks dN = max(1, 0.02 N), at most twice the last accepted block, never
 * past target, halved while refused (the README's and the CLI's policy). */
static void step_to(case_run *r, fw_case *c, double target, double *dN_last) {
  double N = scalar(c, FW_SCALAR_N);
  while (N < target) {
    double dN = fmax(1.0, DN_RATIO * N);
    dN = fmin(dN, fmin(target - N, 2.0 * *dN_last));
    for (;;) {
      int st = fw_step_block(c, dN);
      if (st == FW_OK)
        break;
      if (st != FW_ERR_STEP_REJECTED && st != FW_ERR_NO_CONVERGENCE)
        die("%s: fw_step_block: %s", r->def->name, fw_case_errmsg(c));
      r->rejections++;
      dN *= 0.5;
      if (dN < MIN_DN)
        die("%s: blocks refused down to %g cycles at N = %g", r->def->name,
            dN, N);
    }
    r->steps++;
    *dN_last = dN;
    N = scalar(c, FW_SCALAR_N);
    record(r, c);
  }
}

/* Point values of the claims at the current N (index k of PROF_N). */
static void measure(case_run *r, fw_case *c, int k) {
  double a = scalar(c, FW_SCALAR_A), cs = r->cs;
  r->a[k] = a;
  r->Wr[k] = scalar(c, FW_SCALAR_W_REMOVED);
  r->W[k] = scalar(c, FW_SCALAR_W);
  r->pmax[k] = scalar(c, FW_SCALAR_P_MAX);
  double x0 = 0.0;
  FW(fw_get_pressure(c, 1, &x0, &r->p0[k]), c);

  /* Slip-zone load share: 2 int_{c*}^{a} p dx / P_bar. p is piecewise
   * linear between the nodes, so the trapezoid rule over the nodes (and c*)
   * is exact. */
  size_t n;
  double *x = grid_with_nodes(c, 3, cs, a, &n);
  double *p = xmalloc(n * sizeof *p);
  FW(fw_get_pressure(c, n, x, p), c);
  double S = 0;
  for (size_t i = 1; i < n; i++)
    S += 0.5 * (p[i] + p[i - 1]) * (x[i] - x[i - 1]);
  r->S[k] = S / (0.5 * P_BAR);
  free(x);
  free(p);

  /* Wear: where its maximum sits in the slip zone, xi = (x - c*)/(a - c*),
   * and the secant slope over the first 2 % of the asymptotic slip zone. */
  if (k == 0) {
    r->xiw[k] = NAN;
    r->wmax[k] = 0;
    r->wslope[k] = 0;
  } else {
    x = grid_with_nodes(c, NGRID_ARG, cs, a, &n);
    double *w = xmalloc(n * sizeof *w);
    FW(fw_get_wear(c, n, x, w), c);
    size_t im = 0;
    for (size_t i = 1; i < n; i++)
      if (w[i] > w[im])
        im = i;
    r->xiw[k] = (x[im] - cs) / (a - cs);
    r->wmax[k] = w[im];
    free(x);
    free(w);
    double h = 0.02 * (r->ainf - cs), xh = cs + h, wh, wc;
    FW(fw_get_wear(c, 1, &xh, &wh), c);
    FW(fw_get_wear(c, 1, &cs, &wc), c);
    r->wslope[k] = (wh - wc) / h;
  }

  /* Largest tensile sigma_xx over [-1.5 a_inf, 0] (Q* acts towards +x, so
   * the tension is on the left). */
  x = grid_with_nodes(c, NGRID_ARG, -1.5 * r->ainf, 0.0, &n);
  double *s = xmalloc(n * sizeof *s);
  FW(fw_get_sigma_xx(c, n, x, s), c);
  size_t im = 0;
  for (size_t i = 1; i < n; i++)
    if (s[i] > s[im])
      im = i;
  r->xsig[k] = x[im];
  r->sigmax[k] = s[im];
  free(x);
  free(s);

  if (k == NPROF - 1)
    FW(fw_get_sigma_xx(c, r->ncmp, r->xcmp, r->sig_end), c);
}

static void write_profiles(case_run *r, fw_case *c, FILE *fp, FILE *fs,
                           int k) {
  size_t n;
  double *x = grid_with_nodes(c, NGRID_P, -r->ainf, r->ainf, &n);
  double *p = xmalloc(n * sizeof *p), *w = xmalloc(n * sizeof *w);
  FW(fw_get_pressure(c, n, x, p), c);
  FW(fw_get_wear(c, n, x, w), c);
  fprintf(fp, "%s# N = %s  a(N) = %.9g\n# x p w\n", k ? "\n\n" : "",
          PROF_LABEL[k], r->a[k]);
  for (size_t i = 0; i < n; i++)
    fprintf(fp, "%.10e %.10e %.10e\n", x[i], p[i], w[i]);
  free(x);
  free(p);
  free(w);

  x = grid_with_nodes(c, NGRID_S, -1.5 * r->ainf, 1.5 * r->ainf, &n);
  double *s = xmalloc(n * sizeof *s);
  FW(fw_get_sigma_xx(c, n, x, s), c);
  fprintf(fs, "%s# N = %s\n# x sigma_xx\n", k ? "\n\n" : "", PROF_LABEL[k]);
  for (size_t i = 0; i < n; i++)
    fprintf(fs, "%.10e %.10e\n", x[i], s[i]);
  free(x);
  free(s);
}

/* The asymptotic fields: files (when dir is given) and the wear numbers. */
static void asymptotic(case_run *r, fw_case *c, const char *dir) {
  size_t n;
  double cs = r->cs, ai = r->ainf;
  /* wear maximum and slope of w_inf on (c*, a_inf] */
  double *x = xmalloc(NGRID_ARG * sizeof *x), *w = xmalloc(NGRID_ARG * sizeof *w);
  linspace(x, NGRID_ARG, cs, ai);
  x[0] = cs * (1 + 1e-12);
  FW(fw_get_asymptotic_field(c, FW_FIELD_WEAR, NGRID_ARG, x, w), c);
  size_t im = 0;
  for (size_t i = 1; i < NGRID_ARG; i++)
    if (w[i] > w[im])
      im = i;
  r->xiw_inf = (x[im] - cs) / (ai - cs);
  r->wmax_inf = w[im];
  double xh = cs + 0.02 * (ai - cs), wh;
  FW(fw_get_asymptotic_field(c, FW_FIELD_WEAR, 1, &xh, &wh), c);
  r->wslope_inf = wh / (0.02 * (ai - cs)); /* w_inf(c*) = 0 */
  free(x);
  free(w);

  FW(fw_get_asymptotic_field(c, FW_FIELD_SIGMA_XX, r->ncmp, r->xcmp,
                             r->sig_inf),
     c);
  if (!dir)
    return;

  x = grid_asymptotic(cs, NGRID_P, -ai, ai, &n);
  double *p = xmalloc(n * sizeof *p);
  w = xmalloc(n * sizeof *w);
  FW(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, n, x, p), c);
  FW(fw_get_asymptotic_field(c, FW_FIELD_WEAR, n, x, w), c);
  FILE *f = open_out(dir, "asymptotic_", r->def->name);
  fprintf(f, "# N -> infinity: x p_inf w_inf (x = +-c* left out: p_inf is "
             "unbounded there); blank line at +-c*\n");
  for (size_t i = 0; i < n; i++) {
    if (i > 0 && (x[i - 1] < -cs) != (x[i] < -cs))
      fputc('\n', f);
    if (i > 0 && (x[i - 1] < cs) != (x[i] < cs))
      fputc('\n', f);
    fprintf(f, "%.10e %.10e %.10e\n", x[i], p[i], w[i]);
  }
  fclose(f);
  free(x);
  free(p);
  free(w);

  x = grid_asymptotic(cs, NGRID_S, -1.5 * ai, 1.5 * ai, &n);
  double *s = xmalloc(n * sizeof *s);
  FW(fw_get_asymptotic_field(c, FW_FIELD_SIGMA_XX, n, x, s), c);
  f = open_out(dir, "sigma_inf_", r->def->name);
  fprintf(f, "# N -> infinity: x sigma_inf (5.6); blank line at the "
             "discontinuities x = +-c*\n");
  for (size_t i = 0; i < n; i++) {
    if (i > 0 && (x[i - 1] < -cs) != (x[i] < -cs))
      fputc('\n', f);
    if (i > 0 && (x[i - 1] < cs) != (x[i] < cs))
      fputc('\n', f);
    fprintf(f, "%.10e %.10e\n", x[i], s[i]);
  }
  fclose(f);
  free(x);
  free(s);
}

/* Cycles to come within 1 % of a_inf - a(0): linear interpolation between
 * the two recorded blocks that bracket the threshold (blocks are 2 % of N). */
static double cycles_to_1pc(const case_run *r) {
  double thr = r->a0 + 0.99 * (r->ainf - r->a0);
  for (size_t i = 1; i < r->nh; i++)
    if (r->ha[i] >= thr) {
      double t = (thr - r->ha[i - 1]) / (r->ha[i] - r->ha[i - 1]);
      return r->hN[i - 1] + t * (r->hN[i] - r->hN[i - 1]);
    }
  return NAN; /* not reached by N = 1e6 */
}

static void run_case(case_run *r, const case_def *d, int nodes,
                     const double *xcmp, size_t ncmp, const char *dir) {
  memset(r, 0, sizeof *r);
  r->def = d;
  r->nodes = nodes;
  fw_case *c = make_case(d, nodes);
  r->a0 = scalar(c, FW_SCALAR_A0);
  r->a0d = scalar(c, FW_SCALAR_A0_DISCRETE);
  r->cs = scalar(c, FW_SCALAR_C_STAR);
  r->ainf = scalar(c, FW_SCALAR_A_INF);
  r->Winf = scalar(c, FW_SCALAR_W_INF);
  r->Wrinf = scalar(c, FW_SCALAR_W_REMOVED_INF);
  r->ncmp = ncmp;
  r->xcmp = xmalloc(ncmp * sizeof *r->xcmp);
  memcpy(r->xcmp, xcmp, ncmp * sizeof *xcmp);
  r->sig_end = xmalloc(ncmp * sizeof *r->sig_end);
  r->sig_inf = xmalloc(ncmp * sizeof *r->sig_inf);

  FILE *fp = NULL, *fs = NULL;
  if (dir) {
    fp = open_out(dir, "profiles_", d->name);
    fs = open_out(dir, "sigma_", d->name);
  }
  record(r, c);
  double dN_last = HUGE_VAL;
  for (int k = 0; k < NPROF; k++) {
    step_to(r, c, PROF_N[k], &dN_last);
    measure(r, c, k);
    if (dir)
      write_profiles(r, c, fp, fs, k);
  }
  asymptotic(r, c, dir);
  r->N1 = cycles_to_1pc(r);
  if (dir) {
    fclose(fp);
    fclose(fs);
    FILE *f = open_out(dir, "history_", d->name);
    fprintf(f, "# %s, n = %d: after every accepted block\n# N a(N) "
               "(1-gamma)W(N) W(N)\n# N = 0: %.10e %.10e %.10e\n",
            d->label, nodes, r->ha[0], r->hWr[0], r->hW[0]);
    for (size_t i = 1; i < r->nh; i++)
      fprintf(f, "%.10e %.10e %.10e %.10e\n", r->hN[i], r->ha[i], r->hWr[i],
              r->hW[i]);
    fclose(f);
  }
  fw_case_destroy(c);
}

static void free_run(case_run *r) {
  free(r->hN);
  free(r->ha);
  free(r->hWr);
  free(r->hW);
  free(r->sig_end);
  free(r->sig_inf);
  free(r->xcmp);
}

/* ---------------------------------------------------------------- claims */

/* Grid on which sigma_xx(x, 1e6) of two runs with the same Q_bar (hence the
 * same a_inf and c*) and sigma_inf are compared: [-1.5 a_inf, 1.5 a_inf]
 * without the 5 % of a_inf - c* around +-c*, where sigma_inf is unbounded. */
static double *comparison_grid(const case_def *d, size_t *n) {
  fw_case *c = make_case(d, 40); /* closed forms only */
  double cs = scalar(c, FW_SCALAR_C_STAR), ai = scalar(c, FW_SCALAR_A_INF);
  fw_case_destroy(c);
  double *x = xmalloc(NGRID_S * sizeof *x);
  linspace(x, NGRID_S, -1.5 * ai, 1.5 * ai);
  size_t k = 0;
  for (size_t i = 0; i < NGRID_S; i++)
    if (fabs(fabs(x[i]) - cs) > 0.05 * (ai - cs))
      x[k++] = x[i];
  *n = k;
  return x;
}

/* max |s1 - s2| / max |s2| over the comparison grid */
static double rel_maxdiff(const case_run *r1, const double *s1,
                          const double *s2) {
  double num = 0, den = 0;
  for (size_t i = 0; i < r1->ncmp; i++) {
    num = fmax(num, fabs(s1[i] - s2[i]));
    den = fmax(den, fabs(s2[i]));
  }
  return num / den;
}

typedef struct {
  case_run run[NCASES];
  int nodes;
  /* derived numbers of the claims */
  double sig_g_diff[2];   /* sigma(1e6): gamma 0.5 vs 0, per Q (0788, 310) */
  double sig_inf_diff[4]; /* sigma(1e6) vs sigma_inf, paper cases */
  int verdict[16]; /* 1 confirmed, 0 contradicted */
} study;

enum {
  CL_GAMMA0_FASTER,
  CL_GAMMA_MORE_CYCLES,
  CL_KW_SHORTER,
  CL_THIRD_BODY_ASYM,
  CL_QSTAR_LARGER,
  CL_PRESSURE_MOVES,
  CL_WEAR_MIDDLE,
  CL_WEAR_SLOPE,
  CL_SIGMA_MOVES,
  CL_THIRD_BODY_MORE_WEAR,
  CL_APPROACH,
  NCLAIMS
};
static const char *const CLAIM_KEY[NCLAIMS] = {
    "gamma0_faster", "gamma_more_cycles", "kw_shorter",   "third_body_asym",
    "qstar_larger",  "pressure_moves",    "wear_middle",  "wear_slope",
    "sigma_moves",   "third_body_more_wear", "approach"};

static int increasing(const double *v, int from, int to) {
  for (int k = from + 1; k <= to; k++)
    if (!(v[k] > v[k - 1]))
      return 0;
  return 1;
}

static void eval_claims(study *s) {
  case_run *R = s->run;
  int *v = s->verdict;
  /* 1. running-in faster with gamma = 0 (both Q) */
  v[CL_GAMMA0_FASTER] = R[G0_Q0788].N1 < R[G05_Q0788].N1 &&
                        R[G0_Q310].N1 < R[G05_Q310].N1;
  /* 2. gamma 0 < 0.25 < 0.5: more cycles */
  v[CL_GAMMA_MORE_CYCLES] =
      R[G0_Q310].N1 < R[G025_Q310].N1 && R[G025_Q310].N1 < R[G05_Q310].N1;
  /* 3. doubled K_w: shorter running-in */
  v[CL_KW_SHORTER] = R[G0_Q310_KW2].N1 < R[G0_Q310].N1;
  /* 4. asymptotic stresses and removed volume independent of the third body:
   * the closed forms agree, and at N = 1e6 (steady state for both) the runs
   * with gamma = 0 and 0.5 agree to 1e-6 relative in (1-gamma)W and in
   * sigma_xx (max difference / max |sigma_xx|, away from +-c*). How close
   * sigma_xx(1e6) is to sigma_inf (a question of the mesh) is reported, not
   * part of the verdict. */
  int ok = 1;
  for (int q = 0; q < 2; q++) {
    const case_run *g0 = &R[q ? G0_Q310 : G0_Q0788],
                   *g5 = &R[q ? G05_Q310 : G05_Q0788];
    ok &= g0->ainf == g5->ainf && g0->Wrinf == g5->Wrinf;
    ok &= fabs(g5->Wr[NPROF - 1] / g0->Wr[NPROF - 1] - 1) < 1e-6;
    s->sig_g_diff[q] = rel_maxdiff(g0, g5->sig_end, g0->sig_end);
    ok &= s->sig_g_diff[q] < 1e-6;
  }
  for (int i = 0; i < NPAPER; i++)
    s->sig_inf_diff[i] = rel_maxdiff(&R[i], R[i].sig_end, R[i].sig_inf);
  v[CL_THIRD_BODY_ASYM] = ok;
  /* 5. smaller Q_bar (larger Q*): larger a and removed volume at every N > 0
   * of PROF_N and in the limit */
  ok = R[G0_Q0788].ainf > R[G0_Q310].ainf &&
       R[G0_Q0788].Wrinf > R[G0_Q310].Wrinf;
  for (int g = 0; g < 2; g++)
    for (int k = 1; k < NPROF; k++) {
      const case_run *lo = &R[g ? G05_Q0788 : G0_Q0788],
                     *hi = &R[g ? G05_Q310 : G0_Q310];
      ok &= lo->a[k] > hi->a[k] && lo->Wr[k] > hi->Wr[k];
    }
  v[CL_QSTAR_LARGER] = ok;
  /* 6. pressure rises in the stick zone (p(0, N) increasing) and falls in
   * the slip zones (their share of the load decreasing), all four cases */
  ok = 1;
  for (int i = 0; i < NPAPER; i++) {
    ok &= increasing(R[i].p0, 0, NPROF - 1);
    for (int k = 1; k < NPROF; k++)
      ok &= R[i].S[k] < R[i].S[k - 1];
  }
  v[CL_PRESSURE_MOVES] = ok;
  /* 7. maximum wear in the middle part of the slip zone, away from both of
   * its ends: xi in [0.2, 0.8] at every N > 0 and in the limit, four cases */
  ok = 1;
  for (int i = 0; i < NPAPER; i++) {
    for (int k = 1; k < NPROF; k++)
      ok &= R[i].xiw[k] >= 0.2 && R[i].xiw[k] <= 0.8;
    ok &= R[i].xiw_inf >= 0.2 && R[i].xiw_inf <= 0.8;
  }
  v[CL_WEAR_MIDDLE] = ok;
  /* 8. |w'(c*+)| grows with N (secant over 2 % of the slip zone) */
  ok = 1;
  for (int i = 0; i < NPAPER; i++)
    ok &= increasing(R[i].wslope, 0, NPROF - 1) &&
          R[i].wslope_inf > R[i].wslope[NPROF - 1];
  v[CL_WEAR_SLOPE] = ok;
  /* 9. largest tension at x = -a(0) first (within 1 % of a(0)), at x = -c*
   * at N = 1e6 (within 2 % of a_inf - c*) */
  ok = 1;
  for (int i = 0; i < NPAPER; i++) {
    ok &= fabs(R[i].xsig[0] + R[i].a0) < 0.01 * R[i].a0;
    ok &= fabs(R[i].xsig[NPROF - 1] + R[i].cs) < 0.02 * (R[i].ainf - R[i].cs);
  }
  v[CL_SIGMA_MOVES] = ok;
  /* 10. with a third body the total wear W is larger (at 1e6 and limit) */
  v[CL_THIRD_BODY_MORE_WEAR] =
      R[G05_Q310].W[NPROF - 1] > R[G0_Q310].W[NPROF - 1] &&
      R[G05_Q0788].W[NPROF - 1] > R[G0_Q0788].W[NPROF - 1] &&
      R[G05_Q310].Winf > R[G0_Q310].Winf &&
      R[G05_Q0788].Winf > R[G0_Q0788].Winf;
  /* 11. a(N) and (1-gamma)W(N) grow monotonically towards the closed-form
   * limits: within 1e-3 (a) and 1e-2 (W) at N = 1e6. At steady state a(N)
   * wobbles by up to 2e-13 (4e-11 relative, the tolerance of the a
   * iteration) and W(N), integrated up to a(N), by 3e-21 (4e-13 relative):
   * "monotone" allows 1e-9 relative. */
  ok = 1;
  for (int i = 0; i < NPAPER; i++) {
    const case_run *r = &R[i];
    for (size_t j = 1; j < r->nh; j++)
      ok &= r->ha[j] >= r->ha[j - 1] - 1e-9 * r->ainf &&
            r->hWr[j] >= r->hWr[j - 1] - 1e-9 * r->Wrinf;
    ok &= fabs(r->a[NPROF - 1] / r->ainf - 1) < 1e-3 &&
          fabs(r->Wr[NPROF - 1] / r->Wrinf - 1) < 1e-2;
  }
  v[CL_APPROACH] = ok;
}

static void run_study(study *s, int nodes, const char *dir) {
  s->nodes = nodes;
  for (int i = 0; i < NCASES; i++) {
    size_t ncmp;
    double *xcmp = comparison_grid(&CASES[i], &ncmp);
    run_case(&s->run[i], &CASES[i], nodes, xcmp, ncmp, dir);
    free(xcmp);
  }
  eval_claims(s);
}

static void free_study(study *s) {
  for (int i = 0; i < NCASES; i++)
    free_run(&s->run[i]);
}

/* ---------------------------------------------------------------- registry */

/* Every number of the table as key = value, with a floor for its tolerance:
 * closed forms 1e-9 relative, grid positions one grid step, others 1e-6
 * relative (the discretisation error sets the tolerance above the floor). */
typedef struct {
  char key[80];
  double v, floor;
} entry;

typedef struct {
  entry e[1024];
  int n;
} registry;

static void put(registry *g, double floor, double v, const char *fmt, ...) {
  if (g->n == (int)(sizeof g->e / sizeof g->e[0]))
    die("registry full");
  entry *e = &g->e[g->n++];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(e->key, sizeof e->key, fmt, ap);
  va_end(ap);
  e->v = v;
  e->floor = floor;
}

static void collect(const study *s, registry *g) {
  g->n = 0;
  for (int i = 0; i < NCASES; i++) {
    const case_run *r = &s->run[i];
    const char *nm = r->def->name;
    double cf = 1e-9, num = 1e-6;
    double dx_arg = 1.5 * r->ainf / (NGRID_ARG - 1);
    put(g, cf * r->a0, r->a0, "%s.a0", nm);
    put(g, cf * r->cs, r->cs, "%s.c_star", nm);
    put(g, cf * r->ainf, r->ainf, "%s.a_inf", nm);
    put(g, cf * r->Wrinf, r->Wrinf, "%s.Wr_inf", nm);
    put(g, cf * r->Winf, r->Winf, "%s.W_inf", nm);
    put(g, num * r->a0, r->a0d, "%s.a0_discrete", nm);
    put(g, 1e-4 * r->N1, r->N1, "%s.N1pc", nm);
    for (int k = 1; k < NPROF; k++) {
      const char *N = PROF_LABEL[k];
      put(g, num * r->a[k], r->a[k], "%s.a@%s", nm, N);
      put(g, num * r->Wr[k], r->Wr[k], "%s.Wr@%s", nm, N);
    }
    if (i >= NPAPER)
      continue;
    for (int k = 0; k < NPROF; k++) {
      const char *N = PROF_LABEL[k];
      put(g, num * r->p0[k], r->p0[k], "%s.p0@%s", nm, N);
      put(g, num, r->S[k], "%s.slip_load@%s", nm, N);
      put(g, dx_arg, r->xsig[k], "%s.x_sigmax@%s", nm, N);
      if (k > 0) {
        put(g, 1.0 / (NGRID_ARG - 1), r->xiw[k], "%s.xi_wmax@%s", nm, N);
        put(g, num * r->wslope[k], r->wslope[k], "%s.wslope@%s", nm, N);
      }
    }
    put(g, 1.0 / (NGRID_ARG - 1), r->xiw_inf, "%s.xi_wmax@inf", nm);
    put(g, cf * r->wslope_inf, r->wslope_inf, "%s.wslope@inf", nm);
    put(g, 1e-6, s->sig_inf_diff[i], "%s.sigma_vs_inf@1e6", nm);
  }
  for (int q = 0; q < 2; q++)
    put(g, 1e-6, s->sig_g_diff[q], "%s.sigma_gamma_diff@1e6",
        q ? "q310" : "q0788");
  for (int c = 0; c < NCLAIMS; c++)
    put(g, 0.0, (double)s->verdict[c], "claim.%s", CLAIM_KEY[c]);
}

/* ---------------------------------------------------------------- numbers.md */

static const char *yes(int v) { return v ? "**confirmed**" : "**contradicted**"; }

/* A Markdown table of one quantity of the paper's cases at the profile N
 * (N > 0) and in the limit: the array and the limit are members of case_run
 * at the offsets arr and lim; fmt prints one cell. */
static void limit_table(FILE *f, const case_run *R, const char *fmt,
                        size_t arr, size_t lim) {
  fprintf(f, "| case |");
  for (int k = 1; k < NPROF; k++)
    fprintf(f, " N = %s |", PROF_LABEL[k]);
  fprintf(f, " inf |\n|---|");
  for (int k = 1; k <= NPROF; k++)
    fprintf(f, "---:|");
  fprintf(f, "\n");
  for (int i = 0; i < NPAPER; i++) {
    const char *base = (const char *)&R[i];
    const double *v = (const double *)(base + arr);
    fprintf(f, "| %s |", R[i].def->name);
    for (int k = 1; k < NPROF; k++)
      fprintf(f, fmt, v[k]);
    fprintf(f, fmt, *(const double *)(base + lim));
    fprintf(f, "\n");
  }
}

static void write_numbers(const study *s, const char *path) {
  FILE *f = fopen(path, "w");
  if (!f)
    die("cannot write %s", path);
  const case_run *R = s->run;
  fprintf(f, "<!-- Written by apps/paper_figures (target `figures`); do not "
             "edit. -->\n");
  fprintf(f, "# The paper's section 7 example: numbers\n\n");
  fprintf(f, "Dimensionless (6.1): P_bar = 0.631e-5, Kw_bar = 0.0495, d_bar = "
             "0.002, kappa_bar = 1.1, kt_bar = 0.57, mu = 0.5 (not given in "
             "the paper; it only enters sigma_xx), n = %d elements, BDF2 "
             "blocks dN = max(1, 0.02 N) (at most twice the last accepted "
             "block, halved when refused). W is one-sided (over [c*, a]).\n\n",
          s->nodes);
  fprintf(f, "## The cases\n\n");
  fprintf(f, "| case | a(0) | c* | a_inf | (1-gamma)W_inf | cycles to 1 %% "
             "of a_inf - a(0) | a(1e6)/a_inf - 1 | (1-gamma)W(1e6)/((1-gamma)"
             "W_inf) - 1 | blocks (refused) |\n");
  fprintf(f, "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int i = 0; i < NCASES; i++) {
    const case_run *r = &R[i];
    fprintf(f,
            "| %s | %.6g | %.6g | %.6g | %.5g | %.3g | %.2e | %.2e | %d (%d) "
            "|\n",
            r->def->label, r->a0, r->cs, r->ainf, r->Wrinf, r->N1,
            r->a[NPROF - 1] / r->ainf - 1, r->Wr[NPROF - 1] / r->Wrinf - 1,
            r->steps, r->rejections);
  }
  fprintf(f, "\na(0) is the closed form; the discrete contact solver gives "
             "a(0) = %.6g (relative difference %.1e).\n",
          R[G0_Q310].a0d, R[G0_Q310].a0d / R[G0_Q310].a0 - 1);
  fprintf(f, "The cycles to 1 %% are interpolated linearly between the two "
             "blocks that bracket a(N) = a(0) + 0.99 (a_inf - a(0)).\n\n");

  fprintf(f, "## a(N) and (1-gamma)W(N)\n\n| case |");
  for (int k = 1; k < NPROF; k++)
    fprintf(f, " a(%s) |", PROF_LABEL[k]);
  for (int k = 1; k < NPROF; k++)
    fprintf(f, " (1-g)W(%s) |", PROF_LABEL[k]);
  fprintf(f, "\n|---|");
  for (int k = 1; k < 2 * NPROF - 1; k++)
    fprintf(f, "---:|");
  fprintf(f, "\n");
  for (int i = 0; i < NCASES; i++) {
    fprintf(f, "| %s |", R[i].def->label);
    for (int k = 1; k < NPROF; k++)
      fprintf(f, " %.6g |", R[i].a[k]);
    for (int k = 1; k < NPROF; k++)
      fprintf(f, " %.5g |", R[i].Wr[k]);
    fprintf(f, "\n");
  }

  fprintf(f, "\n## The claims\n\n");
  fprintf(f, "### 1. The running-in is faster for gamma = 0: %s\n\n",
          yes(s->verdict[CL_GAMMA0_FASTER]));
  fprintf(f, "| Q_bar | cycles to 1 %%, gamma = 0 | gamma = 0.5 | ratio |\n"
             "|---|---:|---:|---:|\n");
  for (int q = 0; q < 2; q++) {
    const case_run *g0 = &R[q ? G0_Q310 : G0_Q0788],
                   *g5 = &R[q ? G05_Q310 : G05_Q0788];
    fprintf(f, "| %.3g | %.5g | %.5g | %.5f |\n", g0->def->Q_bar, g0->N1,
            g5->N1, g5->N1 / g0->N1);
  }
  fprintf(f, "\n### 2. A larger gamma needs more cycles: %s\n\n",
          yes(s->verdict[CL_GAMMA_MORE_CYCLES]));
  fprintf(f, "Q_bar = 0.31e-5, with the extra run gamma = 0.25:\n\n"
             "| gamma | cycles to 1 %% | times (1 - gamma) |\n|---:|---:|---:|\n");
  {
    const int ids[3] = {G0_Q310, G025_Q310, G05_Q310};
    for (int j = 0; j < 3; j++)
      fprintf(f, "| %.2f | %.5g | %.5g |\n", R[ids[j]].def->gamma,
              R[ids[j]].N1, R[ids[j]].N1 * (1 - R[ids[j]].def->gamma));
  }
  fprintf(f, "\n### 3. A larger K_w shortens the running-in: %s\n\n",
          yes(s->verdict[CL_KW_SHORTER]));
  fprintf(f, "Extra run with Kw_bar doubled (gamma = 0, Q_bar = 0.31e-5): "
             "%.5g cycles against %.5g: ratio 0.5 %+.1e (the exact K_w N "
             "invariance predicts 0.5; the blocks of the two runs are not "
             "exactly scaled copies: dN >= 1 and the stops at the profile "
             "N).\n\n",
          R[G0_Q310_KW2].N1, R[G0_Q310].N1,
          R[G0_Q310_KW2].N1 / R[G0_Q310].N1 - 0.5);

  fprintf(f, "### 4. The asymptotic stresses and removed volume do not depend "
             "on the third body: %s\n\n",
          yes(s->verdict[CL_THIRD_BODY_ASYM]));
  fprintf(f, "| Q_bar | a_inf (gamma 0 / 0.5) | (1-gamma)W_inf (0 / 0.5) | "
             "(1-gamma)W(1e6) gamma = 0 | gamma = 0.5 | max |sigma_xx(1e6; "
             "0.5) - sigma_xx(1e6; 0)| / max |sigma_xx| |\n"
             "|---|---|---|---:|---:|---:|\n");
  for (int q = 0; q < 2; q++) {
    const case_run *g0 = &R[q ? G0_Q310 : G0_Q0788],
                   *g5 = &R[q ? G05_Q310 : G05_Q0788];
    fprintf(f, "| %.3g | %.6g / %.6g | %.5g / %.5g | %.5g | %.5g | %.2e |\n",
            g0->def->Q_bar, g0->ainf, g5->ainf, g0->Wrinf, g5->Wrinf,
            g0->Wr[NPROF - 1], g5->Wr[NPROF - 1], s->sig_g_diff[q]);
  }
  fprintf(f, "\nCriterion: the closed forms agree, and at N = 1e6 the two "
             "runs agree to 1e-6 in (1-gamma)W and in sigma_xx (max "
             "difference / max |sigma_xx| on the grid below).\n");
  fprintf(f, "\nsigma_xx(x, 1e6) against sigma_inf (5.6), max difference / "
             "max |sigma_inf| on [-1.5 a_inf, 1.5 a_inf] without 5 %% of "
             "a_inf - c* around +-c* (not part of the verdict: it measures "
             "the mesh):");
  for (int i = 0; i < NPAPER; i++)
    fprintf(f, " %s %.2e%s", R[i].def->name, s->sig_inf_diff[i],
            i < NPAPER - 1 ? "," : ".\n\n");

  fprintf(f, "### 5. A larger Q* (smaller Q_bar) gives a larger contact and "
             "more wear, at the same N and in the limit: %s\n\n",
          yes(s->verdict[CL_QSTAR_LARGER]));
  fprintf(f, "| gamma | N | a, Q_bar = 0.788e-6 | a, Q_bar = 0.31e-5 | "
             "(1-gamma)W, 0.788e-6 | (1-gamma)W, 0.31e-5 |\n"
             "|---:|---|---:|---:|---:|---:|\n");
  for (int g = 0; g < 2; g++) {
    const case_run *lo = &R[g ? G05_Q0788 : G0_Q0788],
                   *hi = &R[g ? G05_Q310 : G0_Q310];
    for (int k = 1; k < NPROF; k++)
      fprintf(f, "| %.1f | %s | %.6g | %.6g | %.5g | %.5g |\n", lo->def->gamma,
              PROF_LABEL[k], lo->a[k], hi->a[k], lo->Wr[k], hi->Wr[k]);
    fprintf(f, "| %.1f | inf | %.6g | %.6g | %.5g | %.5g |\n", lo->def->gamma,
            lo->ainf, hi->ainf, lo->Wrinf, hi->Wrinf);
  }

  fprintf(f, "\n### 6. The pressure grows in the stick zone and falls in the "
             "slip zones: %s\n\n",
          yes(s->verdict[CL_PRESSURE_MOVES]));
  fprintf(f, "p(0, N) and the share of the load P carried by the slip zones "
             "c* < |x| < a(N) (0 in the limit). The largest nodal pressure "
             "p_max grows as the 1/sqrt singularity at c* forms; its value is "
             "bounded by the mesh (not mesh-convergent).\n\n"
             "| case | quantity |");
  for (int k = 0; k < NPROF; k++)
    fprintf(f, " N = %s |", PROF_LABEL[k]);
  fprintf(f, "\n|---|---|");
  for (int k = 0; k < NPROF; k++)
    fprintf(f, "---:|");
  fprintf(f, "\n");
  for (int i = 0; i < NPAPER; i++) {
    fprintf(f, "| %s | p(0, N) |", R[i].def->name);
    for (int k = 0; k < NPROF; k++)
      fprintf(f, " %.5g |", R[i].p0[k]);
    fprintf(f, "\n| %s | slip-zone load share |", R[i].def->name);
    for (int k = 0; k < NPROF; k++)
      fprintf(f, " %.4f |", R[i].S[k]);
    fprintf(f, "\n| %s | p_max |", R[i].def->name);
    for (int k = 0; k < NPROF; k++)
      fprintf(f, " %.4g |", R[i].pmax[k]);
    fprintf(f, "\n");
  }

  fprintf(f, "\n### 7. The maximum wear is in the middle of the slip zones: "
             "%s\n\n",
          yes(s->verdict[CL_WEAR_MIDDLE]));
  fprintf(f, "Position of max w in the slip zone, xi = (x - c*)/(a(N) - c*) "
             "(0 at c*, 1 at the edge); criterion 0.2 <= xi <= 0.8 (inside, away from "
             "both ends).\n\n");
  limit_table(f, R, " %.3f |", offsetof(case_run, xiw),
              offsetof(case_run, xiw_inf));
  {
    double lo1 = HUGE_VAL, hi1 = -HUGE_VAL, loi = HUGE_VAL, hii = -HUGE_VAL;
    for (int i = 0; i < NPAPER; i++) {
      lo1 = fmin(lo1, R[i].xiw[1]);
      hi1 = fmax(hi1, R[i].xiw[1]);
      loi = fmin(loi, R[i].xiw_inf);
      hii = fmax(hii, R[i].xiw_inf);
    }
    fprintf(f, "\nThe maximum is always inside the slip zone (w = 0 at c* "
               "and, in the limit, at a_inf). Early (N = 1e3) it lies at xi = "
               "%.3f to %.3f, towards the contact edge, where p s is largest; "
               "it moves towards c* and settles at xi = %.3f to %.3f (w_inf "
               "(5.7)).\n",
            lo1, hi1, loi, hii);
  }

  fprintf(f, "\n### 8. |w'(c*+)| grows with N: %s\n\n",
          yes(s->verdict[CL_WEAR_SLOPE]));
  fprintf(f, "Secant slope w(c* + h)/h, h = 0.02 (a_inf - c*).\n\n");
  limit_table(f, R, " %.4g |", offsetof(case_run, wslope),
              offsetof(case_run, wslope_inf));

  fprintf(f, "\n### 9. The maximum tensile sigma_xx moves from x = -a(0) to "
             "x = -c*: %s\n\n",
          yes(s->verdict[CL_SIGMA_MOVES]));
  fprintf(f, "Position x and value of the largest sigma_xx on [-1.5 a_inf, "
             "0] (mu = 0.5). Criterion: within 1 %% of a(0) of -a(0) at N = "
             "0, within 2 %% of a_inf - c* of -c* at N = 1e6.\n\n"
             "| case | -a(0) | -c* | N | x of max | -a(N) | max sigma_xx |\n"
             "|---|---:|---:|---|---:|---:|---:|\n");
  for (int i = 0; i < NPAPER; i++)
    for (int k = 0; k < NPROF; k++)
      fprintf(f, "| %s | %.6g | %.6g | %s | %.6g | %.6g | %.4g |\n",
              R[i].def->name, -R[i].a0, -R[i].cs, PROF_LABEL[k], R[i].xsig[k],
              -R[i].a[k], R[i].sigmax[k]);

  fprintf(f, "\n### 10. With a third body the total wear W (one side, "
             "removed and kept) is larger: %s\n\n",
          yes(s->verdict[CL_THIRD_BODY_MORE_WEAR]));
  fprintf(f, "| Q_bar | W(1e6), gamma = 0 | gamma = 0.5 | W_inf, gamma = 0 | "
             "gamma = 0.5 |\n|---|---:|---:|---:|---:|\n");
  for (int q = 0; q < 2; q++) {
    const case_run *g0 = &R[q ? G0_Q310 : G0_Q0788],
                   *g5 = &R[q ? G05_Q310 : G05_Q0788];
    fprintf(f, "| %.3g | %.5g | %.5g | %.5g | %.5g |\n", g0->def->Q_bar,
            g0->W[NPROF - 1], g5->W[NPROF - 1], g0->Winf, g5->Winf);
  }
  fprintf(f, "\n### 11. a(N) and (1-gamma)W(N) grow to the closed-form "
             "limits: %s\n\n",
          yes(s->verdict[CL_APPROACH]));
  fprintf(f, "Both non-decreasing over every accepted block, to 1e-9 "
             "relative (at steady state a(N) wobbles by up to 4e-11 relative, "
             "the tolerance of its iteration, and W(N), integrated up to "
             "a(N), by 4e-13); at N = 1e6 within "
             "1e-3 (a) and 1e-2 ((1-gamma)W) of the closed-form limits (see "
             "the first table).\n");
  fclose(f);
}

/* ---------------------------------------------------------------- check */

static int check(const study *s, const char *path) {
  registry *g = xmalloc(sizeof *g);
  collect(s, g);
  FILE *f = fopen(path, "r");
  if (!f)
    die("cannot read %s", path);
  char line[512];
  int bad = 0, seen = 0, *used = calloc((size_t)g->n, sizeof *used);
  if (!used)
    die("out of memory");
  while (fgets(line, sizeof line, f)) {
    char key[80];
    double v, tol;
    if (line[0] == '#' || line[0] == '\n')
      continue;
    if (sscanf(line, "%79s %lf %lf", key, &v, &tol) != 3)
      die("%s: bad line: %s", path, line);
    int j;
    for (j = 0; j < g->n; j++)
      if (strcmp(g->e[j].key, key) == 0)
        break;
    if (j == g->n) {
      printf("MISSING %s: in %s but not computed\n", key, path);
      bad++;
      continue;
    }
    used[j] = 1;
    seen++;
    double got = g->e[j].v, diff = fabs(got - v);
    int ok = (isnan(v) && isnan(got)) || diff <= tol;
    if (!ok) {
      printf("FAIL %s: %.10g, expected %.10g +- %.3g (off by %.3g)\n", key,
             got, v, tol, diff);
      bad++;
    }
  }
  fclose(f);
  for (int j = 0; j < g->n; j++)
    if (!used[j]) {
      printf("MISSING %s: computed but not in %s\n", g->e[j].key, path);
      bad++;
    }
  printf("%d values checked at n = %d, %d failed\n", seen, s->nodes, bad);
  free(used);
  free(g);
  return bad ? 1 : 0;
}

static void write_expected(const char *path) {
  study *hi = xmalloc(sizeof *hi), *lo = xmalloc(sizeof *lo);
  registry *gh = xmalloc(sizeof *gh), *gl = xmalloc(sizeof *gl);
  run_study(hi, 200, NULL);
  run_study(lo, 100, NULL);
  collect(hi, gh);
  collect(lo, gl);
  FILE *f = fopen(path, "w");
  if (!f)
    die("cannot write %s", path);
  fprintf(f,
          "# Written by `paper_figures --write-expected`; checked by "
          "`paper_figures --check` (ctest -L repro).\n"
          "# key, value at n = 200 (the report's table), tolerance.\n"
          "# The check reruns at n = 100. Tolerance = max(2 |v(100) - v(200)|, "
          "floor): twice the measured\n"
          "# discretisation difference between n = 100 and n = 200, so the "
          "n = 100 value passes with a\n"
          "# margin of one such difference, and a change of the numerics that "
          "doubles the error fails.\n"
          "# Floors: closed forms (a0, c_star, a_inf, W_inf, Wr_inf, "
          "wslope@inf) 1e-9 relative; positions found\n"
          "# on a grid one grid step; N1pc 1e-4 relative; other numbers 1e-6 "
          "relative; claims (1 = confirmed) exact.\n");
  for (int j = 0; j < gh->n; j++) {
    if (strcmp(gh->e[j].key, gl->e[j].key) != 0)
      die("registries differ");
    double d = fabs(gh->e[j].v - gl->e[j].v);
    double tol = fmax(2.0 * d, gh->e[j].floor);
    if (strncmp(gh->e[j].key, "claim.", 6) == 0)
      tol = 0.0; /* a claim must keep its verdict */
    fprintf(f, "%-34s %.12e %.3e\n", gh->e[j].key, gh->e[j].v, tol);
  }
  fclose(f);
  free_study(hi);
  free_study(lo);
  free(hi);
  free(lo);
  free(gh);
  free(gl);
}

static void write_vars(const study *s, const char *dir) {
  char path[4096];
  snprintf(path, sizeof path, "%s/vars.gp", dir);
  FILE *f = fopen(path, "w");
  if (!f)
    die("cannot write %s", path);
  fprintf(f, "# scalars of the runs for the gnuplot scripts\nnodes = %d\n",
          s->nodes);
  for (int i = 0; i < NCASES; i++) {
    const case_run *r = &s->run[i];
    fprintf(f,
            "a0_%s = %.10e\ncs_%s = %.10e\nainf_%s = %.10e\nWrinf_%s = "
            "%.10e\n",
            r->def->name, r->a0, r->def->name, r->cs, r->def->name, r->ainf,
            r->def->name, r->Wrinf);
  }
  fclose(f);
}

static void usage(void) {
  fputs("usage: paper_figures [--nodes N] OUTDIR\n"
        "       paper_figures [--nodes N] --check EXPECTED    (default N = "
        "100)\n"
        "       paper_figures --write-expected EXPECTED\n",
        stderr);
  exit(2);
}

int main(int argc, char **argv) {
  int nodes = -1;
  const char *outdir = NULL, *checkfile = NULL, *expfile = NULL;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--nodes") == 0 && i + 1 < argc) {
      char *end;
      long v = strtol(argv[++i], &end, 10);
      if (*end || v < 16 || v > 4000)
        usage();
      nodes = (int)v;
    } else if (strcmp(argv[i], "--check") == 0 && i + 1 < argc)
      checkfile = argv[++i];
    else if (strcmp(argv[i], "--write-expected") == 0 && i + 1 < argc)
      expfile = argv[++i];
    else if (argv[i][0] == '-' || outdir)
      usage();
    else
      outdir = argv[i];
  }
  if ((outdir != NULL) + (checkfile != NULL) + (expfile != NULL) != 1)
    usage();
  if (expfile) {
    if (nodes > 0)
      usage();
    write_expected(expfile);
    return 0;
  }
  study *s = xmalloc(sizeof *s);
  if (checkfile) {
    run_study(s, nodes > 0 ? nodes : 100, NULL);
    int rc = check(s, checkfile);
    free_study(s);
    free(s);
    return rc;
  }
  run_study(s, nodes > 0 ? nodes : 200, outdir);
  write_vars(s, outdir);
  char path[4096];
  snprintf(path, sizeof path, "%s/numbers.md", outdir);
  write_numbers(s, path);
  free_study(s);
  free(s);
  return 0;
}
