/* The work-precision report: the reference of each case (Richardson on the
 * finest runs), the errors of every run against it, the targets,
 * and the Markdown and plot data (work_precision.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fretwear.h"
#include "work_precision.h"

/* The order of the mesh error assumed by the Richardson extrapolation of the
 * reference; the report prints the orders the reference runs show. */
#define REF_ORDER 2.0
/* Targets of issue 4. */
#define TARGET_A 2e-4
#define TARGET_W 1e-3
#define TARGET_UNITS 300.0
#define TARGET_SPEEDUP 1000.0

static double rel_err(double v, double ref) {
  return fabs(v - ref) / fabs(ref);
}

static const wp_run *find(const wp_study *s, int icase, wp_kind kind,
                          int scheme, int n, double rtol) {
  for (int i = 0; i < s->nruns; i++) {
    const wp_run *r = &s->runs[i];
    if (r->icase == icase && r->m.kind == kind && r->m.scheme == scheme &&
        r->n == n && (kind != WP_ADAPTIVE || r->m.rtol == rtol))
      return r;
  }
  return NULL;
}

static const wp_run *adaptive(const wp_study *s, int icase, int n,
                              double rtol) {
  return find(s, icase, WP_ADAPTIVE, FW_SCHEME_BDF2, n, rtol);
}

/* ---------------------------------------------------------------- reference */

/* The reference of one case at the reported N: the two finest reference
 * runs extrapolated with REF_ORDER, and the orders the three show. */
typedef struct {
  int nrep; /* reported N all three reference runs reached */
  double a[WP_NREP], W[WP_NREP], p[WP_NREP][WP_NPTS], pmax[WP_NREP];
  double ord_a[WP_NREP], ord_W[WP_NREP], ord_p[WP_NREP];
  double alt_a[WP_NREP], alt_W[WP_NREP]; /* relative change of the reference
                                            had order 1 been assumed */
  const wp_run *time_ref; /* same n as the comparisons, tight rtol */
  const wp_run *fine;
} wp_ref;

static double richardson(double coarse, double fine) {
  return fine + (fine - coarse) / (pow(2.0, REF_ORDER) - 1);
}

static double order(double d1, double d2) { return log2(fabs(d1 / d2)); }

static int reference(const wp_study *s, int icase, wp_ref *ref) {
  const wp_config *g = s->cfg;
  const wp_run *r[3];
  memset(ref, 0, sizeof *ref);
  ref->nrep = WP_NREP;
  for (int k = 0; k < 3; k++) {
    r[k] = adaptive(s, icase, g->ref_nodes[k], g->rtol_ref);
    if (!r[k]) return 0;
    if (r[k]->nrep < ref->nrep) ref->nrep = r[k]->nrep;
  }
  ref->fine = r[2];
  ref->time_ref = adaptive(s, icase, g->cmp_n, g->rtol_time_ref);
  for (int i = 0; i < ref->nrep; i++) {
    ref->a[i] = richardson(r[1]->a[i], r[2]->a[i]);
    ref->W[i] = richardson(r[1]->W[i], r[2]->W[i]);
    ref->alt_a[i] = rel_err(2 * r[2]->a[i] - r[1]->a[i], ref->a[i]);
    ref->alt_W[i] = rel_err(2 * r[2]->W[i] - r[1]->W[i], ref->W[i]);
    ref->ord_a[i] = order(r[0]->a[i] - r[1]->a[i], r[1]->a[i] - r[2]->a[i]);
    ref->ord_W[i] = order(r[0]->W[i] - r[1]->W[i], r[1]->W[i] - r[2]->W[i]);
    double d1 = 0, d2 = 0;
    for (int k = 0; k < WP_NPTS; k++) {
      ref->p[i][k] = richardson(r[1]->p[i][k], r[2]->p[i][k]);
      d1 = fmax(d1, fabs(r[0]->p[i][k] - r[1]->p[i][k]));
      d2 = fmax(d2, fabs(r[1]->p[i][k] - r[2]->p[i][k]));
    }
    ref->ord_p[i] = order(d1, d2);
    ref->pmax[i] = wp_max_abs(ref->p[i], WP_NPTS);
  }
  return 1;
}

