/* Unit tests of kernel.c: the exact element integrals of the log kernel
 * (6.2), (6.4) and of the Hilbert kernel (4.10) over piecewise-linear
 * functions, and the antiderivative G2 of ln|u|.
 *
 * Reference: GSL adaptive quadrature of the same integrals of a piecewise-
 * linear function interpolated here (qagp with the nodes and x as
 * breakpoints handles the integrable log singularity; the Cauchy principal
 * value is done by qawc on a window around x, or by the symmetric form
 * int_0^r (q(x+s) - q(x-s))/s ds when x is a node, i.e. a kink). Nodes are
 * deliberately nonuniform. Tolerances: 2 x GSL's abserr (an estimate) plus
 * the rounding of the library's sums bounded term by term (below).
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_quad.h"

/* ------------------------------------------------------------ helpers */

typedef struct { pwlin p; double x; } logint;
static double log_integrand(double t, void *par) {
  const logint *s = par;
  double u = s->x * s->x - t * t;
  /* at the singular point itself (a breakpoint, never evaluated by
   * Gauss-Kronrod, but be safe) */
  if (u == 0.0) return 0.0;
  return log(fabs(u)) * pwlin_value(t, (void *)&s->p);
}

/* Node sets: nonuniform, in units of a; scaled to a = 1 and to the paper's
 * a ~ 5e-3. */
#define M1 6
static const double T1[M1 + 1] = {0.0, 0.13, 0.31, 0.38, 0.62, 0.9, 1.0};
static const double V1[M1] = {0.8, 0.75, 0.6, 0.58, 0.41, 0.2};
static const double SCALES[2] = {1.0, 5.000570483361561e-3};

/* int_0^a ln|x^2 - t^2| p(t) dt: the row of fw_kernel_log_row dotted with
 * the nodal p against quadrature, for x at 0, inside the first element, at an
 * interior node, between nodes, at a and beyond a (and negative: the kernel
 * is even in x). Rounding of the row: each entry is a sum of differences of
 * g values over element lengths, so its error is <= 4 eps (|g_{j-1}| +
 * 2|g_j| + |g_{j+1}|)/h_min; times |p_j| summed: the bound B below. */
static void test_log_row_against_quadrature(void **state) {
  (void)state;
  for (int sc = 0; sc < 2; sc++) {
    double L = SCALES[sc], t[M1 + 1], v[M1];
    for (int k = 0; k <= M1; k++) t[k] = L * T1[k];
    for (int k = 0; k < M1; k++) v[k] = L * V1[k]; /* p ~ a as in the paper */
    double hmin = HUGE_VAL;
    for (int k = 0; k < M1; k++) hmin = fmin(hmin, t[k + 1] - t[k]);
    const double xs[] = {0.0,    0.05 * L, 0.38 * L, 0.5 * L, 0.95 * L,
                         1.0 * L, 1.3 * L,  -0.5 * L, 3.0 * L};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i], g[M1 + 1], row[M1];
      for (int k = 0; k <= M1; k++) g[k] = fw_kernel_g(x, t[k]);
      fw_kernel_log_row(M1, t, g, x, row);
      double val = 0, B = 0;
      for (int j = 0; j < M1; j++) {
        val += row[j] * v[j];
        double gs = (j > 0 ? fabs(g[j - 1]) : 0) + 2 * fabs(g[j]) + fabs(g[j + 1]);
        B += 4 * FW_EPS * gs / hmin * fabs(v[j]) + 2 * FW_EPS * fabs(row[j] * v[j]);
      }
      /* breakpoints: the nodes and |x| if inside */
      double br[M1 + 3];
      int n = 0;
      for (int k = 0; k <= M1; k++) {
        br[n++] = t[k];
        if (k < M1 && fabs(x) > t[k] && fabs(x) < t[k + 1]) br[n++] = fabs(x);
      }
      logint li = {{M1, t, v}, x};
      double err, ref = quad(log_integrand, &li, br, n, &err);
      assert_close(val, ref, 0, 2 * err + B);
    }
  }
}

/* Elements far shorter than their distance from x (graded meshes put
 * elements of 1e-8 of a at c* and d): each entry of the row, the integral
 * against one hat function, against quadrature, to a bound relative to
 * the slopes s_k = (g_{k+1} - g_k)/h_k it is made of, |s| <= smax = max
 * |G1(x - t)| + |G1(x + t)|, G1(u) = u ln|u| - u: the short elements'
 * slopes to a few eps (kernel.c sums them term by term), the others here
 * at least 0.1 long, to 4 eps |g| / h <= 40 eps; 2e4 eps smax asserted.
 * Differences of the tabled values alone lose |x|/h of the digits:
 * 4 eps |g| / h ~ 1e-7 at h = 1e-9, 1e4 times the bound. */
