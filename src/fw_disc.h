/* The discretisation layer: the discrete problem of one case (the mesh,
 * the kernel, the profile's nodal values), the fields of a state on it, and
 * the physics of a step in N offered to the integrator as a stage solve:
 * given the history term of a time scheme and its coefficient, the cycle
 * equations (6.2)-(6.5) solved by Newton (contact.c), and an acceptance
 * check of the result (stage.c). Nothing here calls the integrator. */
#ifndef FW_DISC_H
#define FW_DISC_H

#include "fw_profile.h"

/* ---- mesh.c */
typedef struct {
  int M;      /* fixed nodes X[0..M], X[0] = 0 */
  double *X;
  int ic;     /* index of c* */
  int id;     /* index of d (0 when d = 0) */
  double h_travel; /* spacing of the uniform segment the edge travels in */
  double h_a0;     /* the element just inside a(0) */
  double h_min;    /* the smallest element */
} fw_mesh;
/* Elements the mesh always gives the slip zone [c*, a(0)] and the edge's
 * travel [a(0), xmax] each: the larger of FW_MESH_MIN_WEAR and n /
 * FW_MESH_WEAR_SHARE; nodes below the sum of the minimums: FW_ERR_MESH. */
#define FW_MESH_MIN_WEAR 6
#define FW_MESH_WEAR_SHARE 8
/* ... and the stick zone [d, c*] the larger of 2 and n / FW_MESH_STICK_SHARE */
#define FW_MESH_STICK_SHARE 16
/* Stick-side elements next to c* and d at most 1/FW_MESH_RESOLVE_SLIP of
 * the slip zone and 1/FW_MESH_RESOLVE_EDGE of the rounded edge a(0) - d
 * (mesh.c); FW_NODES_MAX (fw_base.h) is the largest accepted nodes. */
#define FW_MESH_RESOLVE_SLIP 1.5
#define FW_MESH_RESOLVE_EDGE 2
/* The stick side's elements near c* (and near d, of the rounded edge) at
 * most FW_MESH_SIZE_RATIO times the slip zone's at the same distance from
 * c* (the rounded edge's), graded further where the plain spacing is not
 * (mesh.c). Measured at n = 200 against the closed forms: 2, 2.5, 3 and 4
 * give the steady states of Q* / (mu P) = 0.99, 0.999999, 1e-3 and d = R
 * the same accuracy to 15 % (d = R's W 5.5e-3 off at 2, 6.5e-3 above), 6
 * leaves the thin slip zone ungraded (its W 5.8e-2 off); the paper's cases
 * reach 1.75, so 3 keeps them ungraded with a margin. */
#define FW_MESH_SIZE_RATIO 3.0
/* The mesh of n elements (see mesh.c), its segments' element counts then
 * scaled by 2^refine (refine < 0: divided, rounding up): refine = 1 splits
 * every element in two in its segment's spacing, so that the meshes of
 * one n are nested. More than FW_NODES_MAX elements: FW_ERR_MESH. */
int fw_mesh_build(fw_mesh *mesh, int n, int refine, double d, double c,
                  double xmax, char *msg);
void fw_mesh_free(fw_mesh *mesh);
/* Linear interpolation of nodal v on the fixed mesh at x in [0, X_M], with
 * one extra node (xb, vb) (a state's moving node b with its own value). */
double fw_mesh_interp(const fw_mesh *mesh, const double *v, double xb,
                      double vb, double x);

/* ---- kernel.c: exact integrals over piecewise-linear functions */
/* G2(u) = u^2 ln|u| / 2 - 3 u^2 / 4, the second antiderivative of ln|u|. */
double fw_kernel_G2(double u);
/* The same from ln_u = ln|u| (u != 0). */
static inline double fw_kernel_G2_log(double u, double ln_u) {
  return u * u * (0.5 * ln_u - 0.75);
}
/* g(x, t) = G2(x - t) + G2(x + t). */
double fw_kernel_g(double x, double t);
/* phi(u) = u ln|u|. */
double fw_kernel_phi(double u);
/* Coefficients of int_0^a ln|x^2 - t^2| p(t) dt for p linear on nodes
 * t[0..m] with p(t[m]) = 0: the value is sum_j row[j] p_j, j < m, where
 * row[j] = (g_{j-1} - g_j)/h_{j-1} + (g_{j+1} - g_j)/h_j, g_k = g(x, t_k)
 * given in gk[0..m]. */
