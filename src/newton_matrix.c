/* The Newton matrix of the cycle equations (contact.c), factorised through
 * its stick block.
 *
 * Order the unknowns as the stick zone's nodal pressures p_S (S: the fixed
 * nodes 0..ic, no wear there) and the rest p_R, a (the slip zone, the moving
 * nodes, the half-width), the equations alike (the load row with R). The
 * stick rows of (6.2) are linear in p with no wear term, so
 *   J_SS = 1 ka_S^T - Kfix_SS
 * with Kfix_SS the log kernel of the fixed nodes against their own hat
 * functions, a constant of the case (all of it inside the contact while the
 * node ic + 1 is active). Its inverse is taken once (dgetrf, dgetri: the
 * solves with it are products, dgemv's speed rather than the triangular
 * solves' at these sizes); the rank-one change in ka is Sherman-Morrison's,
 *   J_SS^-1 z = B^-1 z - g (ka_S . B^-1 z) / (1 + ka_S . g),
 *   B = -Kfix_SS, g = B^-1 1,
 * and the matrix factorised per Newton refresh is the Schur complement
 *   Sc = J_RR - J_RS Y,  Y = J_SS^-1 J_SR.
 * Y and J_RS Y are formed in O(|S| |R|): the columns of J_SR at fixed nodes
 * j <= m - 2 are 1 ka_j - Kfix_Sj, whose B^-1 (the table C below) is of the
 * case, and J_RS's rows at the fixed slip nodes are
 *   ka_S - (1 - d_i) Kfix_iS - d_i kc_S,  d_i = dR_i/dw_i dw_i/dsigma_i
 * (6.3), (6.4), whose kernel part against C is the table T of the case; only
 * the columns of b, a and the half-width (J_SR's last three), the row of b
 * and the load row are multiplied out. A solve is the block elimination
 *   y_S = J_SS^-1 r_S,  Sc x_R = r_R - J_RS y_S,  x_S = y_S - Y x_R. */
#include <stdlib.h>
#include <string.h>
#include "fw_disc.h"

int fw_newton_matrix_setup(fw_work *wk, const fw_mesh *mesh) {
  int M = mesh->M, s = mesh->ic + 1, nf = M + 1, nr = M - s, nc = M - 1 - s;
  int info = 0, one = 1;
  const double unit = 1.0, zero = 0.0;
  size_t S = (size_t)(s > 0 ? s : 0), rmax = (size_t)M + 3;
  wk->ns = 0;
  if (s < 1 || nc < 1) return FW_OK; /* no stick block: plain LU */
  wk->F = malloc(S * S * sizeof *wk->F);
  wk->fpiv = malloc(S * sizeof *wk->fpiv);
  wk->g = malloc(S * sizeof *wk->g);
  wk->kaS = malloc(S * sizeof *wk->kaS);
  wk->C = malloc(S * (size_t)nc * sizeof *wk->C);
  wk->v = malloc((size_t)nr * sizeof *wk->v);
  wk->T = malloc((size_t)nr * (size_t)nc * sizeof *wk->T);
  wk->Y = malloc(S * rmax * sizeof *wk->Y);
  wk->E = malloc((3 * S + rmax) * sizeof *wk->E);
  wk->Jsf = malloc(3 * S * sizeof *wk->Jsf);
  wk->nmw = malloc((4 * rmax + 2 * S + 3 * (size_t)M) * sizeof *wk->nmw);
  if (!(wk->F && wk->fpiv && wk->g && wk->kaS && wk->C && wk->v && wk->T &&
        wk->Y && wk->E && wk->Jsf && wk->nmw))
    return FW_ERR_NOMEM;
  for (int j = 0; j < s; j++)
    memcpy(wk->F + (size_t)j * S, wk->Kfix + (size_t)j * nf, S * sizeof *wk->F);
  dgetrf_(&s, &s, wk->F, &s, wk->fpiv, &info);
  if (info != 0) return FW_OK; /* singular stick block: plain LU */
  dgetri_(&s, wk->F, &s, wk->fpiv, wk->nmw, &s, &info);
  if (info != 0) return FW_OK;
  for (int i = 0; i < s; i++) { /* g = B^-1 1 = -F^-1 1 */
    wk->g[i] = 0;
    for (int j = 0; j < s; j++) wk->g[i] -= wk->F[i + (size_t)j * S];
  }
  /* C = F^-1 Kfix_{S, j} for j = s..M-2: B^-1 (-Kfix_Sj) */
  dgemm_("N", "N", &s, &nc, &s, &unit, wk->F, &s, wk->Kfix + (size_t)s * nf,
         &nf, &zero, wk->C, &s, 1, 1);
  /* v = Kfix_{R,S} g and T = Kfix_{R,S} C on the fixed rows s..M-1 */
  dgemv_("N", &nr, &s, &unit, wk->Kfix + s, &nf, wk->g, &one, &zero, wk->v,
         &one, 1);
  dgemm_("N", "N", &nr, &nc, &s, &unit, wk->Kfix + s, &nf, wk->C, &s, &zero,
         wk->T, &nr, 1, 1);
  wk->ns = s;
  return FW_OK;
}

