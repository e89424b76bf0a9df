/* The contact problem of one cycle (6.2) with the load condition, solved
 * together with the slip (6.4) and the wear step (6.3) by Newton's method in
 * the nodal pressures and the half-width a(N).
 *
 * Discretisation (6.6): p is linear between the nodes t_0 = 0 < ... < t_n = a
 * with p(a) = 0. The nodes are the fixed mesh nodes X_0..X_{m-1} inside the
 * contact, then b = a - delta and a, which move with the edge (n = m + 1).
 * While the contact widens the pressure at the edge rises almost like a step,
 * which only a short edge element [b, a] resolves; delta is half the mesh
 * spacing where the edge travels. The wear history stays on the fixed nodes
 * and the last b; at the new b it is interpolated from them (so a step of
 * dN -> 0 changes nothing). Fixed nodes in (b, a), and one that b passed by
 * less than JOIN of an element, are passive: not collocated, their wear
 * stepped with the converged solution.
 * Collocation at t_0..t_{n-1}:
 *   R_i = sum_j (ka_j - K_ij) p_j + kappa gamma w_i p_i + (1 - gamma) w_i
 *         - f(a) + f(x_i)                                            (6.2)
 *   R_m = sum_j L_j p_j - P/2,  L_j = int phi_j                     (load)
 * where K_ij = int ln|x_i^2 - t^2| phi_j (kernel.c), ka the same at x = a,
 * and w_i(p) is the pointwise solution of (6.3) with the slip (6.4) at x_i.
 * The Jacobian is exact: in p here, in a by contact_da.c.
 * The active node set follows b with hysteresis: a fixed node joins when b
 * passes it by JOIN of the element before it, the last one leaves when b
 * comes within LEAVE of an element of it, so no element gets degenerate. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fw_disc.h"

#define JOIN 0.50
#define LEAVE 0.10
#define NEWTON_MAXIT 40
#define CHORD_RATE 0.5     /* reuse the Jacobian while steps halve */
#define KINK_FLOOR 1e-7    /* alternating Newton updates accepted below */

int fw_work_alloc(fw_work *wk, const fw_mesh *mesh) {
  size_t n = (size_t)mesh->M + 3; /* fixed nodes, b and a */
  memset(wk, 0, sizeof *wk);
  wk->M = mesh->M;
  double **vec[] = {&wk->t, &wk->grow, &wk->ka, &wk->kc, &wk->rhs, &wk->r0,
                    &wk->sig, &wk->row, &wk->dws, &wk->dwp, &wk->rb, &wk->pc, &wk->qc,
                    &wk->wc, &wk->sc, &wk->bhist, &wk->kp, &wk->gb, &wk->ga,
                    &wk->dsl, &wk->da_gb, &wk->da_ga, &wk->da_g, &wk->da_dg,
                    &wk->da_row};
  for (size_t i = 0; i < sizeof vec / sizeof vec[0]; i++)
    if (!(*vec[i] = malloc(n * sizeof **vec[i]))) return FW_ERR_NOMEM;
  size_t nf = (size_t)mesh->M + 1;
  wk->G = malloc(nf * nf * sizeof *wk->G);
  wk->Kfix = malloc(nf * (nf - 1) * sizeof *wk->Kfix);
  wk->K = malloc(n * n * sizeof *wk->K);
  wk->J = malloc(n * n * sizeof *wk->J);
  wk->ipiv = malloc(n * sizeof *wk->ipiv);
  wk->nb = malloc(nf * sizeof *wk->nb);
  wk->na = malloc(nf * sizeof *wk->na);
  if (!(wk->G && wk->Kfix && wk->K && wk->J && wk->ipiv && wk->nb && wk->na))
    return FW_ERR_NOMEM;
  /* nb, na: reset by every solve (newton) before their first use */
  for (size_t i = 0; i < nf; i++) { /* g is symmetric, to the bit */
    double *gi = wk->G + i * nf;
    for (size_t k = 0; k < i; k++) gi[k] = wk->G[k * nf + i];
    for (size_t k = i; k < nf; k++) gi[k] = fw_kernel_g(mesh->X[i], mesh->X[k]);
    for (int j = 0; j < mesh->M; j++)
      wk->Kfix[i + (size_t)j * nf] = fw_kernel_log_entry(j, mesh->X, gi, mesh->X[i]);
  }
  return fw_newton_matrix_setup(wk, mesh);
}