void fw_kernel_log_row(int m, const double *t, const double *gk, double x,
                       double *row);
/* One entry row[j] of fw_kernel_log_row (needs gk, t at j-1, j, j+1); x
 * is the point of gk: an element much shorter than its distance from x
 * has its divided difference computed from x and t, not from gk, whose
 * difference would lose |x|/h_j of its digits. */
double fw_kernel_log_entry(int j, const double *t, const double *gk,
                           double x);
/* ---- kernel_near.c: g(x, t) for a t that moves little between calls */
/* g(x, t) near t0 for one x, by its Taylor polynomial there. */
typedef struct {
  double t0;   /* the reference (NaN: none yet) */
  double emax; /* the largest |t - t0| its polynomial serves */
  double c[7]; /* g(x, t0 + e) = sum_k c[k] e^k */
} fw_kernel_near;
/* g(x, t) from the polynomial at t0 when t is near it (relative to x -+
 * t0), else from logarithms taken afresh at t, which becomes k's t0; at t0
 * itself fw_kernel_g's value. */
double fw_kernel_g_near(fw_kernel_near *k, double x, double t);
void fw_kernel_near_reset(fw_kernel_near *k);
/* dg/dt at (x, t), by k's polynomial when t is near its t0 (k unchanged). */
double fw_kernel_g_near_dt(const fw_kernel_near *k, double x, double t);
/* int_{-a}^{a} q(t)/(t - x) dt (principal value) of the even extension of
 * q linear on t[0..m], q(t[m]) = 0, given nodal q[0..m-1]. */
double fw_kernel_hilbert(int m, const double *t, const double *q, double x);

/* ---- fields.c: the fields of a state on the fixed mesh */
typedef struct {
  double N;      /* cycles */
  double a;      /* contact half-width */
  int m;         /* active fixed nodes X[0..m-1]; then b = a - delta, a */
  double *p;     /* nodal pressure on fixed nodes (0 beyond the contact) */
  double *w;     /* nodal wear */
  double *s;     /* nodal slip */
  double pb, wb, sb; /* p, w, s at the moving node b = a - delta */
  double s_edge; /* slip at the moving edge x = a */
  double W;      /* wear volume (one side) */
  int newton_iters; /* of the solves that gave this state (a polished
                       one's: its block's and the polish's) */
} fw_fields;

