/* The Newton matrix's column in a: dR/da of the cycle equations (contact.c)
 * at fixed nodal pressures, at the point the residual has just evaluated
 * (its work arrays).
 *
 * a moves the last two nodes, b = a - delta(a) (db/da = beta) and a itself;
 * the pressures at the fixed nodes and at b stay. With the collocation rows
 *   R_i = ka . p - (K p)_i + kappa gamma w_i p_i + (1 - gamma) w_i - f(a)
 *         + f(t_i)                                                    (6.2)
 * and w_i the pointwise wear (6.3) of sigma_i = (K q)_i - kc . q (6.4) and
 * of the history B_i (at b interpolated at x = b),
 *   dR_i/da = dka . p - (dK p)_i + dR_i/dw_i (dw/dsigma dsigma_i/da
 *             + dw/dB dB_i/da) - f'(a) + [i = m] beta f'(b),
 *   dR_load/da = (beta p_{m-1} + p_m) / 2.
 * The kernel rows are sums of element slopes S_k = (g_{k+1} - g_k) / h_k of
 * g(x, t_k) = G2(x - t_k) + G2(x + t_k) (kernel.c), so
 *   dS_k = (dg_{k+1} - dg_k - S_k (dt_{k+1} - dt_k)) / h_k,
 * with dg from G2'(u) = u (ln|u| - 1): at the fixed rows x = X_i only the
 * columns of the elements next to b and a move, g(X_i, b) and g(X_i, a)
 * moving by beta dg/dt and dg/dt; the rows at x = b, a (every column) and
 * x = c* take the same slopes of the whole row. The logarithms of the fixed
 * rows' dg/dt are the kernel's own at the moving nodes (kernel_near.c); the
 * profile's slope f' and beta (fw_disc_b) and the history's slope at b are
 * central differences (f is the profile backend's, a table or a caller's
 * function; B is piecewise linear). The residual's difference quotient in
 * a, which this column replaces, took a residual more per Jacobian. */
#include <math.h>
#include "fw_disc.h"

/* G2'(u) = u ln|u| - u. */
static double G1(double u) { return u == 0.0 ? 0.0 : u * (log(fabs(u)) - 1); }

/* d/da of a kernel row on the nodes t[0..m+1] (fixed, then b, a) from the
 * values g[k] = g(x, t_k) and their derivatives dg[k] (x moving too):
 * drow[0..m], the row having m + 1 entries (p(a) = 0). */
static void row_da(int m, const double *t, const double *g, const double *dg,
                   double beta, double *drow) {
  double prev = 0;
  for (int k = 0; k <= m; k++) {
    double h = t[k + 1] - t[k];
    double dt = (k + 1 == m ? beta : k == m ? 1 - beta : 0);
    double dS = dg[k + 1] - dg[k];
    if (dt != 0) dS -= (g[k + 1] - g[k]) / h * dt;
    dS /= h;
    drow[k] = dS - prev;
    prev = dS;
  }
}

/* The values g(x, t_k) of a row and their derivatives: the fixed nodes'
 * from vals and dvals (NULL: no change), the moving nodes' here, x moving
 * by dx per unit change of a. */
static void row_values(const fw_work *wk, int m, double x, double dx,
                       const double *vals, const double *dvals, double beta,
                       double *g, double *dg) {
  const double *t = wk->t;
  for (int k = 0; k < m; k++) {
    g[k] = vals[k];
    dg[k] = dvals ? dvals[k] : 0;
  }
  for (int k = m; k <= m + 1; k++) {
    double dt = k == m ? beta : 1;
    g[k] = fw_kernel_g(x, t[k]);
    dg[k] = G1(x - t[k]) * (dx - dt) + G1(x + t[k]) * (dx + dt);
  }
}

static double dot(int n, const double *u, const double *v) {
  double s = 0;
  for (int j = 0; j < n; j++) s += u[j] * v[j];
  return s;
}

void fw_contact_da(fw_disc *c, const fw_fields *tr, double *col) {
  fw_work *wk = &c->wk;
  const fw_profile_ops *f = c->prof.ops;
  void *fd = c->prof.data;
  int m = tr->m, n = m + 1, ic = c->mesh.ic;
  const double *t = wk->t, *p = wk->pc, *X = c->mesh.X;
  double a = tr->a, b = t[m], e = 1e-7 * a;
  double beta = (fw_disc_b(c, a + e) - fw_disc_b(c, a - e)) / (2 * e);
  double *g = wk->da_g, *dg = wk->da_dg, *drow = wk->da_row;
  /* the fixed rows: dg/dt at b and a by the kernel's logarithms there */
  for (int i = 0; i < m; i++) {
    wk->da_gb[i] = beta * fw_kernel_g_near_dt(&wk->nb[i], t[i], b);
    wk->da_ga[i] = fw_kernel_g_near_dt(&wk->na[i], t[i], a);
  }
  /* ka . p (x = a), kc . q (x = c*), and the row of b */
  row_values(wk, m, a, 1, wk->ga, wk->da_ga, beta, g, dg);
  row_da(m, t, g, dg, beta, drow);
  double dkap = dot(n, drow, p);
  row_values(wk, m, c->cstar, 0, wk->G + (size_t)ic * (wk->M + 1), NULL,
             beta, g, dg);
  row_da(m, t, g, dg, beta, drow);
  double dkq = dot(n, drow, wk->qc);
  row_values(wk, m, b, beta, wk->gb, wk->da_gb, beta, g, dg);
  row_da(m, t, g, dg, beta, drow);
  double dkp_b = dot(n, drow, p), dkqs_b = dot(ic, drow, c->qstar);
  /* the profile's and the history's slopes */
  double dfa = (f->f(fd, a + e) - f->f(fd, a - e)) / (2 * e);
  double dfb = (f->f(fd, b + beta * e) - f->f(fd, b - beta * e)) / (2 * e);
  double dBb = (fw_mesh_interp(&c->mesh, wk->bhist, wk->b_hist, wk->Bb,
                               b + beta * e) -
                fw_mesh_interp(&c->mesh, wk->bhist, wk->b_hist, wk->Bb,
                               b - beta * e)) /
               (2 * e);
  double h1 = b - X[m - 1], h2 = a - b;
  for (int i = 0; i < n; i++) {
    double dkp;
    if (i < m) { /* columns m - 1, m: the elements [X_{m-1}, b], [b, a] */
      const double *gi = wk->G + (size_t)i * (wk->M + 1);
      double S1 = (wk->gb[i] - gi[m - 1]) / h1, S2 = (wk->ga[i] - wk->gb[i]) / h2;
      double dS1 = (wk->da_gb[i] - S1 * beta) / h1;
      double dS2 = (wk->da_ga[i] - wk->da_gb[i] - S2 * (1 - beta)) / h2;
      dkp = dS1 * p[m - 1] + (dS2 - dS1) * p[m];
    } else {
      dkp = dkp_b;
    }
    double cw = c->kappa * c->gamma * p[i] + (1 - c->gamma); /* dR/dw */
    double dsig = i > ic ? dkp - (i == m ? dkqs_b : 0) - dkq : 0;
    col[i] = dkap - dkp + cw * wk->dws[i] * dsig - dfa;
    if (i == m) col[i] += wk->rb[m] * dBb + dfb; /* B and f at x = b */
  }
  col[n] = 0.5 * (beta * p[m - 1] + p[m]);
}
