/* Unit tests of subsurface.c through fw_cycle_get_stress(_history): the
 * stresses below the surface over the load cycle.
 *
 * Independent references (none uses the element integrals):
 *  - the Hertz cylinder (d = 0) at N = 0 against McEwen's closed form
 *    (Johnson, Contact Mechanics, 7.2) for the normal part and, for the
 *    Mindlin-Deresiewicz shear (Hertz-shaped shears of half-widths a, c*
 *    and c'), its tangential counterpart, every instant of both branches;
 *    the tangential sigma_x is taken with the sign that gives sigma_x(x, 0)
 *    = -(2/pi) PV int q / (x - s) ds = -2 q0 x / a (the closed-form Hilbert
 *    transform), the convention of the whole API;
 *  - the flat punch with rounded edges at N = 0 against GSL quadrature of
 *    Johnson's integrals (2.23) of the closed-form tractions (C1) over the
 *    cycle (p' = pi(x, c'), c' from the half-width equation (7.2));
 *  - equilibrium at depth on a worn state and at N = infinity, at every
 *    instant: int sigma_zz dx = -P, int tau_xz dx = -Q (x = z tan theta,
 *    midpoint rule in theta, where both integrands are smooth and bounded);
 *  - continuity as z -> 0 with the surface getters (sigma_xx at Q*, -p and
 *    -mu q), at N = 0, worn and N = infinity (sigma_inf);
 *  - the far field against the Flamant point-force solution;
 *  - symmetry: reloading at (x, Q) mirrors unloading at (-x, -Q). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

#define MU 0.5
#define NU 0.3
/* measured at n = 200 (test_hertz_mcewen, test_flat_punch_quadrature) */
#define HERTZ_ERR_200 1.32e-4
#define PUNCH_ERR_200 2.37e-5
#define INF_ERR_200 8.8e-5
/* equilibrium: the load condition holds to Newton's floor */
#define EQ_TOL FW_NEWTON_FLOOR

static fw_case *make(double d, int n, double N) {
  fw_case *c = fwt_paper_case_at(d, MU, n, N);
  assert_non_null(c);
  return c;
}

/* Load ratio of instant j of M on a branch (fretwear.h). */
static double ratio(int br, int j, int M) {
  double r = j + 1 == M ? -1.0 : 1.0 - 2.0 * j / (M - 1);
  return br == 0 ? r : -r;
}

/* The resultants of the discrete tractions: P = int p (the load condition
 * holds to Newton's tolerance), Q* = int q at Q* (trapezoids on the nodes:
 * exact); at N = infinity P = Q* / mu + int pi(x, c*), the bounded part on
 * the mesh nodes (cycle_case.c), and Q* / mu = P-bar - Q-bar. */
static void loads(fw_case *c, double *P, double *Qs) {
  if (c->at_infinity) {
    double b = 0;
    for (int j = 0; j < c->disc.mesh.ic; j++)
      b += (c->disc.qstar[j] + (j + 1 < c->disc.mesh.ic ? c->disc.qstar[j + 1] : 0)) *
           (c->disc.mesh.X[j + 1] - c->disc.mesh.X[j]);
    *Qs = MU * (FWT_P_BAR - FWT_Q_BAR_HI);
    *P = FWT_P_BAR - FWT_Q_BAR_HI + b * c->a0 * c->a0;
    return;
  }
  static double x[4096], q[4096];
  size_t n = 0;
  assert_int_equal(fw_get_nodes(c, 4096, x, &n), FW_OK);
  assert_int_equal(fw_get_shear(c, n, x, q), FW_OK);
  *Qs = 0;
  for (size_t j = 0; j + 1 < n; j++)
    *Qs += MU * (q[j] + q[j + 1]) * (x[j + 1] - x[j]);
  *P = FWT_P_BAR;
}

/* ------------------------------------------------------------ McEwen */

/* m, n of McEwen (signs of z and x), for half-width a. */
static void mn(double x, double z, double a, double *m, double *n) {
  double A = a * a - x * x + z * z, S = sqrt(A * A + 4 * x * x * z * z);
  *m = sqrt(0.5 * (S + A));
  *n = copysign(sqrt(fmax(0.0, 0.5 * (S - A))), x);
}