/* Work arrays of the contact solver, sized for all fixed nodes plus b, a. */
typedef struct {
  int M;
  double *G;    /* (M+1) x (M+1): g(X_i, X_k), row-major by i */
  double *Kfix; /* (M+1) x M, column-major: the log kernel on the fixed nodes,
                   valid for a column j while X_{j+1} is an active node */
  double *t;    /* current nodes t[0..m+1]: X_0..X_{m-1}, b, a */
  double *grow; /* g(x, t_k) for one x */
  double *gb, *ga; /* g(t_i, b), g(t_i, a) at the active fixed nodes */
  double *da_gb, *da_ga; /* their derivatives in a (contact_da.c) */
  double *da_g, *da_dg, *da_row; /* a kernel row's values, their
                                    derivatives in a, its own (the same) */
  fw_kernel_near *nb, *na; /* their logarithms at each fixed node */
  double *K;    /* n x n (n = m+1), column-major: int ln|x_i^2-t^2| phi_j */
  double *ka;   /* the same row at x = a */
  double *kc;   /* the same row at x = c* */
  double *J;    /* the Newton matrix (n+1)^2, column-major, or its Schur
                   complement (newton_matrix.c) */
  double *rhs, *r0, *sig;  /* residual, difference-quotient residual, (6.4) */
  double *row, *dws, *dwp; /* a kernel row; dw/dsigma, dw/dp at the nodes */
  double *rb;    /* dR_i/dB_i: the residual's dependence on the history */
  double *pc, *qc, *wc, *sc; /* p, q, w, s at the collocation points */
  double *kp;   /* K p at the collocation points */
  double *bhist; /* history term B of the stage at the fixed nodes */
  double Bb;     /* ... and at the committed state's moving node b */
  double b_hist; /* where that node is */
  int *ipiv;
  int lu_n;      /* J holds the LU factors of a Jacobian of this size (0:
                    none), made for the stage coefficient lu_h, used by
                    lu_age solves since (contact.c) */
  double lu_h;
  int lu_age;
  int K_m;       /* K holds the fixed columns of Kfix for m = K_m (0: none) */
  double *dsl;   /* d_i = dR_i/dw_i dw_i/dsigma_i at the collocation points */
  /* The Newton matrix through its stick block (newton_matrix.c): J holds
   * the LU of the Schur complement of the first lu_s unknowns (0: of the
   * whole matrix), Jsf the stick rows of the last three columns before. */
  int ns;        /* stick unknowns of the case's factors (0: none) */
  int lu_s;
  double *F;     /* inverse of Kfix on the stick nodes (ns x ns) */
  int *fpiv;     /* its pivots */
  double *g, *C, *v, *T; /* the case's -F^-1 1, F^-1 Kfix_SR, Kfix_RS g,
                            Kfix_RS C */
  double *Y, *E, *Jsf;   /* J_SS^-1 J_SR; kc_S, the rows of b and of the
                            load on the stick columns and the d_i, of which
                            J_RS is made; stick rows of J_SR's last 3 */
  double *kaS, sm_den;   /* ka_S and 1 + ka_S . g of the factors */
  double *nmw;   /* scratch */
} fw_work;

/* Newton's work, counted by the stage solves. */
typedef struct {
  long iterations, factorizations;
} fw_solver_stats;

/* The discrete problem of a case, in the scaled units (fw_base.h). */
typedef struct {
  fw_profile prof;
  fw_mesh mesh;
  double P, Q, Kw, kappa, kt, gamma; /* scaled model constants */
  double cstar;
  double a_inf, W_inf_removed; /* (1-gamma) W_inf one side */
  double xmax;   /* end of the fixed mesh */
  double edge;   /* delta = a - b once the edge has travelled ... */
  double edge0;  /* ... and up to a(0) (fw_disc_b) */
  double Lx;     /* the caller's length of one scaled length (messages) */
  int no_slip;   /* Q* = 0: no slip, no wear, ever */
  double *qstar; /* nodal q*(X_i), 0 beyond c* */
  double *kqstar; /* Kfix q* at the fixed nodes (slip.c) */
  double *winf;  /* nodal (1 - gamma) w_inf(X_i) (5.7), the removed wear's
                    limit a step may not pass (stage.c) */
  fw_work wk;
} fw_disc;

int fw_fields_alloc(fw_fields *f, int M);
void fw_fields_free(fw_fields *f);
/* Copy everything but the arrays' identities. */
void fw_fields_copy(fw_fields *dst, const fw_fields *src, int M);
/* The moving node b = a - delta(a) of the edge at a. Up to a(0), delta is
 * edge0, a fraction FW_EDGE0_FRACTION of the graded mesh's last element
 * inside a(0): the initial contact's square-root edge, which the short
 * element resolves at second order in n; beyond a(0) it rises smoothly
 * (a cubic in a) over FW_EDGE_RAMP travel edge lengths to edge, a fraction
 * FW_EDGE_FRACTION of the travel spacing: the advancing edge, where the
 * pressure rises almost like a step and a shorter element lets the pressure
 * at b undershoot. delta is continuous in a, so the residual is, and
 * db/da >= 1 - 1.5 / FW_EDGE_RAMP > 0. */
#define FW_EDGE_RAMP 4.0
double fw_disc_b(const fw_disc *d, double a);
/* Nodes t[0..m+1] of a state: X[0..m-1], b, a. */
void fw_fields_nodes(const fw_disc *d, const fw_fields *f, double *t);
/* Values on those nodes: fixed[0..m-1], vb at b, v_edge at a. */
void fw_fields_values(const fw_fields *f, const double *fixed, double vb,
                      double v_edge, double *v);