/* ---------------------------------------------------------------- errors */

/* Relative errors of one run at its reported N, against the reference
 * (total) and against the tight run on the same mesh (time only, NAN where
 * there is none). */
typedef struct {
  int nrep;
  double a[WP_NREP], W[WP_NREP], p[WP_NREP];
  double ta[WP_NREP], tW[WP_NREP];
  double max_a, max_W, max_p, max_ta, max_tW;
  double seconds; /* to N_max, extrapolated linearly for a shorter run */
  double units;   /* seconds / dgesv(m_sys) */
  double units_200;
} wp_err;

static double p_err(const double *p, const double *ref, double pmax) {
  double e = 0;
  for (int k = 0; k < WP_NPTS; k++) e = fmax(e, fabs(p[k] - ref[k]));
  return e / pmax;
}

static void errors(const wp_study *s, const wp_run *r, const wp_ref *ref,
                   wp_err *e) {
  const wp_run *tr = r->n == ref->time_ref->n ? ref->time_ref : NULL;
  memset(e, 0, sizeof *e);
  e->nrep = r->nrep < ref->nrep ? r->nrep : ref->nrep;
  e->max_ta = e->max_tW = tr ? 0 : NAN;
  for (int i = 0; i < e->nrep; i++) {
    e->a[i] = rel_err(r->a[i], ref->a[i]);
    e->W[i] = rel_err(r->W[i], ref->W[i]);
    e->p[i] = p_err(r->p[i], ref->p[i], ref->pmax[i]);
    e->max_a = fmax(e->max_a, e->a[i]);
    e->max_W = fmax(e->max_W, e->W[i]);
    e->max_p = fmax(e->max_p, e->p[i]);
    e->ta[i] = e->tW[i] = NAN;
    if (tr && i < tr->nrep) {
      e->ta[i] = rel_err(r->a[i], tr->a[i]);
      e->tW[i] = rel_err(r->W[i], tr->W[i]);
      e->max_ta = fmax(e->max_ta, e->ta[i]);
      e->max_tW = fmax(e->max_tW, e->tW[i]);
    }
  }
  double N_last = r->nrep ? wp_rep_N[r->nrep - 1] : NAN;
  e->seconds = r->nrep ? r->t[r->nrep - 1] * s->cfg->N_max / N_last : NAN;
  e->units = e->seconds / r->u_sys;
  e->units_200 = e->seconds / r->u_200;
}


/* ---------------------------------------------------------------- Markdown */

static const char *method_name(const wp_run *r, char *buf, size_t cap) {
  const char *scheme = r->m.scheme == FW_SCHEME_BDF2 ? "BDF2" : "trapezoid";
  if (r->m.kind == WP_ADAPTIVE)
    snprintf(buf, cap, "fw_advance %s rtol %.0e", scheme, r->m.rtol);
  else if (r->m.kind == WP_CYCLE)
    snprintf(buf, cap, "dN = 1 (fw_step_cycle, %s) to %.0e", scheme,
             r->m.horizon);
  else
    snprintf(buf, cap, "fixed dN = %g (%s)", r->m.dN, scheme);
  return buf;
}

static void g(FILE *f, double v) {
  if (isnan(v)) fputs(" - |", f);
  else fprintf(f, " %.2e |", v);
}