/* Stresses of p = sqrt(a^2 - x^2)/pi (normal, k = 0) or of the same shear
 * (k = 1), i.e. p0 / a = 1/pi. */
static void mcewen(int k, double x, double z, double a, double s[3]) {
  double m, n;
  mn(x, z, a, &m, &n);
  double D = m * m + n * n, f = 1 / M_PI;
  double A = m * (1 + (z * z + n * n) / D) - 2 * z;
  double Bx = n * (m * m - z * z) / D;
  if (k == 0) {
    s[0] = -f * A;
    s[1] = -f * m * (1 - (z * z + n * n) / D);
    s[2] = -f * Bx;
  } else {
    s[0] = -f * (2 * x - n * (2 - (z * z - m * m) / D));
    s[1] = -f * Bx;
    s[2] = -f * A;
  }
}

/* The Mindlin-Deresiewicz cycle's stresses, unloading at r. */
static void md_stress(double x, double z, double r, double s[3]) {
  double P = FWT_P_BAR, Q = FWT_Q_BAR_HI, a = sqrt(2 * P), cs = sqrt(2 * Q);
  double cp = sqrt(2 * (P - 0.5 * (P - Q) * (1 - r)));
  double sn[3], ta[3], tc[3], tp[3];
  mcewen(0, x, z, a, sn);
  mcewen(1, x, z, a, ta);
  mcewen(1, x, z, cs, tc);
  mcewen(1, x, z, cp, tp);
  for (int k = 0; k < 3; k++) /* q = (qa - qc) - 2 (qa - qc') */
    s[k] = sn[k] + MU * ((ta[k] - tc[k]) - 2 * (ta[k] - tp[k]));
}

#define MC_M 5
#define MC_NX 41
#define MC_NZ 4
static double hertz_stress_error(int nodes) {
  fw_case *c = make(0.0, nodes, 0);
  double a = fwt_scalar(c, FW_SCALAR_A0), p0 = a / M_PI;
  const double zs[MC_NZ] = {0.02, 0.2, 0.5, 1.0};
  static double x[MC_NX * MC_NZ], z[MC_NX * MC_NZ];
  static double out[MC_NX * MC_NZ * 2 * MC_M * 4];
  size_t n = 0;
  for (int iz = 0; iz < MC_NZ; iz++)
    for (int ix = 0; ix < MC_NX; ix++, n++) {
      x[n] = a * (-2.0 + 4.0 * ix / (MC_NX - 1));
      z[n] = a * zs[iz];
    }
  assert_int_equal(fw_cycle_get_stress_history(c, MC_M, NU, n, x, z, out),
                   FW_OK);
  double err = 0;
  for (size_t i = 0; i < n; i++)
    for (int br = 0; br < 2; br++)
      for (int j = 0; j < MC_M; j++) {
        double r = ratio(br, j, MC_M), s[3];
        /* reloading at r is unloading at -r with the shear negated */
        double rs = br == 0 ? r : -r, sg = br == 0 ? 1 : -1, sn[3];
        md_stress(x[i], z[i], rs, s);
        mcewen(0, x[i], z[i], a, sn);
        const double *o = out + ((i * 2 + br) * MC_M + j) * 4;
        for (int k = 0; k < 3; k++)
          err = fmax(err, fabs(o[k] - (sn[k] + sg * (s[k] - sn[k]))));
        assert_close(o[3], NU * (o[0] + o[1]), 0,
                     4 * FW_EPS * NU * (fabs(o[0]) + fabs(o[1])));
      }
  fw_case_destroy(c);
  return err / p0;
}

/* Measured max error over the grid and the cycle, of p0: see HERTZ_ERR. */
static void test_hertz_mcewen(void **state) {
  (void)state;
  double e200 = hertz_stress_error(200), e400 = hertz_stress_error(400);
  print_message("McEwen + Mindlin: max error %.3g p0 (n = 200), %.3g p0 "
                "(n = 400)\n", e200, e400);
  assert_true(e200 < 1.5 * HERTZ_ERR_200);
  assert_true(e400 < 0.6 * e200);
}