static void test_log_row_short_elements(void **state) {
  (void)state;
  const double hs[] = {1e-9, 1e-12};
  for (int ih = 0; ih < 2; ih++) {
    double h = hs[ih];
    double t[6] = {0.0, 0.3, 0.3 + h, 0.6, 0.6 + h, 1.0};
    const double xs[] = {0.0, 0.05, 0.45, 0.9, 2.0, -0.7};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i], g[6], row[5], smax = 0;
      for (int k = 0; k <= 5; k++) g[k] = fw_kernel_g(x, t[k]);
      fw_kernel_log_row(5, t, g, x, row);
      for (int k = 0; k <= 100; k++) {
        double u = 0.01 * k, a = x - u, b = x + u;
        double G1a = a == 0 ? 0 : a * log(fabs(a)) - a;
        double G1b = b == 0 ? 0 : b * log(fabs(b)) - b;
        smax = fmax(smax, fabs(G1a) + fabs(G1b));
      }
      double br[7];
      int n = 0;
      for (int k = 0; k <= 5; k++) {
        br[n++] = t[k];
        if (k < 5 && fabs(x) > t[k] && fabs(x) < t[k + 1]) br[n++] = fabs(x);
      }
      for (int j = 0; j < 5; j++) {
        double v[5] = {0};
        v[j] = 1;
        logint li = {{5, t, v}, x};
        double err, ref = quad(log_integrand, &li, br, n, &err);
        assert_close(row[j], ref, 0, 2 * err + 2e4 * FW_EPS * smax);
      }
    }
  }
}

/* PV int_{-a}^{a} q(t)/(t - x) dt of the even extension: fw_kernel_hilbert
 * against the principal-value quadrature, x at a node (a kink), between
 * nodes, at the edge node a, outside [-a, a]; x = 0 gives 0 by symmetry
 * (the integrand q(t)/t is odd); x < 0 gives minus the value at -x.
 * Rounding: sum_k D_k [phi(x - t_k) + phi(x + t_k)], so
 * B = 4 eps sum |D_k| (|phi(x - t_k)| + |phi(x + t_k)|) with D_k the slope
 * jumps, computed here from the nodal data. */
static void test_hilbert_against_quadrature(void **state) {
  (void)state;
  for (int sc = 0; sc < 2; sc++) {
    double L = SCALES[sc], t[M1 + 1], v[M1];
    for (int k = 0; k <= M1; k++) t[k] = L * T1[k];
    for (int k = 0; k < M1; k++) v[k] = V1[k] * (k % 2 ? 1.0 : 0.7);
    /* breakpoints of the even extension on [-a, a] */
    double br[2 * M1 + 1];
    int n = 0;
    for (int k = M1; k >= 1; k--) br[n++] = -t[k];
    for (int k = 0; k <= M1; k++) br[n++] = t[k];
    double vmax = 0;
    for (int k = 0; k < M1; k++) vmax = fmax(vmax, fabs(v[k]));
    qabs_scale = vmax;
    pwlin q = {M1, t, v};
    const double xs[] = {0.38 * L, 0.5 * L, 0.05 * L, 0.13 * L, 1.0 * L,
                         0.999 * L, 1.3 * L, 4.0 * L};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
      double x = xs[i], B = 0, sp = 0;
      for (int k = 0; k <= M1; k++) {
        double vk = k < M1 ? v[k] : 0, vk1 = k + 1 < M1 ? v[k + 1] : 0;
        double s = k < M1 ? (vk1 - vk) / (t[k + 1] - t[k]) : 0;
        B += 4 * FW_EPS * fabs(sp - s) *
             (fabs(fw_kernel_phi(x - t[k])) + fabs(fw_kernel_phi(x + t[k])));
        sp = s;
      }
      double err, ref = pv(pwlin_value, &q, br, n, x, &err);
      double got = fw_kernel_hilbert(M1, t, v, x);
      assert_close(got, ref, 0, 2 * err + B);
      /* odd in x: the same terms with phi(-u) = -phi(u) exactly */
      assert_close(fw_kernel_hilbert(M1, t, v, -x), -got, 0, B);
      double errm, refm = pv(pwlin_value, &q, br, n, -x, &errm);
      assert_close(fw_kernel_hilbert(M1, t, v, -x), refm, 0, 2 * errm + B);
    }
    /* x = 0: exactly 0 (phi odd), the quadrature agrees within abserr */
    double err, ref = pv(pwlin_value, &q, br, n, 0.0, &err);
    assert_close(fw_kernel_hilbert(M1, t, v, 0.0), 0.0, 0, 0);
    assert_close(ref, 0.0, 0, 2 * err + 64 * FW_EPS * vmax);
    qabs_scale = 0.0;
  }
}