static void run_table(FILE *f, const wp_study *s, int icase,
                      const wp_ref *ref) {
  fprintf(f, "| method | n | steps | retried | s to %.0e | dgesv(m) | err a "
          "| err W | err p | time err a | time err W | est time a | est time W"
          " | est mesh a | est mesh W | a(1e6)/a_inf - 1 | status |\n",
          s->cfg->N_max);
  fputs("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
        "|---:|---:|---:|---|\n", f);
  for (int i = 0; i < s->nruns; i++) {
    const wp_run *r = &s->runs[i];
    if (r->icase != icase) continue;
    wp_err e;
    errors(s, r, ref, &e);
    char name[96];
    fprintf(f, "| %s | %d | %.0f | %.0f |", method_name(r, name, sizeof name),
            r->n, r->steps, r->retries);
    g(f, e.seconds);
    g(f, e.units);
    g(f, e.max_a);
    g(f, e.max_W);
    g(f, e.max_p);
    g(f, e.max_ta);
    g(f, e.max_tW);
    g(f, wp_max_abs(r->et_a, r->nrep));
    g(f, wp_max_abs(r->et_W, r->nrep));
    g(f, r->m.mesh_est ? wp_max_abs(r->em_a, r->nrep) : NAN);
    g(f, r->m.mesh_est ? wp_max_abs(r->em_W, r->nrep) : NAN);
    g(f, r->nrep == WP_NREP ? r->a[WP_NREP - 1] / r->a_inf - 1 : NAN);
    if (r->status)
      fprintf(f, " %s at N = %.6g: %s |\n", fw_strerror(r->status), r->N_end,
              r->msg);
    else
      fputs(r->m.horizon < s->cfg->N_max ? " ran to its horizon; cost "
                                           "extrapolated |\n" : " ok |\n", f);
  }
  fputc('\n', f);
}

/* The library's estimates against the measured errors: for each run with a
 * mesh estimate, the smallest ratio (time + mesh estimate) / measured total
 * error over the reported N, and at n = cmp_n time estimate / time error. */
enum { NQ = 5 }; /* a, W, p (time + mesh); a, W (time alone) */
static const char *const QNAME[NQ] = {
    "a (time + mesh)", "W (time + mesh)", "p (time + mesh)",
    "a (time alone)", "W (time alone)"};

static void estimate_table(FILE *f, const wp_study *s, const wp_ref *refs,
                           int *under, int *checked, double *worst) {
  fputs("| case | n | rtol | min (est)/(err) a | min (est)/(err) W | "
        "min (est)/(err) p | min est time/time err a | min est time/time err W "
        "| s in fw_estimate_mesh_error | s of the run |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n", f);
  for (int i = 0; i < s->nruns; i++) {
    const wp_run *r = &s->runs[i];
    if (!r->m.mesh_est) continue;
    wp_err e;
    errors(s, r, &refs[r->icase], &e);
    double q[NQ] = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
    for (int k = 0; k < e.nrep; k++) {
      double est[NQ] = {r->et_a[k] + r->em_a[k], r->et_W[k] + r->em_W[k],
                       r->et_p[k] + r->em_p[k], r->et_a[k], r->et_W[k]};
      double err[NQ] = {e.a[k], e.W[k], e.p[k], e.ta[k], e.tW[k]};
      /* what the references resolve: the order-1 spread of the extrapolated
       * one, the time reference's own time estimate */
      const wp_ref *ref = &refs[r->icase];
      const wp_run *tr = ref->time_ref;
      double floor[NQ] = {ref->alt_a[k], ref->alt_W[k], 0,
                          k < tr->nrep ? tr->et_a[k] : NAN,
                          k < tr->nrep ? tr->et_W[k] : NAN};
      for (int j = 0; j < NQ; j++) {
        if (isnan(err[j]) || isnan(est[j]) || !(err[j] > floor[j])) continue;
        q[j] = fmin(q[j], est[j] / err[j]);
        checked[j]++;
        under[j] += est[j] < err[j];
        worst[j] = fmin(worst[j], est[j] / err[j]);
      }
    }
    fprintf(f, "| %s | %d | %.0e |", wp_cases[r->icase].name, r->n, r->m.rtol);
    for (int j = 0; j < NQ; j++) g(f, isinf(q[j]) ? NAN : q[j]);
    g(f, r->t_est);
    g(f, e.seconds);
    fputc('\n', f);
  }
  fputc('\n', f);
}