void fw_work_free(fw_work *wk) {
  double *vec[] = {wk->t, wk->grow, wk->ka, wk->kc, wk->rhs, wk->r0, wk->sig,
                   wk->row, wk->dws, wk->dwp, wk->rb, wk->pc, wk->qc, wk->wc, wk->sc,
                   wk->bhist, wk->kp, wk->gb, wk->ga, wk->G, wk->Kfix, wk->K,
                   wk->J, wk->dsl, wk->da_gb, wk->da_ga, wk->da_g, wk->da_dg,
                   wk->da_row, wk->F, wk->g, wk->C, wk->v, wk->T, wk->Y,
                   wk->E, wk->Jsf, wk->kaS, wk->nmw};
  for (size_t i = 0; i < sizeof vec / sizeof vec[0]; i++) free(vec[i]);
  free(wk->ipiv);
  free(wk->fpiv);
  free(wk->nb);
  free(wk->na);
  memset(wk, 0, sizeof *wk);
}

/* Kernel row of the point x against the unknown nodes t[0..n-1] (n = m+1),
 * given gx[k] = g(x, t_k) at the fixed nodes k < m: a row of the table G
 * for a fixed node x, else the columns of the moving nodes (g is
 * symmetric). */
static void kernel_row(fw_disc *c, int m, double x, const double *gx,
                       double *row) {
  fw_work *wk = &c->wk;
  memcpy(wk->grow, gx, (size_t)m * sizeof *wk->grow);
  wk->grow[m] = fw_kernel_g(x, wk->t[m]);
  wk->grow[m + 1] = fw_kernel_g(x, wk->t[m + 1]);
  fw_kernel_log_row(m + 1, wk->t, wk->grow, x, row);
}

/* K (n x n, column-major) at the collocation points, and the rows ka at a
 * and kc at c*. Rows of fixed nodes take the columns of fixed elements from
 * the table Kfix; only the two columns next to the moving nodes and the row
 * of b are computed (O(n) logarithms). */
static void assemble_kernel(fw_disc *c, const fw_fields *tr) {
  fw_work *wk = &c->wk;
  int m = tr->m, n = m + 1;
  size_t nf = (size_t)wk->M + 1;
  fw_fields_nodes(c, tr, wk->t);
  if (wk->K_m != m) /* the layout of K changes with m; else only the
                       entries below are rewritten */
    for (int j = 0; j + 1 < m; j++)
      memcpy(wk->K + (size_t)j * n, wk->Kfix + (size_t)j * nf,
             (size_t)m * sizeof *wk->K);
  wk->K_m = m;
  for (int i = 0; i < m; i++) {
    const double *gi = wk->G + (size_t)i * nf;
    if (m > 1) wk->grow[m - 2] = gi[m - 2]; /* the fixed nodes' entries */
    wk->grow[m - 1] = gi[m - 1];             /* log_entry reads */
    wk->grow[m] = wk->gb[i] = fw_kernel_g_near(&wk->nb[i], wk->t[i], wk->t[m]);
    wk->grow[m + 1] = wk->ga[i] =
        fw_kernel_g_near(&wk->na[i], wk->t[i], wk->t[m + 1]);
    for (int j = m - 1; j <= m; j++)
      wk->K[i + (size_t)j * n] = fw_kernel_log_entry(j, wk->t, wk->grow,
                                                          wk->t[i]);
  }
  kernel_row(c, m, wk->t[m], wk->gb, wk->row);
  for (int j = 0; j < n; j++) wk->K[m + (size_t)j * n] = wk->row[j];
  kernel_row(c, m, tr->a, wk->ga, wk->ka);
  kernel_row(c, m, c->cstar, wk->G + (size_t)c->mesh.ic * nf, wk->kc);
}

/* History term B at collocation point i: the node's own, or at b that of
 * the field the last state left, its own b included (stage.c). */
static double history(const fw_disc *c, int i, double x, int m) {
  const fw_work *wk = &c->wk;
  return i < m ? wk->bhist[i]
               : fw_mesh_interp(&c->mesh, wk->bhist, wk->b_hist, wk->Bb, x);
}

/* What residual computes: the residual r, also the Jacobian, or only the
 * fields of a converged state (no r). */
enum { R_ONLY, R_JACOBIAN, R_FIELDS };

