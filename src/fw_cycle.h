/* The fatigue layer: the load cycle, the stresses below the surface and
 * the fatigue parameters (cycle.c, subsurface.c, critical_plane.c), on the
 * discretisation's kernels; cycle_case.c joins them to a case.
 *
 * The cycle modules work on plain arrays in the scaled internal units of
 * fw_base.h; cycle_case.c is the one place that reads a case's state.
 * Densities are even in x and piecewise linear on nodes 0 = t_0 < ... <
 * t_{n-1} with the value 0 at t_{n-1} (the discretisation (6.6)).
 */
#ifndef FW_CYCLE_H
#define FW_CYCLE_H

#include <complex.h>
#include <stddef.h>
#include "fw_disc.h"

/* ---- cycle.c: tractions over the load cycle (Ciavarella-Jaeger) */

/* The discrete state at one N. Shears are in q-bar units (q / mu), so that
 * on unloading q(Q) = q(Q*) - 2 (p - p') (the identical-body superposition),
 * with r = Q / Q* in [-1, 1]. */
typedef struct {
  int nt;            /* nodes t[0..nt-1], t[0] = 0, t[nt-1] = a */
  const double *t;
  const double *p;   /* nodal pressure, p[nt-1] = 0 */
  const double *qs;  /* nodal shear at Q = +Q* (q / mu), qs[nt-1] = 0 */
  const double *ps;  /* nodal p_c*: the bounded solution of half-width c*
                        (0 from t[ic] on), qs = p - ps */
  const double *e;   /* the worn part of the gap at the nodes (e[nt-1] = 0):
                        gap = f(x) + e(x), e linear between the nodes */
  double (*f)(double x, void *user); /* the unworn profile */
  void *user;
  int ic;            /* t[ic] = c* */
  double P, Qs;      /* int_{-a}^{a} p, int_{-a}^{a} qs (= Q* / mu) */
} fw_cycle_input;

/* Work arrays of the bounded solutions, for one input. */
typedef struct fw_cycle_work fw_cycle_work;
int fw_cycle_work_create(const fw_cycle_input *in, fw_cycle_work **out);
void fw_cycle_work_free(fw_cycle_work *w);

/* A bounded pressure-like p' of half-width c: values v[0..k-1] on t[0..k-1]
 * (all the nodes below c), then c with the value 0. */
typedef struct {
  double c;
  int k;
  double *v; /* nt entries, owned by the caller */
} fw_cycle_bounded;

/* p' of the unloading branch at r = Q/Q* (load P - Qs (1 - r) / 2), c'
 * bracketed outwards from c* with geometrically growing steps; r = 1 gives
 * p itself and r = -1 p_c* exactly. Status; message into msg. */
int fw_cycle_bounded_solve(const fw_cycle_input *in, fw_cycle_work *w,
                           double r, fw_cycle_bounded *out, char *msg);
/* The load int_{-c}^{c} of a bounded p'. */
double fw_cycle_bounded_load(const fw_cycle_input *in,
                             const fw_cycle_bounded *b);
/* q / mu at x of the unloading branch given its p' (reloading at r is
 * minus unloading at -r: the caller passes p' of -r and negates). */
double fw_cycle_shear_at(const fw_cycle_input *in, const fw_cycle_bounded *b,
                         double x);

/* ---- subsurface.c: stresses of the half-plane z >= 0 (Johnson 2.23) */

/* With Phi(zeta) = (1/pi) int p(s) / (zeta - s) ds, zeta = x + i z, and Psi
 * the same of q (same stress units):
 *   sxx = Im Phi + z Re Phi' - 2 Re Psi + z Im Psi'
 *   szz = Im Phi - z Re Phi'             - z Im Psi'
 *   sxz =        - z Im Phi' + Im Psi + z Re Psi'.
 * For an even piecewise-linear density with slope jumps J_k at the nodes,
 * integrating by parts twice gives, exactly,
 *   Phi = (1/pi) sum_k J_k w_k ln w_k,  Phi' = (1/pi) sum_k J_k ln w_k,
 * w_k = zeta - s_k over the nodes s_k = +-t_k (sum J_k = sum J_k s_k = 0). */

/* The logarithms of one point against the nodes t[0..n-1], computed once
 * and shared by every density on those nodes (and prefixes of them). */
typedef struct {
  int n;
  double complex zeta, C; /* the point; ln zeta (0 at zeta = 0) */
  int far;           /* far out: the series (subsurface.c) */
  double complex *A; /* w ln w summed over +-t_k (k = 0: once) */
  double complex *B; /* ln w summed likewise */
} fw_sub_point;
int fw_sub_point_alloc(fw_sub_point *pt, int n);
void fw_sub_point_free(fw_sub_point *pt);
void fw_sub_point_set(fw_sub_point *pt, const double *t, double x, double z);
/* Phi and Phi' of the density v[0..k-1] on t[0..k-1] continued linearly to
 * the value 0 at the node tend >= t[k-1] (tend = t[k]: a density on the
 * nodes themselves). */
void fw_sub_density(const fw_sub_point *pt, const double *t, const double *v,
                    int k, double tend, double complex *Phi,
                    double complex *dPhi);
/* Phi, Phi' of the density B / sqrt(c^2 - s^2) on |s| < c. */
void fw_sub_singular(double complex zeta, double B, double c,
                     double complex *Phi, double complex *dPhi);
/* The stresses at depth z from (Phi, Phi') of p and (Psi, Psi') of q. */
void fw_sub_stress(double z, double complex Phi, double complex dPhi,
                   double complex Psi, double complex dPsi, double *sxx,
                   double *szz, double *sxz);



/* ---- critical_plane.c: critical-plane fatigue parameters of a history */

/* Which criteria (bits of fw_cp_constants.which). */
#define FW_CP_SWT 1u
#define FW_CP_FINDLEY 2u
#define FW_CP_FS 4u
typedef struct {
  double E, nu;      /* plane-strain Hooke's law, E in the stress unit */
  double k_findley;  /* Findley */
  double k_fs, sigma_y; /* Fatemi-Socie */
  unsigned which;
} fw_cp_constants;
/* The parameters of the T instants hist[4 t + 0..2] = sxx, szz, sxz (the
 * plane x-z; planes normal to it, normal n = (cos theta, sin theta)) into
 * out[0..5] = SWT, its angle, Findley, its angle, Fatemi-Socie, its angle
 * (degrees in [0, 180)); criteria not in which are left as they are.
 * FW_OK or FW_ERR_NOMEM. */
int fw_critical_plane(const double *hist, int T, const fw_cp_constants *k,
                       double out[6]);
/* The three criteria's values on the plane theta (radians) into v[0..2]. */
void fw_critical_plane_at(const double *hist, int T, const fw_cp_constants *k,
                          double theta, double v[3]);

#endif
