/* Exact integrals of the two kernels of the method over piecewise-linear
 * functions on nodes 0 = t_0 < ... < t_m = a with value 0 at t_m, extended
 * evenly to [-a, a].
 *
 * Log kernel (6.2), (6.4): integrating by parts twice over every element,
 *   int_0^a ln|x^2 - t^2| p(t) dt = -sum_k D_k [G2(x - t_k) + G2(x + t_k)],
 * D_k = s_{k-1} - s_k the jumps of the slope s_k = (p_{k+1} - p_k)/h_k, with
 * s_{-1} = s_m = 0 (the boundary terms cancel because G1 = u ln|u| - u is odd
 * and p(a) = 0). Collecting D_k by p_j gives the matrix row of
 * fw_kernel_log_row.
 *
 * Hilbert kernel (4.10): the same summation by parts gives
 *   PV int_{-a}^{a} q(t)/(t - x) dt = sum_k D_k [phi(x - t_k) + phi(x + t_k)],
 * phi(u) = u ln|u|, exact on the whole line, finite at the nodes. */
#include <math.h>
#include "fw_disc.h"

double fw_kernel_G2(double u) {
  if (u == 0.0) return 0.0;
  return fw_kernel_G2_log(u, log(fabs(u)));
}

double fw_kernel_g(double x, double t) {
  return fw_kernel_G2(x - t) + fw_kernel_G2(x + t);
}

double fw_kernel_phi(double u) { return u == 0.0 ? 0.0 : u * log(fabs(u)); }

/* G2(u0 + d) - G2(u0) without the cancellation of two values of size u0^2
 * when |d| << |u0|: (u1^2 - u0^2) = d (u0 + u1), ln|u1| - ln|u0| =
 * log1p(d / u0). */
static double G2_step(double u0, double d) {
  double u1 = u0 + d;
  if (!(fabs(d) < 0.5 * fabs(u0))) return fw_kernel_G2(u1) - fw_kernel_G2(u0);
  double s = u0 + u1;
  return d * s * (0.5 * log(fabs(u1)) - 0.75) + 0.5 * u0 * u0 * log1p(d / u0);
}

/* (g(x, t_{k+1}) - g(x, t_k)) / h_k, from the tabled gk where h_k >=
 * hs = SHORT (|x| + t), t at least t_{k+1}: the difference then loses at
 * most five digits; else term by term (elements far shorter than their
 * distance: the two values agree to |x|/h_k of their digits). Five: at
 * three the edge element of the paper's case took the term-by-term form,
 * which costs logarithms the tabled values spare, in every residual (+48 %
 * instructions); at six Newton's initial contact of Q* / (mu P) = 0.99 at
 * n = 1600 (elements of 2e-6 of a(0) near d) did not converge. */
#define SHORT 1e-5
static double short_slope(double h, double tk, double x) {
  return (G2_step(x - tk, -h) + G2_step(x + tk, h)) / h;
}
static inline double slope(int k, const double *t, const double *gk,
                           double x, double hs) {
  double h = t[k + 1] - t[k];
  return h >= hs ? (gk[k + 1] - gk[k]) / h : short_slope(h, t[k], x);
}

double fw_kernel_log_entry(int j, const double *t, const double *gk,
                           double x) {
  double hs = SHORT * (fabs(x) + t[j + 1]);
  double r = slope(j, t, gk, x, hs);
  if (j > 0) r -= slope(j - 1, t, gk, x, hs);
  return r;
}

void fw_kernel_log_row(int m, const double *t, const double *gk, double x,
                       double *row) {
  double hs = SHORT * (fabs(x) + t[m]);
  double before = 0; /* the slope of the element before t_j */
  for (int j = 0; j < m; j++) {
    double s = slope(j, t, gk, x, hs);
    row[j] = s - before;
    before = s;
  }
}

/* Outside the contact the terms phi(x - t) + phi(x + t) ~ 2 x ln|x| cancel
 * in the sum (sum_k D_k = 0); with u = t/x they are
 *   phi(x - t) + phi(x + t) - 2 phi(x) = x psi(u),
 *   psi(u) = (1 - u) ln(1 - u) + (1 + u) ln(1 + u) = sum_j u^(2j)/(j(2j-1)),
 * which keeps the far field (~ -2 Q* / (pi x)) accurate at any distance. */
static double psi(double u) {
  if (fabs(u) < 0.25) { /* the series: terms fall by u^2 <= 1/16 */
    double u2 = u * u, term = u2, sum = 0;
    for (int j = 1; term > 1e-18 * sum || j == 1; j++) {
      sum += term / (j * (2.0 * j - 1));
      term *= u2;
    }
    return sum;
  }
  return (1 - u) * log1p(-u) + (1 + u) * log1p(u);
}

double fw_kernel_hilbert(int m, const double *t, const double *q, double x) {
  double sum = 0.0, s_prev = 0.0;
  int outside = fabs(x) > t[m];
  for (int k = 0; k <= m; k++) {
    double qk = k < m ? q[k] : 0.0;
    double s = k < m ? ((k + 1 < m ? q[k + 1] : 0.0) - qk) / (t[k + 1] - t[k])
                     : 0.0;
    double D = s_prev - s;
    if (D != 0.0)
      sum += D * (outside ? x * psi(t[k] / x)
                          : fw_kernel_phi(x - t[k]) + fw_kernel_phi(x + t[k]));
    s_prev = s;
  }
  return sum;
}