/* N = infinity on the Hertz cylinder: p_inf = sqrt(c*^2 - x^2)/pi +
 * B / sqrt(c*^2 - x^2), q = r mu B / sqrt(c*^2 - x^2), B = (P-bar -
 * Q-bar)/pi: McEwen for the first, the 1/sqrt parts by GSL's qaws (the
 * weight (c + s)^(-1/2) (c - s)^(-1/2)) of Johnson's integrals. */
typedef struct { double x, z, B, Bq; int comp; } sing_par;

static double sing_integrand(double s, void *par) {
  const sing_par *f = par;
  double u = f->x - s, z = f->z, r2 = u * u + z * z, r4 = r2 * r2;
  double p = f->B, q = f->Bq;
  switch (f->comp) {
  case 0: return -(2 / M_PI) * (z * p * u * u + q * u * u * u) / r4;
  case 1: return -(2 / M_PI) * (z * z * z * p + z * z * q * u) / r4;
  default: return -(2 / M_PI) * (z * z * p * u + z * q * u * u) / r4;
  }
}

static void test_infinity_hertz(void **state) {
  (void)state;
  fw_case *c = make(0.0, 200, 0);
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_OK);
  double cs = fwt_scalar(c, FW_SCALAR_C_STAR), B = (FWT_P_BAR - FWT_Q_BAR_HI) / M_PI;
  double p0 = cs / M_PI, x[5], z[5], out[20], err = 0;
  const double xz[5][2] = {{0, 0.1}, {-0.9, 0.1}, {1.05, 0.05}, {0.5, 0.5},
                           {-2, 1}};
  for (int i = 0; i < 5; i++) {
    x[i] = xz[i][0] * cs;
    z[i] = xz[i][1] * cs;
  }
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
  gsl_integration_qaws_table *tb = gsl_integration_qaws_table_alloc(-0.5, -0.5, 0, 0);
  for (double r = -1; r <= 1; r += 0.5) {
    assert_int_equal(fw_cycle_get_stress(c, FW_BRANCH_UNLOAD, r, NU, 5, x, z,
                                         out), FW_OK);
    for (int i = 0; i < 5; i++) {
      double sn[3];
      mcewen(0, x[i], z[i], cs, sn);
      for (int comp = 0; comp < 3; comp++) {
        sing_par f = {x[i], z[i], B, r * MU * B, comp};
        gsl_function F = {sing_integrand, &f};
        double v, e;
        assert_int_equal(gsl_integration_qaws(&F, -cs, cs, tb, 1e-13 * p0,
                                              1e-11, 1000, ws, &v, &e),
                         GSL_SUCCESS);
        err = fmax(err, fabs(out[4 * i + comp] - (sn[comp] + v)) / p0);
      }
    }
  }
  print_message("N = infinity (Hertz): max error %.3g of p0(c*)\n", err);
  assert_true(err < 1.5 * INF_ERR_200);
  gsl_integration_qaws_table_free(tb);
  gsl_integration_workspace_free(ws);
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ flat punch */

typedef struct {
  double x, z, a, cs, cp, d;
  int comp; /* 0 sxx, 1 szz, 2 sxz */
} fp_par;

/* p and mu q (unloading, of c') of the closed forms at s. */
static void fp_tractions(const fp_par *f, double s, double *p, double *q) {
  double pa = fabs(s) < f->a ? fw_punch_pressure(s, f->a, f->d) : 0;
  double pc = fabs(s) < f->cs ? fw_punch_pressure(s, f->cs, f->d) : 0;
  double pp = fabs(s) < f->cp ? fw_punch_pressure(s, f->cp, f->d) : 0;
  *p = pa;
  *q = MU * ((pa - pc) - 2 * (pa - pp));
}