/* W = int_{c*}^{a} v dx of the linear interpolant of nodal v on the fixed
 * mesh. */
double fw_fields_volume(const fw_disc *d, const double *v, double a);
/* Linear interpolation of nodal v on ascending nodes t[0..n-1] at |x|
 * (the even extension; 0 beyond t[n-1]). */
double fw_fields_interp(int n, const double *t, const double *v, double x);
/* The wear rate dw/dN = 2 K_w |s| p of a state at fixed node i (2.3). */
double fw_fields_rate(const fw_disc *d, const fw_fields *f, int i);
/* Newton's first guess for the state at N + r (N - N_prev), from the state
 * f at N and f_prev at N_prev extrapolated linearly (p, p_b, a) into guess
 * (which holds a copy of f); kept as f when the extrapolated moving node b
 * would leave the mesh or pass f's last active node. */
void fw_fields_predict(const fw_disc *d, const fw_fields *f,
                       const fw_fields *f_prev, double r, fw_fields *guess);
/* Length a fixed node stands for in a sum over the nodes (trapezoid rule). */
double fw_fields_node_width(const fw_disc *d, int i);

int fw_work_alloc(fw_work *wk, const fw_mesh *mesh);
void fw_work_free(fw_work *wk);

/* ---- slip.c: (6.4), (6.5) */
/* The case's K q* at the fixed nodes (needs the work's Kfix and q*):
 * FW_ERR_NOMEM or FW_OK. */
int fw_slip_setup(fw_disc *d);
/* q[j] = p[j] - q*(t_j) on the n unknown nodes (6.5), and
 * sig[i] = int_0^a ln|(x_i^2 - t^2)/(c^2 - t^2)| q(t) dt at the collocation
 * points in the slip zone (0 in the stick zone), given K (n x n, col-major),
 * the row kc at c* and kp = K p. */
void fw_slip_sigma(const fw_disc *d, int n, const double *K, const double *kc,
                   const double *kp, const double *p, double *q, double *sig);

/* ---- wear.c: (6.3) solved pointwise for w given p and sigma */
/* w = B + h |s| p with s = sigma + gamma kt p w (B, h from the time scheme).
 * Returns w, and in *dw_dsig, *dw_dp and *dw_dB the partial derivatives; *s
 * the slip.
 * Returns 0, or -1 when the pointwise equation has no solution (block too
 * large for the third-body term). */
int fw_wear_point(double B, double h, double gkt, double p, double sig,
                  double *w, double *s, double *dw_dsig, double *dw_dp,
                  double *dw_dB);

/* ---- stage.c: the stage equation of a time step */
/* The wear after a step of a multistep scheme is w = B + h |s| p (2.3) with
 * the history term
 *   B = sum_k coef[k] w(past[k]) + hr |s| p (past[0]),
 * past[0] the committed state, past[1..] the states before it (their wear
 * interpolated with their own moving node b), h and hr the scheme's weights
 * of the new and the committed rate (times 2 K_w dN). */
#define FW_STAGE_TERMS 4
typedef struct {
  int n;
  double coef[FW_STAGE_TERMS];
  const fw_fields *past[FW_STAGE_TERMS];
  double hr, h;
} fw_stage;
/* Solve the stage for the state at N + dN into trial (which holds Newton's
 * first guess), Newton to tol; dN only labels messages; then, for a block
 * longer than one cycle, the acceptance check (no wear decrease, no driven
 * negative slip-zone pressure, no wear past its asymptote). The committed
 * state past[0] is untouched. */
int fw_stage_solve(fw_disc *d, const fw_stage *stg, fw_fields *trial,
                   double dN, double tol, fw_solver_stats *stats, char *msg);

