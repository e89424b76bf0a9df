/* The table of the error estimates against the true errors (not a test: a
 * measurement, minutes long; its numbers are quoted in test_estimates.c).
 *
 *   build/tests/verify/estimate_table [max_n]    (default max_n = 100)
 *
 * For each case, n = 50, 100, ... up to max_n, and FW_RTOL = 1e-2 .. 1e-6,
 * a BDF2 run of fw_advance to N = 1e2, 1e3, 1e4, 1e5; at each N the
 * estimates FW_ERROR_TIME, MESH and TOTAL of a, W, (1 - gamma) W, max p and
 * of the fields p, q, w (the maximum over 40 points of [0, 0.98 a(0)],
 * 0.03 a(0) away from c*) against the true errors:
 *   time  against the same n at FW_RTOL = 1e-8;
 *   mesh  against the Richardson limit of the runs on the mesh of n refined
 *         0, 1, 2 times (FW_MESH_REFINE: 2n and 4n elements nested in it;
 *         FW_RTOL = 1e-8) with their observed order (clipped to [1, 2]);
 *   total against that limit.
 * One line per (case, n, rtol, N, quantity, kind): estimate, true error,
 * ratio; "-" where the true error is below the references' resolution
 * (1e-7 of the value for time, the spread of the mesh references for mesh). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "fretwear.h"

#define NPT 40
#define NN 4
#define NQ 7 /* a, W, W_removed, p_max, p, q, w */
static const double NS[NN] = {1e2, 1e3, 1e4, 1e5};
static const char *QN[NQ] = {"a", "W", "W_rem", "p_max", "p", "q", "w"};

typedef struct {
  const char *what;
  double Q, d, gamma, kappa, kt;
} tcase;

static const tcase CASES[] = {
    {"paper g0 Q.31e-5", 0.31e-5, 0.002, 0, 1.1, 0.57},
    {"paper g.5 Q.31e-5", 0.31e-5, 0.002, 0.5, 1.1, 0.57},
    {"paper g0 Q.788e-6", 0.788e-6, 0.002, 0, 1.1, 0.57},
    {"Hertz g0", 0.31e-5, 0.0, 0, 1.1, 0.57},
    {"Q*/muP=.99", 0.01 * 0.631e-5, 0.002, 0, 1.1, 0.57},
    {"soft layer g.9", 0.31e-5, 0.002, 0.9, 300, 300},
};

static fw_case *make(const tcase *t, int n, int refine, double rtol) {
  fw_params *p = NULL;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
  fw_params_set(p, FW_P_BAR, 0.631e-5);
  fw_params_set(p, FW_Q_BAR, t->Q);
  fw_params_set(p, FW_KW_BAR, 0.0495);
  fw_params_set(p, FW_D_BAR, t->d);
  fw_params_set(p, FW_GAMMA, t->gamma);
  fw_params_set(p, FW_KAPPA_BAR, t->kappa);
  fw_params_set(p, FW_KT_BAR, t->kt);
  fw_params_set(p, FW_NODES, n);
  fw_params_set(p, FW_MESH_REFINE, refine);
  fw_params_set(p, FW_RTOL, rtol);
  fw_params_set(p, FW_SCHEME, FW_SCHEME_BDF2);
  fw_case *c = NULL;
  if (fw_case_create(p, &c)) {
    fprintf(stderr, "%s\n", fw_params_errmsg(p));
    exit(1);
  }
  fw_params_destroy(p);
  return c;
}

/* values[q][k]: scalars in k = 0, fields at the NPT points */
typedef struct { double v[NQ][NPT]; } vals;

static void points(fw_case *c, double *x, int *use) {
  double a0, cs;
  fw_get_scalar(c, FW_SCALAR_A0, &a0);
  fw_get_scalar(c, FW_SCALAR_C_STAR, &cs);
  for (int k = 0; k < NPT; k++) {
    x[k] = 0.98 * a0 * k / (NPT - 1);
    use[k] = fabs(x[k] - cs) > 0.03 * a0;
  }
}

static void values(fw_case *c, const double *x, vals *V) {
  fw_get_scalar(c, FW_SCALAR_A, &V->v[0][0]);
  fw_get_scalar(c, FW_SCALAR_W, &V->v[1][0]);
  fw_get_scalar(c, FW_SCALAR_W_REMOVED, &V->v[2][0]);
  fw_get_scalar(c, FW_SCALAR_P_MAX, &V->v[3][0]);
  fw_get_pressure(c, NPT, x, V->v[4]);
  fw_get_shear(c, NPT, x, V->v[5]);
  fw_get_wear(c, NPT, x, V->v[6]);
}