/* Johnson (2.23), method-notes section 5. */
static double fp_integrand(double s, void *par) {
  const fp_par *f = par;
  double p, q, u = f->x - s, z = f->z, r2 = u * u + z * z, r4 = r2 * r2;
  fp_tractions(f, s, &p, &q);
  switch (f->comp) {
  case 0: return -(2 / M_PI) * (z * p * u * u + q * u * u * u) / r4;
  case 1: return -(2 / M_PI) * (z * z * z * p + z * z * q * u) / r4;
  default: return -(2 / M_PI) * (z * z * p * u + z * q * u * u) / r4;
  }
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void test_flat_punch_quadrature(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 0);
  double a = fwt_scalar(c, FW_SCALAR_A0), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  char msg[FW_MSG_LEN];
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  double x[6], z[6], out[6 * 4], p0 = fw_punch_pressure(0, a, FWT_D_BAR);
  const double xz[6][2] = {{0, 0.1},   {-0.8, 0.1}, {0.95, 0.2},
                           {-0.5, 0.4}, {1.3, 0.3},  {0.3, 0.7}};
  for (int i = 0; i < 6; i++) {
    x[i] = xz[i][0] * a;
    z[i] = xz[i][1] * a;
  }
  const double rs[] = {1.0, 0.4, -0.3, -0.9};
  double err = 0;
  for (int k = 0; k < 4; k++) {
    double T = FWT_P_BAR - 0.5 * (FWT_P_BAR - FWT_Q_BAR_HI) * (1 - rs[k]), cp;
    assert_int_equal(fw_halfwidth_solve(T, FWT_D_BAR, &cp, msg), FW_OK);
    assert_int_equal(fw_cycle_get_stress(c, FW_BRANCH_UNLOAD, rs[k], NU, 6, x,
                                         z, out), FW_OK);
    for (int i = 0; i < 6; i++)
      for (int comp = 0; comp < 3; comp++) {
        fp_par f = {x[i], z[i], a, cs, cp, FWT_D_BAR, comp};
        double br[8] = {-a, -cp, -cs, -FWT_D_BAR, FWT_D_BAR, cs, cp, a}, v, e;
        qsort(br, 8, sizeof *br, cmp);
        int nb = 1; /* without repeated points (c' = a at r = 1) */
        for (int l = 1; l < 8; l++)
          if (br[l] > br[nb - 1]) br[nb++] = br[l];
        gsl_function F = {fp_integrand, &f};
        assert_int_equal(gsl_integration_qagp(&F, br, (size_t)nb, 1e-12 * p0, 1e-9,
                                              2000, ws, &v, &e), GSL_SUCCESS);
        err = fmax(err, fabs(out[4 * i + comp] - v) / p0);
      }
  }
  print_message("flat punch: max error against quadrature %.3g p0\n", err);
  assert_true(err < 1.5 * PUNCH_ERR_200);
  gsl_integration_workspace_free(ws);
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ equilibrium */

#define EQ_N 4000
#define EQ_M 5
/* int sigma_zz dx = -P, int tau_xz dx = -Q at depth z, every instant. */
static double equilibrium_error(fw_case *c, double z0) {
  static double x[EQ_N], z[EQ_N], w[EQ_N], out[EQ_N * 2 * EQ_M * 4];
  double P, Qs, err = 0;
  loads(c, &P, &Qs);
  for (int i = 0; i < EQ_N; i++) {
    double th = -0.5 * M_PI + M_PI * (i + 0.5) / EQ_N, ct = cos(th);
    x[i] = z0 * tan(th);
    z[i] = z0;
    w[i] = z0 / (ct * ct) * M_PI / EQ_N;
  }
  assert_int_equal(fw_cycle_get_stress_history(c, EQ_M, NU, EQ_N, x, z, out),
                   FW_OK);
  for (int br = 0; br < 2; br++)
    for (int j = 0; j < EQ_M; j++) {
      double Szz = 0, Sxz = 0;
      for (int i = 0; i < EQ_N; i++) {
        const double *o = out + (((size_t)i * 2 + br) * EQ_M + j) * 4;
        Szz += w[i] * o[1];
        Sxz += w[i] * o[2];
      }
      err = fmax(err, fabs(Szz + P) / P);
      err = fmax(err, fabs(Sxz + ratio(br, j, EQ_M) * Qs) / P);
    }
  return err;
}

static void test_equilibrium(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 3e3);
  double a = fwt_scalar(c, FW_SCALAR_A), e1 = equilibrium_error(c, 0.3 * a),
         e2 = equilibrium_error(c, 2.0 * a);
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_OK);
  double e3 = equilibrium_error(c, 0.3 * a);
  print_message("equilibrium at depth: %.3g, %.3g (N = 3e3), %.3g (N = inf) "
                "of P\n", e1, e2, e3);
  assert_true(e1 < EQ_TOL && e2 < EQ_TOL && e3 < EQ_TOL);
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ surface */