int fw_newton_matrix_stick(const fw_work *wk, int m) {
  return wk->ns > 0 && wk->ns <= m - 1 ? wk->ns : 0;
}

/* The Schur complement into J (holding J_RR), with Y, what J_RS is made of
 * (E) and the Sherman-Morrison terms kept for the solves. */
static void schur(fw_work *wk, int m, int s) {
  int n = m + 1, r = n + 1 - s, nf = wk->M + 1, nr = wk->M - s;
  int nfix = m - s, three = 3, one = 1;
  const double unit = 1.0, zero = 0.0, minus = -1.0;
  const double *ka = wk->ka, *kc = wk->kc, *t = wk->t, *g = wk->g;
  double *Y = wk->Y, *J = wk->J, *E = wk->E;
  double *beta = wk->nmw, *gam = beta + r, *kbY = gam + r, *lam = kbY + r;
  double *vb = lam + r, *vl = vb + s, *Pf = vl + s;
  /* X = B^-1 J_SR: the fixed columns from the table, the last three
   * solved (Jsf) */
  for (int j = s; j <= m - 2; j++) {
    double kj = ka[j], *Yj = Y + (size_t)(j - s) * s;
    const double *Cj = wk->C + (size_t)(j - s) * s;
    for (int i = 0; i < s; i++) Yj[i] = kj * g[i] + Cj[i];
  }
  double *Y3 = Y + (size_t)(m - 1 - s) * s; /* X, then Y */
  dgemm_("N", "N", &s, &three, &s, &minus, wk->F, &s, wk->Jsf, &s, &zero, Y3,
         &s, 1, 1);
  /* Y = X - g beta^T, beta = X^T ka_S / (1 + ka_S . g) = Y^T ka_S */
  double den = 1.0;
  for (int i = 0; i < s; i++) den += ka[i] * g[i];
  dgemv_("T", &s, &r, &unit, Y, &s, ka, &one, &zero, beta, &one, 1);
  for (int j = 0; j < r; j++) {
    double bj = beta[j] /= den; /* a local: the loop vectorises */
    double *Yj = Y + (size_t)j * s;
    for (int i = 0; i < s; i++) Yj[i] -= bj * g[i];
  }
  wk->sm_den = den;
  memcpy(wk->kaS, ka, (size_t)s * sizeof *ka);
  /* the row of b and the load row on the stick columns; their products and
   * kc's with Y */
  for (int j = 0; j < s; j++) {
    vb[j] = wk->K[m + (size_t)j * n];
    vl[j] = 0.5 * ((j > 0 ? t[j] - t[j - 1] : 0) + t[j + 1] - t[j]);
  }
  dgemv_("T", &s, &r, &unit, Y, &s, kc, &one, &zero, gam, &one, 1);
  dgemv_("T", &s, &r, &unit, Y, &s, vb, &one, &zero, kbY, &one, 1);
  dgemv_("T", &s, &r, &unit, Y, &s, vl, &one, &zero, lam, &one, 1);
  /* Kfix_{R,S} Y at the fixed slip rows for the last three columns */
  if (nfix > 0)
    dgemm_("N", "N", &nfix, &three, &s, &unit, wk->Kfix + s, &nf, Y3, &s,
           &zero, Pf, &nfix, 1, 1);
  const double *dsl = wk->dsl + s, *v = wk->v;
  for (int j = 0; j < r; j++) {
    int jj = j + s, fixed = jj <= m - 2;
    /* Kfix_iS Y_j = cj v_i + Pj_i */
    double cj = fixed ? ka[jj] - beta[j] : 0, bj = beta[j], gj = gam[j];
    const double *Pj = fixed ? wk->T + (size_t)(jj - s) * nr
                             : Pf + (size_t)(jj - (m - 1)) * nfix;
    double *Jj = J + (size_t)j * r;
    for (int i = 0; i < nfix; i++)
      Jj[i] -= bj - (1 - dsl[i]) * (cj * v[i] + Pj[i]) - dsl[i] * gj;
    double d = wk->dsl[m];
    J[(m - s) + (size_t)j * r] -= beta[j] - (1 - d) * kbY[j] - d * gam[j];
    J[(n - s) + (size_t)j * r] -= lam[j];
  }
  /* J_RS's rows (fw_newton_matrix_solve multiplies them out): ka_S, kc_S,
   * the rows of b and of the load on the stick columns, and the d_i */
  double *kcS = E, *vbS = kcS + s, *vlS = vbS + s, *dR = vlS + s;
  memcpy(kcS, kc, (size_t)s * sizeof *kc);
  memcpy(vbS, vb, (size_t)s * sizeof *vb);
  memcpy(vlS, vl, (size_t)s * sizeof *vl);
  memcpy(dR, wk->dsl + s, (size_t)(m + 1 - s) * sizeof *dR);
}