/* ---- contact.c: (6.2) with the load condition, Newton in (p, a) */
/* Newton stops when its updates (p, a in the scaled units) fall below the
 * caller's tolerance (FW_NEWTON_TOL for single steps and the initial
 * contact), or stagnate below fw_newton_floor: FW_NEWTON_FLOOR on meshes
 * whose smallest element is at least FW_NEWTON_H_REF (the paper's cases up
 * to n = 200), growing as 1/h_min below it: the kernel rows are accurate
 * to rounding however short the elements (kernel.c), but the updates'
 * rounding grows with the conditioning of the graded mesh (a thin slip
 * zone, Q* / (mu P) = 1e-3, at n = 1600 stagnates above 1e-8 on some
 * OpenBLAS kernels, Nehalem's); the tests derive their tolerances from
 * these. */
#define FW_NEWTON_TOL 1e-12
#define FW_NEWTON_FLOOR 1e-8
#define FW_NEWTON_H_REF 1.5e-4
double fw_newton_floor(const fw_mesh *mesh);
/* Solve the cycle equations for trial given the committed state cs, the
 * history term of the stage (d->wk.bhist at the fixed nodes, d->wk.Bb at
 * d->wk.b_hist) and its coefficient h (w = B + h |s| p; h = 0: the
 * wear-free initial contact), to the Newton tolerance tol. dN only labels
 * messages. trial holds the initial guess on entry. */
int fw_contact_solve(fw_disc *d, const fw_fields *cs, fw_fields *trial,
                     double h, double dN, double tol, fw_solver_stats *stats,
                     char *msg);
/* The first-order change of the last solved state tr that a change dw of
 * its wear at the fixed nodes makes (through the history term of the
 * stage): dw on entry, the change of p at the fixed nodes on return (0
 * beyond the unknowns), that of a in *da. Solved with the last Jacobian's
 * factors, the state's or a close one's (Newton contracted with them), as
 * an implicit integrator estimates with its Newton matrix. Returns -1 (dw
 * untouched) when no factors of the state's size are at hand. */
int fw_contact_response(fw_disc *d, const fw_fields *tr, double *dw,
                        double *da);
/* The residual of the cycle equations (the m + 1 collocation rows, then the
 * load) at the pressures d->wk.pc and tr's half-width and node set, with
 * the stage as for fw_contact_solve; -1 where the pointwise wear equation
 * has no solution. The work arrays are left at that point. */
int fw_contact_residual(fw_disc *d, const fw_fields *tr, double h, double *r);

/* ---- contact_da.c: the Newton matrix's column in a */
/* dR/da (m + 2 values, as fw_contact_residual's) at the point the last
 * residual evaluated, from its work arrays. */
void fw_contact_da(fw_disc *d, const fw_fields *tr, double *col);

/* ---- newton_matrix.c: contact.c's Newton matrix through its stick block */
/* The case's factors of the stick block (after Kfix); FW_ERR_NOMEM, else
 * FW_OK (a singular stick block leaves ns = 0: the plain LU). */
int fw_newton_matrix_setup(fw_work *wk, const fw_mesh *mesh);
/* Stick unknowns eliminated for m active fixed nodes (0: none). */
int fw_newton_matrix_stick(const fw_work *wk, int m);
/* Where the Jacobian entry (i, j) of the system of m active nodes with s
 * stick unknowns is stored: J (rows and columns from s, leading dimension
 * m + 2 - s) or, in the stick rows, Jsf (columns m - 1, m, m + 1 only). */
static inline double *fw_newton_matrix_entry(fw_work *wk, int m, int s,
                                             int i, int j) {
  return i < s ? wk->Jsf + i + (size_t)(j - (m - 1)) * s
               : wk->J + (i - s) + (size_t)(j - s) * (m + 2 - s);
}
/* Factorise that Jacobian (ka, kc, K, dsl, t of its point in wk); returns
 * dgetrf's info. */
int fw_newton_matrix_factor(fw_work *wk, int m, int s);
/* rhs (lu_n values) := J^-1 rhs with the factors. */
void fw_newton_matrix_solve(fw_work *wk, double *rhs);
/* Edge element size over the travel spacing. */
#define FW_EDGE_FRACTION 0.5
#define FW_EDGE0_FRACTION 0.5

/* ---- stress.c: (4.10) */
double fw_stress_sigma_xx(int m, const double *t, const double *p,
                          const double *q, double mu, double x);

#endif