static void surface_limit(fw_case *c, int infinite) {
  double a = fwt_scalar(c, FW_SCALAR_A), cs = fwt_scalar(c, FW_SCALAR_C_STAR);
  double x[40], z[40], z0[40], s0[40 * 4], s1[40 * 4], sx[40], p[40], q[40];
  for (int i = 0; i < 40; i++) {
    x[i] = a * (-1.3 + 2.6 * (i + 0.37) / 40);
    /* N = infinity: inside c* at the mesh nodes, where the bounded part's
     * interpolant is exact, so that p_inf itself is the reference */
    if (infinite && fabs(x[i]) < cs)
      x[i] = copysign(c->disc.mesh.X[(i * 7) % c->disc.mesh.ic] * c->a0, x[i]);
    z0[i] = 0;
    z[i] = 1e-9 * a;
  }
  assert_int_equal(fw_cycle_get_stress(c, FW_BRANCH_UNLOAD, 1.0, NU, 40, x, z0,
                                       s0), FW_OK);
  assert_int_equal(fw_cycle_get_stress(c, FW_BRANCH_UNLOAD, 1.0, NU, 40, x, z,
                                       s1), FW_OK);
  if (infinite) {
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SIGMA_XX, 40, x, sx),
                     FW_OK);
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_PRESSURE, 40, x, p),
                     FW_OK);
    assert_int_equal(fw_get_asymptotic_field(c, FW_FIELD_SHEAR, 40, x, q),
                     FW_OK);
  } else {
    assert_int_equal(fw_get_sigma_xx(c, 40, x, sx), FW_OK);
    assert_int_equal(fw_get_pressure(c, 40, x, p), FW_OK);
    assert_int_equal(fw_get_shear(c, 40, x, q), FW_OK);
  }
  double smax = 0;
  for (int i = 0; i < 40; i++) smax = fmax(smax, fabs(sx[i]));
  for (int i = 0; i < 40; i++) {
    double r = fabs(fabs(x[i]) - cs) / a; /* the distance to the kinks */
    assert_close(s0[4 * i], sx[i], 0, 1e-12 * smax);
    assert_close(s0[4 * i + 1], -p[i], 0, 1e-12 * smax);
    assert_close(s0[4 * i + 2], -MU * q[i], 0, 1e-12 * smax);
    /* z = 1e-9 a: the log kinks of the piecewise-linear tractions at the
     * nodes give sigma_xx a change ~ z ln z / h; the 1/sqrt parts at
     * N = infinity a change ~ sqrt(z / r) */
    assert_close(s1[4 * i], s0[4 * i], 0, 1e-6 * smax / fmin(1, sqrt(r)));
    assert_close(s1[4 * i + 1], s0[4 * i + 1], 0, 1e-6 * smax / fmin(1, sqrt(r)));
  }
}

static void test_surface(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 0);
  surface_limit(c, 0);
  assert_int_equal(fw_advance(c, 3e3), FW_OK);
  surface_limit(c, 0);
  assert_int_equal(fw_advance(c, HUGE_VAL), FW_OK);
  surface_limit(c, 1);
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ far field */

/* Flamant: point forces P (normal) and Q (tangential) at the origin. */
static void test_flamant(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 3e3);
  double a = fwt_scalar(c, FW_SCALAR_A), P, Qs, s[4];
  loads(c, &P, &Qs);
  const double dir[3][2] = {{0.6, 0.8}, {-0.96, 0.28}, {0, 1}};
  for (int k = 0; k < 3; k++)
    for (double R = 20 * a; R <= 2000 * a; R *= 10) {
      double x = R * dir[k][0], z = R * dir[k][1], r4 = R * R * R * R;
      for (int br = 0; br < 2; br++) {
        double r = br == 0 ? 0.4 : -0.4, Q = r * Qs;
        assert_int_equal(fw_cycle_get_stress(c, br, r, NU, 1, &x, &z, s),
                         FW_OK);
        double f[3] = {-(2 / M_PI) * (P * x * x * z + Q * x * x * x) / r4,
                       -(2 / M_PI) * (P * z * z * z + Q * x * z * z) / r4,
                       -(2 / M_PI) * (P * x * z * z + Q * x * x * z) / r4};
        /* the tractions are even: the next term is O((a/R)^2) */
        double tol = 2 * P / (M_PI * R) * 4 * (a / R) * (a / R);
        for (int i = 0; i < 3; i++) assert_close(s[i], f[i], 0, tol);
      }
    }
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ symmetry */