/* The Jacobian columns in p of (6.2) at the point residual has just
 * evaluated: with d_i = dR_i/dw_i dw_i/dsigma_i (dsl; 0 in the stick zone)
 * and the kernel of the slip (6.4) K_ij - kc_j,
 *   dR_i/dp_j = ka_j - K_ij + d_i (K_ij - kc_j)
 *               + [i = j] (dR_i/dw_i dw_i/dp_i + kappa gamma w_i);
 * the stick rows' own columns are the case's (J_SS, newton_matrix.c), so
 * rows i < s take only the columns of the moving nodes. Column by column,
 * as the matrix is stored. */
static void jacobian_p(fw_disc *c, int m, int s) {
  fw_work *wk = &c->wk;
  int n = m + 1;
  const double *ka = wk->ka, *kc = wk->kc, *d = wk->dsl;
  for (int j = s < m - 1 ? s : m - 1; j < n; j++) {
    const double *Kj = wk->K + (size_t)j * n;
    int i0 = j < m - 1 ? s : 0;
    double *Jj = fw_newton_matrix_entry(wk, m, s, i0, j);
    if (i0 < s) { /* the stick rows (Jsf), then the rest (J) */
      for (int i = 0; i < s; i++)
        Jj[i] = ka[j] - Kj[i] + d[i] * (Kj[i] - kc[j]);
      Jj = fw_newton_matrix_entry(wk, m, s, s, j);
    }
    for (int i = s; i < n; i++)
      Jj[i - s] = ka[j] - Kj[i] + d[i] * (Kj[i] - kc[j]);
  }
  for (int i = s; i < n; i++) {
    double cw = c->kappa * c->gamma * wk->pc[i] + (1 - c->gamma);
    *fw_newton_matrix_entry(wk, m, s, i, i) +=
        cw * wk->dwp[i] + c->kappa * c->gamma * wk->wc[i];
  }
}

/* Residual (and, for R_JACOBIAN, the Jacobian columns in p as
 * newton_matrix.c stores them, with d_i in dsl) of the cycle equations at
 * the trial (pc, a); fills wc, sc, rb at the collocation points. Returns -1
 * if the pointwise wear equation has no solution. */
static int residual(fw_disc *c, const fw_fields *tr, double h, double *r,
                    int what) {
  fw_work *wk = &c->wk;
  int m = tr->m, n = m + 1, ic = c->mesh.ic;
  int s = fw_newton_matrix_stick(wk, m);
  double a = tr->a, gkt = c->gamma * c->kt;
  const double *p = wk->pc;
  assemble_kernel(c, tr);
  const double unit = 1.0, zero = 0.0;
  const int one = 1;
  /* K p: (6.2) needs every row, the slip (6.4) the slip zone's */
  int row0 = what == R_FIELDS ? ic + 1 : 0, rows = n - row0;
  if (rows > 0)
    dgemv_("N", &rows, &n, &unit, wk->K + row0, &n, p, &one, &zero,
           wk->kp + row0, &one, 1);
  fw_slip_sigma(c, n, wk->K, wk->kc, wk->kp, p, wk->qc, wk->sig);
  for (int i = 0; i < n; i++) {
    double w = 0, s = 0, dws = 0, dwp = 0, dwB = 0;
    if (i > ic) {
      double B = history(c, i, wk->t[i], m);
      if (fw_wear_point(B, h, gkt, p[i], wk->sig[i], &w, &s, &dws, &dwp,
                        &dwB))
        return -1;
    }
    wk->wc[i] = w;
    wk->sc[i] = s;
    wk->dws[i] = dws; /* dw_i/dsigma_i */
    wk->dwp[i] = dwp; /* dw_i/dp_i at fixed sigma */
    wk->rb[i] = dwB;  /* dw_i/dB_i, times dR_i/dw_i below */
  }
  /* sum_j (ka_j - K_ij) p_j = ka . p - (K p)_i */
  double kap = 0;
  for (int j = 0; j < n; j++) kap += wk->ka[j] * p[j];
  double load = 0, fa = c->prof.ops->f(c->prof.data, a);
  for (int i = 0; i < n; i++) {
    double cw = c->kappa * c->gamma * p[i] + (1 - c->gamma); /* dR_i/dw_i */
    wk->rb[i] *= cw;
    if (what == R_FIELDS) continue;
    double sum = kap - wk->kp[i];
    double w = wk->wc[i];
    r[i] = sum + c->kappa * c->gamma * w * p[i] + (1 - c->gamma) * w - fa +
           c->prof.ops->f(c->prof.data, wk->t[i]);
    double hl = (i > 0 ? wk->t[i] - wk->t[i - 1] : 0) + wk->t[i + 1] - wk->t[i];
    load += 0.5 * hl * p[i];
    if (what == R_JACOBIAN) {
      wk->dsl[i] = cw * wk->dws[i];
      if (i >= s) *fw_newton_matrix_entry(wk, m, s, n, i) = 0.5 * hl;
    }
  }
  if (what != R_FIELDS) r[n] = load - 0.5 * c->P;
  if (what == R_JACOBIAN) jacobian_p(c, m, s);
  return 0;
}