static void estimates(fw_case *c, const double *x, fw_error_kind kind, vals *E) {
  const fw_scalar sk[4] = {FW_SCALAR_A, FW_SCALAR_W, FW_SCALAR_W_REMOVED,
                           FW_SCALAR_P_MAX};
  for (int q = 0; q < 4; q++) fw_get_scalar_error(c, sk[q], kind, &E->v[q][0]);
  const fw_field fk[3] = {FW_FIELD_PRESSURE, FW_FIELD_SHEAR, FW_FIELD_WEAR};
  for (int q = 0; q < 3; q++) fw_get_field_error(c, fk[q], kind, NPT, x, E->v[4 + q]);
}

/* max over the used points (scalars: k = 0) */
static double qmax(int q, const double *v, const int *use) {
  if (q < 4) return fabs(v[0]);
  double m = 0;
  for (int k = 0; k < NPT; k++)
    if (use[k]) m = fmax(m, fabs(v[k]));
  return m;
}

static vals REF[3][NN]; /* n, 2n, 4n at rtol 1e-8 */

int main(int argc, char **argv) {
  int max_n = argc > 1 ? atoi(argv[1]) : 100;
  const double rtols[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
  const char *kn[3] = {"time", "mesh", "total"};
  double x[NPT];
  int use[NPT];
  printf("case | n | rtol | N | quantity | kind | estimate | true | ratio\n");
  for (size_t ic = 0; ic < sizeof CASES / sizeof CASES[0]; ic++) {
    const tcase *t = &CASES[ic];
    for (int n = 50; n <= max_n; n *= 2) {
      for (int r = 0; r < 3; r++) {
        fw_case *c = make(t, n, r, 1e-8);
        if (r == 0) points(c, x, use);
        for (int j = 0; j < NN; j++) {
          if (fw_advance(c, NS[j])) { fprintf(stderr, "ref failed\n"); exit(1); }
          values(c, x, &REF[r][j]);
        }
        fw_case_destroy(c);
      }
      for (size_t ir = 0; ir < sizeof rtols / sizeof rtols[0]; ir++) {
        fw_case *c = make(t, n, 0, rtols[ir]);
        for (int j = 0; j < NN; j++) {
          if (fw_advance(c, NS[j]) || fw_estimate_mesh_error(c)) {
            printf("%s | %d | %g | %g | run failed: %s\n", t->what, n,
                   rtols[ir], NS[j], fw_case_errmsg(c));
            break;
          }
          vals V, E[3];
          values(c, x, &V);
          for (int k = 0; k < 3; k++) estimates(c, x, (fw_error_kind)k, &E[k]);
          for (int q = 0; q < NQ; q++) {
            if (q == 3 && NS[j] > 1e3) continue; /* max p: no mesh limit */
            int np = q < 4 ? 1 : NPT;
            double tt[NPT], tm[NPT], tl[NPT], res_m = 0;
            for (int k = 0; k < np; k++) {
              double y = V.v[q][k], y1 = REF[0][j].v[q][k],
                     y2 = REF[1][j].v[q][k], y4 = REF[2][j].v[q][k];
              double d1 = y1 - y2, d2 = y2 - y4;
              double pw = d2 != 0 && d1 != 0 ? log2(fabs(d1 / d2)) : 2;
              pw = fmin(2, fmax(1, pw));
              double lim = y4 - d2 / (pow(2, pw) - 1);
              tt[k] = y - y1;
              tm[k] = y1 - lim;
              tl[k] = y - lim;
              res_m = fmax(res_m, fabs(d2));
            }
            double scale = qmax(q, V.v[q], use);
            double tr[3] = {qmax(q, tt, use), qmax(q, tm, use), qmax(q, tl, use)};
            double resol[3] = {1e-7 * scale, res_m / 3, res_m / 3};
            for (int k = 0; k < 3; k++) {
              double est = qmax(q, E[k].v[q], use);
              if (tr[k] > resol[k])
                printf("%s | %d | %g | %g | %s | %s | %.3g | %.3g | %.3g\n",
                       t->what, n, rtols[ir], NS[j], QN[q], kn[k], est, tr[k],
                       est / tr[k]);
              else
                printf("%s | %d | %g | %g | %s | %s | %.3g | %.3g | -\n",
                       t->what, n, rtols[ir], NS[j], QN[q], kn[k], est, tr[k]);
            }
          }
        }
        fflush(stdout);
        fw_case_destroy(c);
      }
    }
  }
  return 0;
}