/* Closed form for one element (m = 1, nodes 0, a): q = 1 - |t|/a, the
 * triangle on [-a, a]. With int_{-a}^{a} dt/(t - x) = ln|(a - x)/(a + x)|
 * and int_{-a}^{a} |t|/(t - x) dt = int_0^a [t/(t - x) - t/(t + x)] dt
 * = x ln|(a^2 - x^2)/x^2|,
 *   PV int q(t)/(t - x) dt = ln|(a - x)/(a + x)| - (x/a) ln|(a^2 - x^2)/x^2|. */
static void test_hilbert_triangle_closed_form(void **state) {
  (void)state;
  const double as[2] = {1.0, 5e-3};
  for (int i = 0; i < 2; i++) {
    double a = as[i], t[2] = {0.0, a}, v[1] = {1.0};
    const double xs[] = {0.3 * a, 0.77 * a, 1.6 * a, -0.4 * a, 5 * a};
    for (size_t k = 0; k < sizeof xs / sizeof *xs; k++) {
      double x = xs[k];
      double I0 = log(fabs((a - x) / (a + x)));
      double I1 = x * log(fabs((a - x) * (a + x) / (x * x)));
      double want = I0 - I1 / a;
      /* condition: terms of size ~|ln| cancel to O(1); 16 eps (1 + |I0|
       * + |I1|/a) */
      assert_close(fw_kernel_hilbert(1, t, v, x), want, 0,
                   16 * FW_EPS * (1 + fabs(I0) + fabs(I1) / a));
    }
  }
}

/* G2'' = ln|u| and G2' = u ln|u| - u by centred differences, with the
 * leading truncation term taken out so the check is sharp. With f = G2:
 * f''' = 1/u, f'''' = -1/u^2, f^(5) = 2/u^3, f^(6) = -6/u^4, so
 *   D2(h) = ln|u| - h^2/(12 u^2) + R2, |R2| <= h^4 6/(360 (|u| - h)^4),
 *   D1(h) = u ln|u| - u + h^2/(6 u) + R1, |R1| <= h^4 2/(120 (|u| - h)^3),
 * plus rounding 8 eps max|G2|/h^2 resp. 4 eps max|G2|/(2h). The step h is a
 * power of 2 below 1e-2 |u| and the u are short binary fractions, so u +- h
 * are exact and the differences exactly symmetric (asserted). */
static void test_G2_derivatives(void **state) {
  (void)state;
  const double us[] = {-3.0, -0.375, 0.0009765625, 0.0703125, 0.90625,
                       2.5, 17.0, 0.0048828125, -0.001953125};
  for (size_t i = 0; i < sizeof us / sizeof *us; i++) {
    double u = us[i], au = fabs(u);
    double h = ldexp(1.0, (int)floor(log2(1e-2 * au)));
    double up = u + h, um = u - h;
    assert_true(up - u == h && u - um == h); /* exact steps */
    double Gp = fw_kernel_G2(up), G0 = fw_kernel_G2(u), Gm = fw_kernel_G2(um);
    double Gmax = fmax(fabs(Gp), fmax(fabs(G0), fabs(Gm)));
    double d2 = (Gp - 2 * G0 + Gm) / (h * h);
    assert_close(d2, log(au) - h * h / (12 * u * u), 0,
                 pow(h / (au - h), 4) / 60 + 8 * FW_EPS * Gmax / (h * h));
    double d1 = (Gp - Gm) / (2 * h);
    assert_close(d1, u * log(au) - u + h * h / (6 * u), 0,
                 pow(h, 4) / (60 * pow(au - h, 3)) + 4 * FW_EPS * Gmax / (2 * h));
  }
  /* G2 is continuous at 0 (u^2 ln|u| -> 0) and even */
  assert_close(fw_kernel_G2(1e-150), 0.0, 0, 1e-296);
  assert_true(fw_kernel_G2(0.0) == 0.0);
  assert_true(fw_kernel_G2(-0.37) == fw_kernel_G2(0.37));
  /* phi(u) = u ln|u| = G2'(u) + u: the same first difference */
  double u = 0.3125, h = 0.001953125;
  double d1 = (fw_kernel_G2(u + h) - fw_kernel_G2(u - h)) / (2 * h);
  assert_close(fw_kernel_phi(u), d1 - h * h / (6 * u) + u, 0,
               pow(h, 4) / (60 * pow(u - h, 3)) +
                   4 * FW_EPS * fabs(fw_kernel_G2(u + h)) / h);
  assert_true(fw_kernel_phi(0.0) == 0.0);
  assert_true(fw_kernel_phi(-0.3) == -fw_kernel_phi(0.3));
}