/* Move the active fixed nodes after a changed (hysteresis, see top). The
 * pressure of a joining node is read off the element it splits. */
static int update_active(const fw_disc *c, fw_fields *tr) {
  const double *X = c->mesh.X;
  double *p = c->wk.pc, b = fw_disc_b(c, tr->a);
  int M = c->mesh.M;
  if (tr->m < 1) return -1; /* no fixed node before b: no element */
  while (tr->m < M && b - X[tr->m] > JOIN * (X[tr->m] - X[tr->m - 1])) {
    int k = tr->m; /* p[k] is p_b now; the new node splits [X_{k-1}, b] */
    double pb = p[k];
    p[k] = p[k - 1] + (pb - p[k - 1]) * (X[k] - X[k - 1]) / (b - X[k - 1]);
    p[k + 1] = pb;
    tr->m++;
  }
  while (tr->m > c->mesh.ic + 2 &&
         b - X[tr->m - 1] < LEAVE * (X[tr->m - 1] - X[tr->m - 2])) {
    tr->m--;
    p[tr->m] = p[tr->m + 1];
  }
  if (tr->a >= X[M] || !(b > X[tr->m - 1])) return -1;
  return 0;
}

/* After convergence: scatter the collocation values into the state, step the
 * passive fixed nodes (inside the contact, not collocated) and clear the
 * nodes beyond it. */
static int finish(fw_disc *c, const fw_fields *cs, fw_fields *tr, double h) {
  fw_work *wk = &c->wk;
  const double *X = c->mesh.X;
  int m = tr->m, n = m + 1;
  double gkt = c->gamma * c->kt;
  memcpy(tr->p, wk->pc, (size_t)m * sizeof *tr->p);
  memcpy(tr->w, wk->wc, (size_t)m * sizeof *tr->w);
  memcpy(tr->s, wk->sc, (size_t)m * sizeof *tr->s);
  tr->pb = wk->pc[m];
  tr->wb = wk->wc[m];
  tr->sb = wk->sc[m];
  tr->s_edge = 0; /* slip at x = a: the row ka - kc of (6.4); p(a) = 0 */
  for (int j = 0; j < n; j++) tr->s_edge += (wk->ka[j] - wk->kc[j]) * wk->qc[j];
  wk->pc[n] = 0;
  int k = m;
  for (; k <= c->mesh.M && X[k] < tr->a; k++) {
    double sig = 0, w, s, dws, dwp, dwB, x = X[k];
    kernel_row(c, m, x, wk->G + (size_t)k * (wk->M + 1), wk->row);
    for (int j = 0; j < n; j++) sig += (wk->row[j] - wk->kc[j]) * wk->qc[j];
    int e = x < wk->t[m] ? m - 1 : m; /* element of t holding x */
    double p = wk->pc[e] + (wk->pc[e + 1] - wk->pc[e]) * (x - wk->t[e]) /
                               (wk->t[e + 1] - wk->t[e]);
    if (fw_wear_point(wk->bhist[k], h, gkt, p, sig, &w, &s, &dws, &dwp,
                      &dwB))
      return -1;
    tr->p[k] = p;
    tr->w[k] = w;
    tr->s[k] = s;
  }
  for (; k <= c->mesh.M; k++) {
    tr->p[k] = tr->s[k] = 0; /* out of contact: wear as committed */
    tr->w[k] = cs->w[k];
  }
  return 0;
}

/* Newton's direction: a fresh Jacobian factorised (FRESH), or the factors
 * of an older one reused (CHORD), both by newton_matrix.c. rhs holds the
 * residual on entry and the update on return. */
enum { FRESH, CHORD };

/* The residual into rhs and the Jacobian (the a-column by contact_da.c);
 * the work arrays are left at tr's point, where the Jacobian is
 * factorised. */
static int jacobian(fw_disc *c, fw_fields *tr, double h) {
  fw_work *wk = &c->wk;
  int m = tr->m, n = m + 1, s = fw_newton_matrix_stick(wk, m);
  if (residual(c, tr, h, wk->rhs, R_JACOBIAN)) return -1;
  fw_contact_da(c, tr, wk->r0);
  for (int i = 0; i <= n; i++)
    *fw_newton_matrix_entry(wk, m, s, i, n) = wk->r0[i];
  return 0;
}