/* Target 1: the paper's example at n = cmp_n, every grid rtol. */
static void target_accuracy(FILE *f, const wp_study *s, const wp_ref *ref) {
  const wp_config *cf = s->cfg;
  const wp_run *r0 = adaptive(s, 0, cf->cmp_n, cf->rtol[0]);
  if (r0)
    fprintf(f, "dgesv(200) is one dgesv of size 200, timed in the same run; "
            "the contact system at n = %d has m = %d unknowns at N = 0 "
            "(dgesv(m), about %.1fx cheaper).\n\n", cf->cmp_n, r0->m_sys,
            r0->u_200 / r0->u_sys);
  fprintf(f, "| rtol | max err a | max err W | max time err a | max time err W"
          " | s | dgesv(m) | dgesv(200) | meets (total error) | meets (time "
          "error) |\n|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
  double best = INFINITY, best_rtol = NAN, best_t = INFINITY, best_t_rtol = NAN;
  for (int k = 0; k < cf->nrtol; k++) {
    const wp_run *r = adaptive(s, 0, cf->cmp_n, cf->rtol[k]);
    if (!r) continue;
    wp_err e;
    errors(s, r, ref, &e);
    int full = r->nrep == WP_NREP || r->N_end >= cf->N_max;
    int ok = full && !r->status && e.max_a <= TARGET_A && e.max_W <= TARGET_W;
    int ok_t = full && !r->status && e.max_ta <= TARGET_A &&
               e.max_tW <= TARGET_W;
    fprintf(f, "| %.0e |", r->m.rtol);
    g(f, e.max_a); g(f, e.max_W); g(f, e.max_ta); g(f, e.max_tW);
    g(f, e.seconds); g(f, e.units); g(f, e.units_200);
    fprintf(f, " %s | %s |\n", ok ? "yes" : "no", ok_t ? "yes" : "no");
    if (ok && e.units_200 < best) best = e.units_200, best_rtol = r->m.rtol;
    if (ok_t && e.units_200 < best_t)
      best_t = e.units_200, best_t_rtol = r->m.rtol;
  }
  fputc('\n', f);
  if (isnan(best_rtol))
    fprintf(f, "**Target 1 against the reference: not met at n = %d**: no "
            "tolerance of the grid keeps the total error within both "
            "bounds.\n", cf->cmp_n);
  else
    fprintf(f, "**Target 1 against the reference: %s** with rtol = %.0e at "
            "%.0f dgesv(200)-equivalents (target %.0f).\n",
            best <= TARGET_UNITS ? "met" : "accuracy met, cost not met",
            best_rtol, best, TARGET_UNITS);
  if (isnan(best_t_rtol))
    fprintf(f, "The time-integration error alone reaches the bounds with no "
            "tolerance of the grid.\n\n");
  else
    fprintf(f, "The time-integration error alone (against rtol = %.0e on the "
            "same mesh) is within the bounds from rtol = %.0e on, at %.0f "
            "dgesv(200)-equivalents: %s.\n\n", cf->rtol_time_ref, best_t_rtol,
            best_t, best_t <= TARGET_UNITS ? "met" : "cost not met");
  /* the cheapest run of the grid at any n that meets the bounds */
  const wp_run *any = NULL;
  double any_u = INFINITY;
  for (int i = 0; i < s->nruns; i++) {
    const wp_run *r = &s->runs[i];
    if (r->icase || r->m.kind != WP_ADAPTIVE || r->status) continue;
    wp_err e;
    errors(s, r, ref, &e);
    if (r->nrep == WP_NREP && e.max_a <= TARGET_A && e.max_W <= TARGET_W &&
        e.units_200 < any_u)
      any = r, any_u = e.units_200;
  }
  if (any)
    fprintf(f, "The cheapest run of the grid at any n within both bounds "
            "against the reference: n = %d, rtol = %.0e, %.0f "
            "dgesv(200)-equivalents.\n\n", any->n, any->m.rtol, any_u);
}

/* Target 2: against each comparison run, the cheapest adaptive run at the
 * same n as accurate at the N both report, by two measures: the total error
 * (within EQUAL_SLACK of the comparison's: at one n the mesh error, which
 * every scheme shares, dominates it) and the time error alone (no larger;
 * the time reference itself excluded). */
#define EQUAL_SLACK 1.1

static const wp_run *as_accurate(const wp_study *s, const wp_ref *refs,
                                 const wp_run *c, const wp_err *ec,
                                 int time_only, wp_err *eb) {
  const wp_run *best = NULL;
  for (int j = 0; j < s->nruns; j++) {
    const wp_run *r = &s->runs[j];
    if (r->icase != c->icase || r->n != c->n || r->m.kind != WP_ADAPTIVE ||
        r->status || r->nrep < ec->nrep ||
        (time_only && r->m.rtol == s->cfg->rtol_time_ref))
      continue;
    wp_err e;
    errors(s, r, &refs[r->icase], &e);
    double ea = wp_max_abs(time_only ? e.ta : e.a, ec->nrep);
    double eW = wp_max_abs(time_only ? e.tW : e.W, ec->nrep);
    int ok = time_only ? ea <= ec->max_ta && eW <= ec->max_tW
                       : ea <= EQUAL_SLACK * ec->max_a &&
                             eW <= EQUAL_SLACK * ec->max_W;
    if (ok && (!best || e.seconds < eb->seconds)) best = r, *eb = e;
  }
  return best;
}

static void target_speed(FILE *f, const wp_study *s, const wp_ref *refs) {
  fprintf(f, "| case | compared with | its err a, W | its time err a, W | its "
          "s to %.0e | as accurate (total) | speed-up | as accurate (time) | "
          "speed-up |\n|---|---|---|---|---:|---|---:|---|---:|\n",
          s->cfg->N_max);
  for (int i = 0; i < s->nruns; i++) {
    const wp_run *c = &s->runs[i];
    if (c->m.kind == WP_ADAPTIVE) continue;
    wp_err ec;
    errors(s, c, &refs[c->icase], &ec);
    char name[96];
    fprintf(f, "| %s | %s | %.1e, %.1e | %.1e, %.1e |",
            wp_cases[c->icase].name, method_name(c, name, sizeof name),
            ec.max_a, ec.max_W, ec.max_ta, ec.max_tW);
    g(f, c->status ? NAN : ec.seconds);
    double need = c->m.kind == WP_CYCLE ? TARGET_SPEEDUP : 1.0;
    for (int time_only = 0; time_only < 2; time_only++) {
      wp_err eb = {.nrep = 0};
      const wp_run *b =
          c->status ? NULL : as_accurate(s, refs, c, &ec, time_only, &eb);
      if (!b) {
        fputs(c->status ? " (run failed) | |" : " none | |", f);
        continue;
      }
      double up = ec.seconds / eb.seconds;
      fprintf(f, " rtol %.0e, %.2e s | %.0fx (%s) |", b->m.rtol, eb.seconds,
              up, up >= need ? "met" : "not met");
    }
    fputc('\n', f);
  }
  const wp_run *tr = refs[0].time_ref;
  fprintf(f, "\nTarget: >= %.0fx against dN = 1, > 1x against fixed dN = "
          "%g. \"as accurate (total)\": errors in a and W at the N the "
          "comparison reports within %.0f%% of its errors; \"(time)\": "
          "time errors no larger than its. Time errors are measured against "
          "the rtol = %.0e run, whose own estimated time error (%s: %.1e in "
          "a, %.1e in W) bounds what this measure resolves.\n\n",
          TARGET_SPEEDUP, s->cfg->fixed_dN, 100 * (EQUAL_SLACK - 1),
          tr->m.rtol, wp_cases[0].name, wp_max_abs(tr->et_a, tr->nrep),
          wp_max_abs(tr->et_W, tr->nrep));
}

static void reference_section(FILE *f, const wp_study *s, const wp_ref *refs) {
  const wp_config *cf = s->cfg;
  fprintf(f, "The reference of each case is the run at n = %d with rtol = "
          "%.0e, extrapolated against n = %d by Richardson with order %.0f "
          "(y = y_%d + (y_%d - y_%d)/3). The orders the runs at n = %d, %d, "
          "%d show, log2 |y_%d - y_%d| / |y_%d - y_%d| (max over the points "
          "for p), and how much the reference would move had order 1 been "
          "assumed (a(0), a(N) near steady state and W converge at second "
          "order). The errors of the runs at n = %d and %d are against "
          "an extrapolation of themselves: they show the extrapolation step, "
          "not an independent check (the closed forms below are one).\n\n",
          cf->ref_nodes[2], cf->rtol_ref, cf->ref_nodes[1],
          REF_ORDER, cf->ref_nodes[2], cf->ref_nodes[2], cf->ref_nodes[1],
          cf->ref_nodes[0], cf->ref_nodes[1], cf->ref_nodes[2],
          cf->ref_nodes[0], cf->ref_nodes[1], cf->ref_nodes[1],
          cf->ref_nodes[2], cf->ref_nodes[1], cf->ref_nodes[2]);
  fputs("| case | N | order a | order W | order p | reference a | reference W "
        "| a: order 1 instead | W: order 1 instead |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n", f);
  for (int ic = 0; ic < cf->ncases; ic++)
    for (int i = 0; i < refs[ic].nrep; i++)
      fprintf(f, "| %s | %.0e | %.2f | %.2f | %.2f | %.9e | %.9e | %.1e | "
              "%.1e |\n", wp_cases[ic].name, wp_rep_N[i], refs[ic].ord_a[i],
              refs[ic].ord_W[i], refs[ic].ord_p[i], refs[ic].a[i],
              refs[ic].W[i], refs[ic].alt_a[i], refs[ic].alt_W[i]);
  fputc('\n', f);
  fprintf(f, "The reference's own stepping error is about that of the n = %d"
          " run at rtol = %.0e against rtol = %.0e (errors below it are not "
          "resolved):\n\n| case | a | W |\n|---|---:|---:|\n", cf->cmp_n,
          cf->rtol_ref, cf->rtol_time_ref);
  for (int ic = 0; ic < cf->ncases; ic++) {
    const wp_run *r = adaptive(s, ic, cf->cmp_n, cf->rtol_ref);
    wp_err e;
    if (!r) continue;
    errors(s, r, &refs[ic], &e);
    fprintf(f, "| %s | %.1e | %.1e |\n", wp_cases[ic].name, e.max_ta,
            e.max_tW);
  }
  fputs("\nThe closed forms check the reference and the mesh: a(0) of the "
        "discrete contact solver against the closed form, for every n; the "
        "reference at the last reported N against a_inf and W_inf (the "
        "running-in has ended by N = 1e6):\n\n", f);
  fputs("| case | n | a0 discrete / a(0) - 1 |\n|---|---:|---:|\n", f);
  for (int i = 0; i < s->nruns; i++) {
    const wp_run *r = &s->runs[i];
    if (r->m.kind != WP_ADAPTIVE || r->m.rtol != cf->rtol_ref) continue;
    if (r->status == FW_ERR_MESH && r->nrep == 0)
      fprintf(f, "| %s | %d | refused: too few nodes for the case |\n",
              wp_cases[r->icase].name, r->n);
    else
      fprintf(f, "| %s | %d | %.2e |\n", wp_cases[r->icase].name, r->n,
              r->a0_disc / r->a0 - 1);
  }
  fprintf(f, "\n| case | N | a_inf | reference a / a_inf - 1 | W_inf | "
          "reference W / W_inf - 1 | n = %d run a, W against them |\n"
          "|---|---:|---:|---:|---:|---:|---|\n", cf->ref_nodes[2]);
  for (int ic = 0; ic < cf->ncases; ic++) {
    const wp_ref *ref = &refs[ic];
    int i = WP_NREP - 1;
    if (ref->nrep < WP_NREP) continue;
    fprintf(f, "| %s | %.0e | %.9e | %.2e | %.9e | %.2e | %.2e, %.2e |\n",
            wp_cases[ic].name, wp_rep_N[i], ref->fine->a_inf,
            ref->a[i] / ref->fine->a_inf - 1, ref->fine->W_inf,
            ref->W[i] / ref->fine->W_inf - 1,
            ref->fine->a[i] / ref->fine->a_inf - 1,
            ref->fine->W[i] / ref->fine->W_inf - 1);
  }
  fputc('\n', f);
}

static void memory_section(FILE *f, const wp_study *s) {
  fputs("| n | max resident set growth, MB (measured) | 4 (n+3)^2 doubles, MB"
        " | with fw_estimate_mesh_error (x5), MB |\n|---:|---:|---:|---:|\n",
        f);
  for (int i = 0; i < s->cfg->nmem; i++)
    fprintf(f, "| %d | %.1f | %.1f | %.1f |\n", s->mem[i].n,
            s->mem[i].rss_bytes / 1e6, s->mem[i].array_bytes / 1e6,
            5 * s->mem[i].array_bytes / 1e6);
  fputc('\n', f);
}

/* ---------------------------------------------------------------- plot data */

static int plot_data(const wp_study *s, const wp_ref *refs, const char *dir) {
  const wp_config *cf = s->cfg;
  for (int ic = 0; ic < cf->ncases; ic++) {
    char path[1024];
    snprintf(path, sizeof path, "%s/wp_%s.dat", dir, wp_cases[ic].name);
    FILE *f = fopen(path, "w");
    snprintf(path, sizeof path, "%s/wp_%s_cmp.dat", dir, wp_cases[ic].name);
    FILE *fc = fopen(path, "w");
    if (!f || !fc) {
      if (f) fclose(f);
      if (fc) fclose(fc);
      return 1;
    }
    /* one block a grid n (gnuplot index), then the comparisons */
    for (int in = 0; in < cf->nnodes; in++) {
      fprintf(f, "# n = %d: rtol seconds err_a err_W err_p\n", cf->nodes[in]);
      for (int k = 0; k < cf->nrtol; k++) {
        const wp_run *r = adaptive(s, ic, cf->nodes[in], cf->rtol[k]);
        if (!r || r->status) continue;
        wp_err e;
        errors(s, r, &refs[ic], &e);
        fprintf(f, "%.0e %.6e %.6e %.6e %.6e\n", r->m.rtol, e.seconds,
                e.max_a, e.max_W, e.max_p);
      }
      fputs("\n\n", f);
    }
    fputs("# kind seconds(to N_max) err_a err_W err_p\n", fc);
    for (int i = 0; i < s->nruns; i++) {
      const wp_run *r = &s->runs[i];
      if (r->icase != ic || r->m.kind == WP_ADAPTIVE || r->status) continue;
      wp_err e;
      errors(s, r, &refs[ic], &e);
      fprintf(fc, "%d %.6e %.6e %.6e %.6e\n",
              r->m.kind == WP_CYCLE ? 0 : r->m.scheme == FW_SCHEME_BDF2 ? 1 : 2,
              e.seconds, e.max_a, e.max_W, e.max_p);
    }
    fclose(f);
    fclose(fc);
  }
  return 0;
}

/* ---------------------------------------------------------------- the doc */

int wp_report(const wp_study *s, const char *outdir) {
  const wp_config *cf = s->cfg;
  wp_ref refs[8];
  for (int ic = 0; ic < cf->ncases; ic++)
    if (!reference(s, ic, &refs[ic]) || !refs[ic].time_ref) {
      fprintf(stderr, "work_precision: no reference runs for %s\n",
              wp_cases[ic].name);
      return 1;
    }
  char path[1024];
  snprintf(path, sizeof path, "%s/work-precision.md", outdir);
  FILE *f = fopen(path, "w");
  if (!f) return 1;
  fprintf(f, "# Work-precision of fw_advance\n\n"
          "Generated by `bench/work_precision`%s (do not edit: rerun "
          "`cmake --build build --target work_precision_report`, which also "
          "redraws the plot). This run: %.0f s of wall time, "
          "OPENBLAS_NUM_THREADS=%s.\n\n", cf->smoke ? " --smoke" : "",
          s->wall_seconds, s->blas_threads);
  fprintf(f, "Errors are relative: |a - a_ref|/a_ref, |W - W_ref|/W_ref and "
          "max_x |p - p_ref| / max_x p_ref over %d points uniform on [0, 0.95 "
          "a(0)], each the maximum over the reported N = 1e3, 1e4, 1e5, 1e6 "
          "(up to %.0e) against the reference of the case (below). "
          "\"time err\" is the error against the run at rtol = %.0e on the "
          "same mesh (n = %d only): the stepping's share. \"est\" columns are "
          "the library's estimates (fw_get_scalar_error, maximum over the "
          "reported N, relative): FW_ERROR_TIME, and FW_ERROR_MESH after "
          "fw_estimate_mesh_error (n <= %d, rtol >= %.0e; its cost is not in "
          "the run time). Run time is the stepping from N = 0 (the case set-up "
          "excluded), also in units of one dgesv of the contact system's size "
          "m (about 0.65 n; dgesv(m)) timed just before and after each run; "
          "the dN = 1 runs' time is extrapolated linearly to N = %.0e. All "
          "adaptive runs use FW_SCHEME_BDF2.\n\n",
          WP_NPTS, cf->N_max, cf->rtol_time_ref, cf->cmp_n,
          cf->mesh_est_max_n, cf->mesh_est_min_rtol, cf->N_max);
  if (cf->cut_rtol > 0)
    fprintf(f, "Omitted to keep the run near 10 minutes: n = %d below rtol = "
            "%.0e (but for the reference run), mesh estimates below rtol = "
            "%.0e.\n\n", cf->cut_n, cf->cut_rtol, cf->mesh_est_min_rtol);
  fputs("![error against run time](figures/work_precision.png)\n\n", f);

  fprintf(f, "## Targets of issue 4\n\n### 1. The paper's example to N = "
          "1e6 at n = %d: err a <= %.0e, err W <= %.0e at every reported N, "
          "in <= %.0f dgesv(200)\n\n", cf->cmp_n, TARGET_A, TARGET_W,
          TARGET_UNITS);
  target_accuracy(f, s, &refs[0]);
  fprintf(f, "### 2. At equal accuracy >= %.0fx faster than dN = 1 "
          "(extrapolated) and faster than fixed dN = %g\n\n"
          "The cheapest fw_advance run at the same n as accurate as the "
          "comparison run, and its speed-up:\n\n", TARGET_SPEEDUP,
          cf->fixed_dN);
  target_speed(f, s, refs);
  fputs("### 3. Memory O(n^2)\n\nA case holds four matrices of about (n+3)^2"
        " doubles (the kernel on the fixed nodes G and Kfix, the contact "
        "kernel K and the Newton Jacobian J) besides O(n) vectors; "
        "fw_estimate_mesh_error adds a companion on 2n elements (4x). "
        "Measured in a child process that builds the case and steps to N = "
        "10:\n\n", f);
  memory_section(f, s);

  fputs("## Reference\n\n", f);
  reference_section(f, s, refs);
  fputs("## The library's error estimates against the measured errors\n\n"
        "Smallest ratio estimate / measured error over the reported N "
        "(below 1: the estimate under-estimates the error there), counting "
        "only the N where the measured error exceeds what its reference "
        "resolves (the extrapolated reference: its spread between order 1 "
        "and 2; the time reference: its own FW_ERROR_TIME).\n\n", f);
  int under[NQ] = {0}, checked[NQ] = {0};
  double worst[NQ] = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
  estimate_table(f, s, refs, under, checked, worst);
  fputs("| estimate of | below the measured error at | smallest ratio |\n"
        "|---|---:|---:|\n", f);
  for (int j = 0; j < NQ; j++)
    fprintf(f, "| %s | %d of %d (run, N) | %.2g |\n", QNAME[j], under[j],
            checked[j], worst[j]);
  fputc('\n', f);
  for (int ic = 0; ic < cf->ncases; ic++) {
    fprintf(f, "## %s\n\n", wp_cases[ic].label);
    run_table(f, s, ic, &refs[ic]);
  }
  int bad = ferror(f);
  bad |= fclose(f) != 0;
  return bad || plot_data(s, refs, outdir);
}