static void test_symmetry(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 200, 3e3);
  double a = fwt_scalar(c, FW_SCALAR_A), x[30], xm[30], z[30], u[120], v[120];
  for (int i = 0; i < 30; i++) {
    x[i] = a * (-1.5 + 3.0 * (i + 0.3) / 30);
    xm[i] = -x[i];
    z[i] = a * 0.05 * (i % 7);
  }
  double smax = 0;
  for (double r = -1; r <= 1; r += 0.25) {
    assert_int_equal(fw_cycle_get_stress(c, FW_BRANCH_RELOAD, r, NU, 30, x, z,
                                         u), FW_OK);
    assert_int_equal(fw_cycle_get_stress(c, FW_BRANCH_UNLOAD, -r, NU, 30, xm,
                                         z, v), FW_OK);
    for (int i = 0; i < 120; i++) smax = fmax(smax, fabs(u[i]));
    for (int i = 0; i < 30; i++) {
      assert_close(u[4 * i], v[4 * i], 0, 1e-12 * smax);
      assert_close(u[4 * i + 1], v[4 * i + 1], 0, 1e-12 * smax);
      assert_close(u[4 * i + 2], -v[4 * i + 2], 0, 1e-12 * smax);
    }
  }
  fw_case_destroy(c);
}

/* ------------------------------------------------------------ refusals */

static void test_refusals(void **state) {
  (void)state;
  fw_case *c = make(FWT_D_BAR, 100, 0);
  double x[2] = {0, 1e-3}, z[2] = {1e-3, -2e-3}, out[16];
  assert_int_equal(fw_cycle_get_stress(c, 0, 0.5, NU, 2, x, z, out),
                   FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(c), "z[1] = -0.002"));
  z[1] = NAN;
  assert_int_equal(fw_cycle_get_stress(c, 0, 0.5, NU, 2, x, z, out),
                   FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(c), "not finite"));
  z[1] = 0;
  assert_int_equal(fw_cycle_get_stress(c, 0, 0.5, 0.7, 2, x, z, out),
                   FW_ERR_BAD_PARAM);
  assert_non_null(strstr(fw_case_errmsg(c), "nu = 0.7"));
  assert_int_equal(fw_cycle_get_stress_history(c, 1, NU, 2, x, z, out),
                   FW_ERR_BAD_ARGUMENT);
  assert_non_null(strstr(fw_case_errmsg(c), "M = 1"));
  assert_int_equal(fw_cycle_get_stress(c, 0, 0.5, NU, 2, NULL, z, out),
                   FW_ERR_NULL);
  assert_int_equal(fw_cycle_get_stress(c, 0, 0.5, NU, 2, x, z, out), FW_OK);
  fw_case_destroy(c);
  /* no mu */
  fw_case *d = fwt_paper_case(FWT_Q_BAR_HI, 0.0, 100, FW_SCHEME_BDF2);
  assert_int_equal(fw_cycle_get_stress(d, 0, 0.5, NU, 2, x, z, out),
                   FW_ERR_MISSING_PARAM);
  fw_case_destroy(d);
  /* the tangential third-body stiffness */
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0.5, 100, FW_SCHEME_BDF2);
  assert_int_equal(fw_params_set(p, FW_MU, MU), FW_OK);
  fw_case *g = fwt_case_of(p);
  assert_non_null(g);
  assert_int_equal(fw_cycle_get_stress(g, 0, 0.5, NU, 2, x, z, out),
                   FW_ERR_DOMAIN);
  assert_non_null(strstr(fw_case_errmsg(g), "kt_bar = 0.57"));
  fw_case_destroy(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hertz_mcewen),
      cmocka_unit_test(test_flat_punch_quadrature),
      cmocka_unit_test(test_infinity_hertz),
      cmocka_unit_test(test_equilibrium),
      cmocka_unit_test(test_surface),
      cmocka_unit_test(test_flamant),
      cmocka_unit_test(test_symmetry),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