int fw_contact_residual(fw_disc *c, const fw_fields *tr, double h, double *r) {
  return residual(c, tr, h, r, R_ONLY);
}

static int newton_direction(fw_disc *c, fw_fields *tr, double h, int mode,
                            fw_solver_stats *stats, char *msg) {
  fw_work *wk = &c->wk;
  int n1 = tr->m + 2, info = 0;
  if (mode == FRESH) {
    if (jacobian(c, tr, h)) return -1;
  } else if (residual(c, tr, h, wk->rhs, R_ONLY)) {
    return -1;
  }
  for (int i = 0; i < n1; i++) wk->rhs[i] = -wk->rhs[i];
  stats->iterations++;
  if (mode == FRESH) {
    stats->factorizations++;
    wk->lu_s = fw_newton_matrix_stick(wk, tr->m);
    info = fw_newton_matrix_factor(wk, tr->m, wk->lu_s);
    wk->lu_n = info == 0 ? n1 : 0;
    wk->lu_h = h;
    wk->lu_age = 0;
    if (info != 0)
      return fw_error(msg, FW_ERR_SINGULAR,
                      "contact Jacobian singular (dgetrf info = %d, n = %d)",
                      info, n1);
  }
  fw_newton_matrix_solve(wk, wk->rhs);
  return 0;
}

/* What to change after a failed step (dN > 0), or after the initial
 * contact (dN = 0). */
static const char *retry(double dN) {
  return dN > 0 ? ": retry with a smaller dN"
                : ": the initial contact; try more nodes";
}

double fw_newton_floor(const fw_mesh *mesh) {
  return FW_NEWTON_FLOOR * fmax(1.0, FW_NEWTON_H_REF / mesh->h_min);
}

/* The factors of the last Jacobian serve a new solve (modified Newton
 * across solves, as CVODE keeps its Newton matrix over steps) while they
 * are of the same size (no node joined or left: bordering the factors with
 * the joined nodes' rows and columns was measured not to pay, the bordered
 * iterations converging slower), the stage coefficient h moved by at most
 * LU_H_CHANGE of itself (CVODE's dgmax) and they served fewer than
 * LU_MAX_AGE solves (its msbp); slow contraction refreshes them within a
 * solve (CHORD_RATE), and a solve that fails on old factors is repeated
 * with fresh ones. */
#define LU_H_CHANGE 0.3
#define LU_MAX_AGE 20

/* How a solve (or an iteration after the node set changed) starts. */
static int start_mode(const fw_work *wk, int m, double h) {
  int ok = wk->lu_n == m + 2 && wk->lu_age < LU_MAX_AGE && h > 0 &&
           fabs(h - wk->lu_h) <= LU_H_CHANGE * wk->lu_h;
  return ok ? CHORD : FRESH;
}