/* g(x, t) = G2(x - t) + G2(x + t) is the kernel of int ln|x^2 - t^2|: its
 * second t-derivative is ln|x - t| + ln|x + t| = ln|x^2 - t^2|; as above
 *   D2 = ln|x^2 - t^2| - (h^2/12)(1/(x-t)^2 + 1/(x+t)^2) + R,
 *   |R| <= h^4 (2 * 6)/(360 r^4), r = min|x -+ t| - h. */
static void test_g_second_t_derivative(void **state) {
  (void)state;
  const double xt[][2] = {{0.40625, 0.09375}, {0.40625, 0.90625},
                          {0.0048828125, 0.001953125}, {1.0, 0.0}};
  for (size_t i = 0; i < sizeof xt / sizeof *xt; i++) {
    double x = xt[i][0], t = xt[i][1];
    double r0 = fmin(fabs(x - t), fabs(x + t));
    double h = ldexp(1.0, (int)floor(log2(1e-2 * r0)));
    assert_true((t + h) - t == h && t - (t - h) == h);
    double gp = fw_kernel_g(x, t + h), g0 = fw_kernel_g(x, t),
           gm = fw_kernel_g(x, t - h);
    double d2 = (gp - 2 * g0 + gm) / (h * h);
    double r = r0 - h;
    double gmax = fmax(fabs(gp), fmax(fabs(g0), fabs(gm)));
    double want = log(fabs(x * x - t * t)) -
                  h * h / 12 * (1 / ((x - t) * (x - t)) + 1 / ((x + t) * (x + t)));
    assert_close(d2, want, 0, pow(h / r, 4) / 30 + 8 * FW_EPS * gmax / (h * h));
  }
}

/* Rounding of g(x, t) = G2(x - t) + G2(x + t) computed either way: each
 * logarithm within 2 eps of |ln| + 1 (the Taylor polynomial's remainder is
 * below 2^-56 u^2 / 210, its terms' rounding below that of G2), times
 * u^2 / 2, and the products' rounding. */
static double g_rounding(double x, double t) {
  double um = fabs(x - t), up = fabs(x + t);
  return 4 * FW_EPS * (um * um * (fabs(log(um)) + 1) +
                       up * up * (fabs(log(up)) + 1));
}

/* fw_kernel_g_near against fw_kernel_g: at t0 itself bit for bit (the
 * logarithms are taken there); for t = t0 + e with e / (x - t0) from 1e-12
 * over 1e-4 to past the polynomial's range 2^-8 (the logarithms taken
 * again), each from a fresh t0 and as a walk of t that keeps t0 while it
 * can, as Newton's iterates do; x on both sides of t, x = 0 (g = 2 G2(t)),
 * and t = x (G2(0) = 0, no logarithm). A mistake in the polynomial shows:
 * its e^2 coefficient (ln|x - t0| + ln|x + t0|) / 2 1 % off moves g by 1e-2
 * of c2 e^2, asserted above the tolerance at the moves of 1e-4 to 3e-3 of
 * u = x - t0 for |u| >= 0.1 (most of the contact's rows) where |c2| >= 0.1
 * (the last terms, below the rounding, are there for the remainder bound:
 * kernel_near.c). */