int fw_newton_matrix_factor(fw_work *wk, int m, int s) {
  int r = m + 2 - s, info = 0;
  if (s > 0) schur(wk, m, s);
  dgetrf_(&r, &r, wk->J, &r, wk->ipiv, &info);
  return info;
}

void fw_newton_matrix_solve(fw_work *wk, double *rhs) {
  int s = wk->lu_s, r = wk->lu_n - s, one = 1, info = 0;
  const double unit = 1.0, zero = 0.0, minus = -1.0;
  if (s > 0) { /* y_S = J_SS^-1 r_S; r_R -= J_RS y_S */
    double *z = wk->nmw, c = 0; /* z = B^-1 r_S */
    dgemv_("N", &s, &s, &minus, wk->F, &s, rhs, &one, &zero, z, &one, 1);
    for (int i = 0; i < s; i++) c += wk->kaS[i] * z[i];
    c /= wk->sm_den;
    for (int i = 0; i < s; i++) rhs[i] = z[i] - c * wk->g[i];
    /* J_RS y_S: the fixed slip rows ka_S . y - (1 - d_i) Kfix_iS y -
     * d_i kc_S . y, the row of b likewise with its own kernel row, the load
     * row vl_S . y (schur) */
    const double *kcS = wk->E, *vbS = kcS + s, *vlS = vbS + s, *dR = vlS + s;
    int m = wk->lu_n - 2, nfix = m - s, nf = wk->M + 1;
    double A = 0, C = 0, Vb = 0, Vl = 0, *u = z;
    for (int i = 0; i < s; i++) {
      A += wk->kaS[i] * rhs[i];
      C += kcS[i] * rhs[i];
      Vb += vbS[i] * rhs[i];
      Vl += vlS[i] * rhs[i];
    }
    if (nfix > 0)
      dgemv_("N", &nfix, &s, &unit, wk->Kfix + s, &nf, rhs, &one, &zero, u,
             &one, 1);
    for (int i = 0; i < nfix; i++)
      rhs[s + i] -= A - (1 - dR[i]) * u[i] - dR[i] * C;
    rhs[m] -= A - (1 - dR[nfix]) * Vb - dR[nfix] * C;
    rhs[m + 1] -= Vl;
  }
  dgetrs_("N", &r, &one, wk->J, &r, wk->ipiv, rhs + s, &r, &info, 1);
  if (s > 0) /* x_S = y_S - Y x_R */
    dgemv_("N", &s, &r, &minus, wk->Y, &s, rhs + s, &one, &unit, rhs, &one, 1);
}