static int newton(fw_disc *c, const fw_fields *cs, fw_fields *tr, double h,
                  double dN, double tol, int *stale, fw_solver_stats *stats,
                  char *msg) {
  fw_work *wk = &c->wk;
  double prev_step = HUGE_VAL, stagnant = fw_newton_floor(&c->mesh);
  /* the kernel's logarithms at the moving nodes taken afresh at the first
   * guess (kernel_near.c): a solve's result does not depend on the solves
   * before it, a refused one's included */
  for (int i = 0; i <= c->mesh.M; i++) {
    fw_kernel_near_reset(&wk->nb[i]);
    fw_kernel_near_reset(&wk->na[i]);
  }
  memcpy(wk->pc, tr->p, (size_t)tr->m * sizeof *wk->pc);
  wk->pc[tr->m] = tr->pb;
  /* the node set of the guess's a (a predicted a may have moved b past a
   * node), so that Newton starts on the right set */
  if (update_active(c, tr))
    return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                    "the first guess a = %.6g leaves the mesh (dN = %.6g)",
                    tr->a * c->Lx, dN);
  int mode = *stale ? start_mode(wk, tr->m, h) : FRESH;
  *stale = mode != FRESH;
  wk->lu_age++;
  for (int it = 1; it <= NEWTON_MAXIT; it++) {
    int m = tr->m, n = m + 1;
    int st = newton_direction(c, tr, h, mode, stats, msg);
    if (st < 0)
      return fw_error(msg, FW_ERR_STEP_REJECTED,
                      "block dN = %.6g too large for the third-body term "
                      "(1 - dN K_w gamma k_t p^2 <= 0): use a smaller dN", dN);
    if (st) return st;
    double step = 0;
    for (int j = 0; j < n; j++) {
      wk->pc[j] += wk->rhs[j];
      step = fmax(step, fabs(wk->rhs[j]));
    }
    tr->a += wk->rhs[n];
    step = fmax(step, fabs(wk->rhs[n]));
    if (!isfinite(step) || update_active(c, tr))
      return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                      "Newton left the mesh at iteration %d (a = %.6g of "
                      "mesh end %.6g, dN = %.6g)%s",
                      it, tr->a * c->Lx,
                      c->xmax * c->Lx, dN, retry(dN));
    /* Converged when the error left after this step, estimated from the
     * contraction rate rho = step/prev_step as step rho/(1 - rho), is below
     * the tolerance, or when the steps stagnate at the rounding floor of the
     * kernel sums (1e-11 at N = 0, up to 1e-9 near steady state, where the
     * slip-zone pressure vanishes and the edge is weakly determined, at
     * n = 200 in the paper's case; 1e-9 at N = 0 for Q* / (mu P) = 1e-3 at
     * n = 763), or when they alternate between two iterates (rho ~ 1) no
     * farther apart than KINK_FLOOR: the residual has kinks in a of that
     * size (the wear history at the new b is interpolated across the last
     * b, a node of it, and a block of dN -> 0 puts the two on top of each
     * other). */
    double rho = step / prev_step;
    /* stagnation is told from an old Jacobian's slow contraction only on
     * a fresh one */
    int done = step <= tol ||
               (it > 1 && rho < 1 && step * rho / (1 - rho) <= tol) ||
               (mode == FRESH && step <= stagnant && rho > 0.25) ||
               (mode == FRESH && it > 4 && step <= fmax(KINK_FLOOR, stagnant) &&
                fabs(rho - 1) < 0.1);
    prev_step = step;
    /* chord steps while they contract fast; a new Jacobian otherwise or when
     * the node set changed */
    mode = rho > CHORD_RATE ? FRESH
           : tr->m != m     ? start_mode(wk, tr->m, h)
                            : CHORD;
    if (done && tr->m == m) {
      tr->newton_iters = it;
      /* w, s at the final (p, a) */
      if (residual(c, tr, h, wk->rhs, R_FIELDS) || finish(c, cs, tr, h))
        return fw_error(msg, FW_ERR_STEP_REJECTED,
                        "block dN = %.6g too large for the third-body term: "
                        "use a smaller dN", dN);
      /* a caller's profile function that failed anywhere in the solve */
      return c->prof.ops->status(c->prof.data, msg);
    }
  }
  return fw_error(msg, FW_ERR_NO_CONVERGENCE,
                  "Newton did not converge in %d iterations (dN = %.6g)%s",
                  NEWTON_MAXIT, dN, retry(dN));
}

int fw_contact_solve(fw_disc *c, const fw_fields *cs, fw_fields *tr,
                     double h, double dN, double tol, fw_solver_stats *stats,
                     char *msg) {
  double a = tr->a;
  int m = tr->m, stale = 1;
  int st = newton(c, cs, tr, h, dN, tol, &stale, stats, msg);
  if (st == FW_ERR_NO_CONVERGENCE && stale) {
    tr->a = a;
    tr->m = m;
    stale = 0;
    st = newton(c, cs, tr, h, dN, tol, &stale, stats, msg);
  }
  return st;
}

/* R_i depends on the history term B_i through w_i (residual: rb); the
 * change of B at b is interpolated from the fixed nodes'; J (dp, da) =
 * -rb dw, the load row unchanged. */
int fw_contact_response(fw_disc *c, const fw_fields *tr, double *dw,
                        double *da) {
  fw_work *wk = &c->wk;
  int m = tr->m, n = m + 1, n1 = n + 1;
  if (wk->lu_n != n1) return -1;
  double dwb = fw_fields_interp(c->mesh.M + 1, c->mesh.X, dw, wk->t[m]);
  for (int i = 0; i < n; i++) wk->rhs[i] = -wk->rb[i] * (i < m ? dw[i] : dwb);
  wk->rhs[n] = 0;
  fw_newton_matrix_solve(wk, wk->rhs);
  for (int i = 0; i <= c->mesh.M; i++) dw[i] = i < m ? wk->rhs[i] : 0;
  *da = wk->rhs[n];
  return 0;
}