static void test_g_near_against_direct(void **state) {
  (void)state;
  const double xt[][2] = {{0.40625, 1.0}, {1.3, 1.0}, {0.0, 1.07},
                          {0.99, 1.0}, {5e-3, 5.2e-3}, {2.5, 0.3}};
  const double rel[] = {0,    1e-12, -3e-9, 1e-6,  -2e-5, 1e-4,
                        -4e-4, 4.8e-4, 3e-3, -3.8e-3, 3e-2, -0.2};
  for (size_t i = 0; i < sizeof xt / sizeof *xt; i++) {
    double x = xt[i][0], t0 = xt[i][1], dist = fabs(x - t0);
    for (size_t k = 0; k < sizeof rel / sizeof *rel; k++) {
      fw_kernel_near near;
      fw_kernel_near_reset(&near);
      double g0 = fw_kernel_g_near(&near, x, t0);
      assert_memory_equal(&g0, &(double){fw_kernel_g(x, t0)}, sizeof g0);
      double t = t0 + rel[k] * dist;
      double got = fw_kernel_g_near(&near, x, t), want = fw_kernel_g(x, t);
      assert_close(got, want, 0, g_rounding(x, t));
      double e = rel[k] * dist;
      double c2 = 0.5 * (log(fabs(x - t0)) + log(fabs(x + t0)));
      if (dist >= 0.1 && fabs(c2) >= 0.1 && fabs(rel[k]) >= 1e-4 &&
          fabs(rel[k]) <= 3e-3)
        assert_true(g_rounding(x, t) < 1e-2 * fabs(c2) * e * e);
    }
    /* a walk of t: steps shrinking as Newton's do, t0 kept */
    fw_kernel_near near;
    fw_kernel_near_reset(&near);
    double t = t0, step = 3e-4 * dist;
    for (int k = 0; k < 12; k++, step *= -0.3) {
      t += step;
      assert_close(fw_kernel_g_near(&near, x, t), fw_kernel_g(x, t), 0,
                   g_rounding(x, t));
    }
  }
  /* t = x: G2(0) = 0, the logarithm of the other term only, then on */
  fw_kernel_near near;
  fw_kernel_near_reset(&near);
  assert_close(fw_kernel_g_near(&near, 0.5, 0.5), fw_kernel_G2(1.0), 0, 0);
  assert_close(fw_kernel_g_near(&near, 0.5, 0.5 + 1e-6),
               fw_kernel_g(0.5, 0.5 + 1e-6), 0, g_rounding(0.5, 0.5 + 1e-6));
}

/* fw_kernel_g_near_dt (dg/dt, the column in a of the Newton matrix,
 * contact_da.c) against the Richardson extrapolation of central quotients
 * of fw_kernel_g with steps e and e/2, e = 1e-3 of the distance to the
 * nearer singularity: truncation e^4 g^(5) (about 1e-12 u^2 relative to
 * g'), rounding 4 eps |g| / e. At the logarithms of a fresh t0, moved by
 * the series (t0 + 1e-4 of x - t0) and past its range (1e-2: taken
 * afresh), x on both sides, x = 0 and t = x (G2'(0) = 0). Measured: within
 * 2.5e-13 of max(|g'|, |g| / |u|); TOL 2e-12. A 1 % error of the ln term
 * of G2'(u) = u (ln|u| - 1) moves it by 1e-2 |u ln|u||. */
static void test_g_near_dt_against_quotient(void **state) {
  (void)state;
  const double xt[][2] = {{0.40625, 1.0}, {1.3, 1.0}, {0.0, 1.07},
                          {0.99, 1.0}, {5e-3, 5.2e-3}, {2.5, 0.3}};
  const double rel[] = {0, 1e-4, -1e-2};
  double worst = 0;
  for (size_t i = 0; i < sizeof xt / sizeof *xt; i++)
    for (size_t k = 0; k < sizeof rel / sizeof *rel; k++) {
      double x = xt[i][0], t0 = xt[i][1], dist = fabs(x - t0);
      double t = t0 + rel[k] * dist, u = fmin(fabs(x - t), fabs(x + t));
      fw_kernel_near near;
      fw_kernel_near_reset(&near);
      fw_kernel_g_near(&near, x, t0);
      double got = fw_kernel_g_near_dt(&near, x, t);
      double e = 1e-3 * u, D[2];
      for (int j = 0; j < 2; j++, e *= 0.5)
        D[j] = (fw_kernel_g(x, t + e) - fw_kernel_g(x, t - e)) / (2 * e);
      double want = (4 * D[1] - D[0]) / 3;
      double scale = fmax(fabs(want), fabs(fw_kernel_g(x, t)) / u);
      worst = fmax(worst, fabs(got - want) / scale);
    }
  /* t = x: G2(0)'s slope 0, the other term's only */
  fw_kernel_near near;
  fw_kernel_near_reset(&near);
  fw_kernel_g_near(&near, 0.5, 0.5);
  assert_close(fw_kernel_g_near_dt(&near, 0.5, 0.5), log(1.0) - 1.0, 0,
               4 * FW_EPS);
  print_message("dg/dt: worst %.2e of the scale\n", worst);
  assert_true(worst <= 2e-12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_g_near_against_direct),
      cmocka_unit_test(test_g_near_dt_against_quotient),
      cmocka_unit_test(test_log_row_against_quadrature),
      cmocka_unit_test(test_log_row_short_elements),
      cmocka_unit_test(test_hilbert_against_quadrature),
      cmocka_unit_test(test_hilbert_triangle_closed_form),
      cmocka_unit_test(test_G2_derivatives),
      cmocka_unit_test(test_g_second_t_derivative),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
