/* Private types and module interfaces of fretwear, shared by src/ only.
 *
 * Internally everything is in the paper's dimensionless units (6.1) with the
 * corrections listed in the README (s-bar = s/(mu R), k_t-bar = pi E* / (2 k_t)),
 * further rescaled by the closed-form initial half-width a(0) so that lengths
 * and pressures are O(1) in the linear systems: x = a0 X, p = a0 P, w = a0^2 W,
 * s = a0^2 S, K_w -> K_w a0, kappa -> kappa a0, k_t -> k_t a0 (the equations
 * (6.2)-(6.5) keep their form). The API converts on the way in and out.
 */
#ifndef FW_INTERNAL_H
#define FW_INTERNAL_H

#include <stddef.h>
#include <gsl/gsl_math.h> /* M_PI under strict C99 */
#include "fretwear.h"

#define FW_MSG_LEN 256

/* ---- errors.c */
/* Format a message into buf (FW_MSG_LEN bytes) and return status. */
int fw_error(char *buf, int status, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* ---- params.c */
/* The dimensionless model every case is reduced to (6.1). */
typedef struct {
  double P, Q, Kw, d, gamma, kappa, kt; /* bars */
  double mu;                            /* NAN when not given */
  int has_mu;
  int nodes;
  int scheme; /* fw_scheme of fw_step_block */
  double rtol, atol; /* fw_advance's tolerances (atol in the caller's w units) */
  fw_units units;
  /* SI scales (1 for dimensionless): x_SI = Lx * x_bar etc. */
  double Lx, Lp, Lq, Ls, Lw, LW;
} fw_model;

/* Validate prm and reduce it to a dimensionless model; message into msg. */
int fw_params_to_model(const fw_params *prm, fw_model *m, char *msg);
/* The general profile of a parameter set (profile_general.c), NULL when
 * none was set. */
typedef struct fw_gprofile fw_gprofile;
const fw_gprofile *fw_params_profile(const fw_params *prm);
/* The message buffer of a parameter set (fw_case_create reports there). */
char *fw_params_msgbuf(fw_params *prm);

/* ---- roots.c */
/* Root of f in [lo, hi] (f(lo), f(hi) finite, of opposite sign, checked);
 * what names the equation in messages. */
int fw_root_bracketed(double (*f)(double, void *), void *par, double lo,
                      double hi, double *root, const char *what, char *msg);

/* ---- profile.c: flat punch with rounded edges (7.1), R = 1 */
double fw_profile_f(double x, double d);
/* Left side of the half-width equation a^2 acos(d/a) - d sqrt(a^2-d^2). */
double fw_halfwidth_lhs(double a, double d);
/* Solve fw_halfwidth_lhs(a, d) = pi*load for a > d (load > 0), bracketing
 * root finder; returns status, message into msg. */
int fw_halfwidth_solve(double load, double d, double *a, char *msg);
/* Contact pressure pi-bar(x, a) of half-width a (C1), |x| <= a. */
double fw_punch_pressure(double x, double a, double d);
/* Antiderivatives H(x) = int F, M(x) = int x F of the outer Hilbert
 * transform F(x) = int_{-a}^{a} pi-bar(t,a)/(x-t) dt, x >= a (additive
 * constants arbitrary but fixed; F in profile.c). */
double fw_punch_outer_H(double x, double a, double d);
double fw_punch_outer_M(double x, double a, double d);

/* ---- stick.c: (3.6), (3.7), (7.2) */
/* c* from (7.2); q*(x) = pi-bar(x, c*). */
int fw_stick_solve(double Q, double d, double *cstar, char *msg);
double fw_stick_qstar(double x, double cstar, double d);

/* ---- mesh.c */
typedef struct {
  int M;      /* fixed nodes X[0..M], X[0] = 0 */
  double *X;
  int ic;     /* index of c* */
  int id;     /* index of d (0 when d = 0) */
  double h_travel; /* spacing of the uniform segment the edge travels in */
  double h_min;    /* the smallest element */
} fw_mesh;
/* Elements the mesh always gives the slip zone [c*, a(0)] and the edge's
 * travel [a(0), xmax] each: the larger of FW_MESH_MIN_WEAR and n /
 * FW_MESH_WEAR_SHARE; nodes below the sum of the minimums: FW_ERR_MESH. */
#define FW_MESH_MIN_WEAR 6
#define FW_MESH_WEAR_SHARE 8
/* Stick-side elements next to c* and d at most 1/FW_MESH_RESOLVE_SLIP of
 * the slip zone and 1/FW_MESH_RESOLVE_EDGE of the rounded edge a(0) - d
 * (mesh.c); FW_MESH_MAX_NODES is the largest accepted nodes. */
#define FW_MESH_RESOLVE_SLIP 1.5
#define FW_MESH_RESOLVE_EDGE 2
#define FW_MESH_MAX_NODES 4000
int fw_mesh_build(fw_mesh *mesh, int n, double d, double c, double xmax,
                  char *msg);
void fw_mesh_free(fw_mesh *mesh);

/* ---- kernel.c: exact integrals over piecewise-linear functions */
/* G2(u) = u^2 ln|u| / 2 - 3 u^2 / 4, the second antiderivative of ln|u|. */
double fw_kernel_G2(double u);
/* g(x, t) = G2(x - t) + G2(x + t). */
double fw_kernel_g(double x, double t);
/* phi(u) = u ln|u|. */
double fw_kernel_phi(double u);
/* Coefficients of int_0^a ln|x^2 - t^2| p(t) dt for p linear on nodes
 * t[0..m] with p(t[m]) = 0: the value is sum_j row[j] p_j, j < m, where
 * row[j] = (g_{j-1} - g_j)/h_{j-1} + (g_{j+1} - g_j)/h_j, g_k = g(x, t_k)
 * given in gk[0..m]. */
void fw_kernel_log_row(int m, const double *t, const double *gk, double *row);
/* One entry row[j] of fw_kernel_log_row (needs gk, t at j-1, j, j+1). */
double fw_kernel_log_entry(int j, const double *t, const double *gk);
/* int_{-a}^{a} q(t)/(t - x) dt (principal value) of the even extension of
 * q linear on t[0..m], q(t[m]) = 0, given nodal q[0..m-1]. */
double fw_kernel_hilbert(int m, const double *t, const double *q, double x);

/* ---- lapack */
void dgesv_(const int *n, const int *nrhs, double *a, const int *lda,
            int *ipiv, double *b, const int *ldb, int *info);
void dgetrs_(const char *trans, const int *n, const int *nrhs,
             const double *a, const int *lda, const int *ipiv, double *b,
             const int *ldb, int *info);

/* ---- the state of one cycle on the fixed mesh */
typedef struct {
  double N;      /* cycles */
  double a;      /* contact half-width */
  int m;         /* active fixed nodes X[0..m-1]; then b = a - delta, a */
  double *p;     /* nodal pressure on fixed nodes (0 beyond the contact) */
  double *w;     /* nodal wear */
  double *w_prev; /* nodal wear before the last step (BDF2 history) */
  double *s;     /* nodal slip */
  double pb, wb, sb; /* p, w, s at the moving node b = a - delta */
  double b_prev, wb_prev; /* b and w(b) of the state before the last step */
  double s_edge; /* slip at the moving edge x = a */
  double dN_last;
  int newton_iters;
  /* the error estimate (step_error.c), set on commit */
  int nhist;            /* earlier states behind this one: 0, 1 or 2 */
  double a_prev, a_prev2, dN_prev2; /* a of those states; the block before
                                       dN_last */
  int m_prev, m_prev2;  /* their active fixed nodes */
  double *p_prev, pb_prev; /* the pressure of the state before (Newton's
                              first guess extrapolates it) */
  double W;             /* wear volume of this state (one side) */
  double vel_a, vel_W, vel_p, vel_w; /* |change| / dN over the last step */
  double err_a, err_W, err_p, err_w; /* carried time-error estimates */
  long steps;           /* accepted steps since N = 0 */
} fw_state;

/* Work arrays of the contact solver, sized for all fixed nodes plus b, a. */
typedef struct {
  int M;
  double *G;    /* (M+1) x (M+1): g(X_i, X_k), row-major by i */
  double *Kfix; /* (M+1) x M, column-major: the log kernel on the fixed nodes,
                   valid for a column j while X_{j+1} is an active node */
  double *t;    /* current nodes t[0..m+1]: X_0..X_{m-1}, b, a */
  double *grow; /* g(x, t_k) for one x */
  double *K;    /* n x n (n = m+1), column-major: int ln|x_i^2-t^2| phi_j */
  double *ka;   /* the same row at x = a */
  double *kc;   /* the same row at x = c* */
  double *J;    /* (n+1)^2 Jacobian, column-major */
  double *rhs, *r0, *sig;  /* residual, difference-quotient residual, (6.4) */
  double *row, *dws, *dwp; /* a kernel row; dw/dsigma, dw/dp at the nodes */
  double *pc, *qc, *wc, *sc; /* p, q, w, s at the collocation points */
  double *bhist; /* wear history B of the step at the fixed nodes (wear.c) */
  double *lerr;  /* local error of the step's wear at the fixed nodes */
  double hc0, hc1, hr; /* B = hc0 w(N) + hc1 w(N - dN_prev) + hr |s| p(N) */
  int *ipiv;
} fw_work;

/* ---- general profiles (profile_table.c, profile_general.c,
 *      stick_general.c, asymptotic_general.c) */
/* A tabulated profile: Steffen's monotone spline through (x_k, f_k - f_0),
 * x_0 = 0, continued linearly with the end slope beyond the last point. */
typedef struct fw_table fw_table;
/* Validate (x_0 = 0, strictly ascending, finite, f non-decreasing, not all
 * equal, n >= FW_TABLE_MIN) and build; messages name the offending entry. */
#define FW_TABLE_MIN 4
int fw_table_create(size_t n, const double *x, const double *f,
                    fw_table **out, char *msg);
int fw_table_copy(const fw_table *t, fw_table **out, char *msg);
void fw_table_free(fw_table *t);
/* f and f' at x >= 0 (unscaled). */
void fw_table_eval(const fw_table *t, double x, double *f, double *fp);
size_t fw_table_size(const fw_table *t);
const double *fw_table_x(const fw_table *t);
/* Last x of the table, and the end of its flat part (the largest knot with
 * f = f_0; 0 if none). */
double fw_table_end(const fw_table *t);
double fw_table_flat(const fw_table *t);

/* A general profile, tabulated or a caller's function, evaluated in scaled
 * units: F(X) = f(L X)/L^2, F'(X) = f'(L X)/L (even in X). It carries its
 * quadrature workspace and an evaluation record, so it belongs to one owner
 * (a parameter set holds the definition, a case its own copy). */
struct fw_gprofile {
  fw_table *table;   /* owned, or NULL */
  fw_profile_fn fn;  /* or the caller's function (with user) */
  void *user;
  double f0;         /* fn: f(0), subtracted */
  double L;          /* length scale of the evaluation */
  size_t evals;      /* profile evaluations so far (cost, tests) */
  int fail;          /* first bad evaluation: what, where, the values */
  int fail_rc;
  double fail_x, fail_f, fail_fp;
  void *cq;          /* gsl_integration_cquad_workspace (function profiles) */
  void *gl[9];       /* gsl_integration_glfixed_table of order 2..8 (tables) */
};

/* A new profile of a table or a function (L = 1, no evaluation yet), and
 * the copy a case owns (workspaces its own). */
int fw_gprofile_table(size_t n, const double *x, const double *f,
                      fw_gprofile **out, char *msg);
int fw_gprofile_function(fw_profile_fn fn, void *user, fw_gprofile **out,
                         char *msg);
int fw_gprofile_copy(const fw_gprofile *src, fw_gprofile **out, char *msg);
void fw_gprofile_free(fw_gprofile *gp);
/* Subtract f(0) (function profiles) and set the scale L; status. */
int fw_gprofile_prepare(fw_gprofile *gp, double L, char *msg);
/* F and F' at X (scaled); a failure of the caller's function, a non-finite
 * value or F' < 0 is recorded (first one) and gives F = F' = 0. */
void fw_gprofile_eval(fw_gprofile *gp, double X, double *F, double *Fp);
/* FW_OK, or the recorded failure as a status with its message. */
int fw_gprofile_status(const fw_gprofile *gp, char *msg);
/* End of the table (scaled; +inf for a function), and the end of the flat
 * part f = f(0) (scaled; a function's is searched in [0, upper]). */
double fw_gprofile_end(const fw_gprofile *gp);
double fw_gprofile_flat(fw_gprofile *gp, double upper);
/* int_{lo}^{hi} g: in t when c = 0, in theta with t = c sin(theta) when
 * c > 0 (g then takes theta). Tables: Gauss-Legendre on the panels between
 * the knots (and tx, the node of a divided difference; tx = NAN: none),
 * where the spline is one cubic, graded towards tx and, when edge > 0,
 * towards both ends down to pieces of about edge (an integrand that varies
 * on that scale there); functions: GSL's cquad. Status; the quadrature's
 * error goes into msg with what. */
int fw_gprofile_integrate(fw_gprofile *gp, double (*g)(double, void *),
                          void *par, double c, double lo, double hi,
                          double tx, double edge, double *result,
                          const char *what, char *msg);
/* f of the case's profile at scaled X: the closed form (7.1) with c->d, or
 * the general profile. */
double fw_case_profile_f(fw_case *c, double X);

/* stick_general.c: (3.6), (3.7) by quadrature for a general profile */
/* The load (2/pi) int_0^a t f'(t)/sqrt(a^2 - t^2) dt a contact of
 * half-width a carries with p(+-a) = 0 ((3.7) for the symmetric f). */
int fw_general_load(fw_gprofile *gp, double a, double *load, char *msg);
/* Half-width a with fw_general_load(a) = load (bracketing root finder). */
int fw_general_halfwidth(fw_gprofile *gp, double load, double *a, char *msg);
/* pi-bar(x, a) of (3.6): the bounded pressure of half-width a, |x| < a. */
int fw_general_pressure(fw_gprofile *gp, double x, double a, double *p,
                        char *msg);

/* asymptotic_general.c: (5.1), (5.7) by quadrature (scaled units) */
int fw_gasym_solve(fw_gprofile *gp, double P, double Q, double cstar,
                   double *a_inf, double *W_removed_inf, char *msg);
int fw_gasym_pressure(fw_gprofile *gp, double x, double P, double Q,
                      double cstar, double *p, char *msg);
int fw_gasym_wear_removed(fw_gprofile *gp, double x, double P, double Q,
                          double cstar, double a_inf, double *w, char *msg);

/* ---- case struct */
#define FW_STEADY_LOG 64
struct fw_case {
  fw_model model;
  fw_mesh mesh;
  double a0;     /* closed-form a(0), the internal length scale (bars) */
  double cstar;  /* scaled */
  double a_inf, W_inf_removed; /* scaled, (1-gamma) W_inf one side */
  double xmax;   /* scaled end of the fixed mesh */
  double a0_discrete; /* scaled a(0) of the discrete solver */
  double edge;   /* delta = a - b, scaled */
  /* scaled model constants */
  double P, Kw, kappa, kt, gamma, d;
  double *qstar; /* nodal q*(X_i), 0 beyond c* */
  double *winf;  /* nodal (1 - gamma) w_inf(X_i) (5.7), the removed wear's
                    limit a step may not pass (wear.c) */
  fw_gprofile *gp; /* general profile; NULL: the closed forms (7.1) */
  fw_state st;   /* committed state */
  fw_state trial;
  fw_work wk;
  /* adaptive stepping (adapt.c) */
  double h_next;     /* block fw_advance tries next; 0: not chosen yet */
  long rejected;     /* blocks fw_advance rejected */
  long iterations, factorizations; /* Newton's work, rejected steps too */
  double steady_log[FW_STEADY_LOG][3]; /* (N, a, W) about 10 per decade */
  int nlog;
  int steady_found;
  double N_steady;
  int at_infinity;   /* fw_advance(c, inf): the closed-form asymptote */
  struct fw_case *fine; /* mesh-error companion on 2n elements (estimate.c) */
  char msg[FW_MSG_LEN];
};

/* ---- case.c */
/* Q* = 0 (Q-bar = P-bar): no slip, no wear, the state is the initial
 * contact forever (exact, no solve). */
int fw_case_no_slip(const fw_case *c);
/* Where nothing wears: a step of dN cycles that changes nothing else. */
void fw_case_idle(fw_case *c, double dN);
/* The points x[0..n-1] and out of a field getter: not NULL (n > 0), x
 * finite; the reason into c->msg. */
int fw_case_check_points(fw_case *c, size_t n, const double *x,
                         const double *out);
/* A case from a validated model and its general profile (NULL: the flat
 * punch with rounded edges); message into msg. */
int fw_case_from_model(const fw_model *m, const fw_gprofile *gp,
                       fw_case **out, char *msg);

/* ---- adapt.c */
/* Record the committed state in the steady-state log (after every commit). */
void fw_steady_record(fw_case *c);

/* ---- state helpers (contact.c) */
int fw_state_alloc(fw_state *s, int M);
void fw_state_free(fw_state *s);
void fw_state_copy(fw_state *dst, const fw_state *src, int M);
int fw_work_alloc(fw_work *wk, const fw_mesh *mesh);
void fw_work_free(fw_work *wk);

/* ---- contact.c: (6.2) with the load condition, Newton in (p, a) */
/* Newton stops when its updates (p, a in the scaled units) fall below the
 * caller's tolerance (FW_NEWTON_TOL for single steps and the initial
 * contact), or stagnate below fw_newton_floor: FW_NEWTON_FLOOR on meshes
 * whose smallest element is at least FW_NEWTON_H_REF (the paper's cases up
 * to n = 200), growing as 1/h_min below it (the rounding of the kernel
 * rows' divided differences: measured 1e-9 at h_min = 1.5e-6, 3e-8 to
 * 1.6e-7 at 3.4e-7, at N = 0); the tests derive their tolerances from
 * these. */
#define FW_NEWTON_TOL 1e-12
#define FW_NEWTON_FLOOR 1e-8
#define FW_NEWTON_H_REF 1.5e-4
double fw_newton_floor(const fw_mesh *mesh);
/* Solve the cycle equations for the trial state given the committed state
 * cs, the wear history wk.bhist and the step coefficient h of the time
 * scheme (w = B + h |s| p; h = 0: the wear-free initial contact), to the
 * Newton tolerance tol. dN only labels messages. trial holds the initial
 * guess on entry. */
int fw_contact_solve(fw_case *c, const fw_state *cs, fw_state *trial,
                     double h, double dN, double tol, char *msg);
/* Nodes t[0..m+1] of a state: X[0..m-1], b, a. */
void fw_contact_nodes(const fw_case *c, const fw_state *st, double *t);
/* Values on those nodes: fixed[0..m-1], vb at b, v_edge at a. */
void fw_contact_values(const fw_state *st, const double *fixed, double vb,
                       double v_edge, double *v);
/* Edge element size over the travel spacing. */
#define FW_EDGE_FRACTION 0.5

/* ---- slip.c: (6.4), (6.5) */
/* q[j] = p[j] - q*(t_j) on the n unknown nodes (6.5), and
 * sig[i] = int_0^a ln|(x_i^2 - t^2)/(c^2 - t^2)| q(t) dt at the collocation
 * points in the slip zone (0 in the stick zone), given K (n x n, col-major)
 * and the row kc at c*. */
void fw_slip_sigma(const fw_case *c, int n, const double *K, const double *kc,
                   const double *p, double *q, double *sig);

/* ---- wear.c: (6.3) solved pointwise for w given p and sigma */
/* w = B + h |s| p with s = sigma + gamma kt p w (B, h from the time scheme).
 * Returns w, and in *dw_dsig and *dw_dp the partial derivatives; *s the slip.
 * Returns 0, or -1 when the pointwise equation has no solution (block too
 * large for the third-body term). */
int fw_wear_point(double B, double h, double gkt, double p, double sig,
                  double *w, double *s, double *dw_dsig, double *dw_dp);

/* Solve a block of dN cycles with a time scheme (fw_scheme; dN = 1 with the
 * trapezoid rule is the paper's cycle) into c->trial, Newton to tol from
 * the committed state (extrapolate = 0) or from the last two states
 * extrapolated to N + dN, and estimate its local error (*err_norm: 1 = at
 * the tolerance); the committed state is untouched. */
int fw_wear_trial(fw_case *c, double dN, int scheme, double tol,
                  int extrapolate, double *err_norm);
/* Make the trial the committed state (with its history and estimates). */
void fw_wear_commit(fw_case *c);
/* fw_wear_trial (Newton to FW_NEWTON_TOL from the committed state) then
 * fw_wear_commit: the single steps of the API. */
int fw_wear_step(fw_case *c, double dN, int scheme);
/* W = int_{c*}^{a} v dx of the linear interpolant of nodal v on the fixed
 * mesh (scaled units). */
double fw_wear_volume(const fw_case *c, const double *v, double a);
/* The history B of the current step at any x, from the fixed nodes and the
 * committed state's own b (valid after fw_wear_step set up the step). */
double fw_wear_history_at(const fw_case *c, double x);

/* ---- step_error.c: local error of a step by Milne's device, carried
 * forward as the time-error estimate */
/* Local error of the trial tr from cs over dN: nodal wear into c->wk.lerr,
 * the errors of w (max norm), W, a and p (max norm) into tr's err_* (before
 * carrying: fw_step_error_carry); returns the norm against the tolerances
 * (1 = at tolerance). */
/* The tolerance on (a change of) the wear volume W at half-width a:
 * rtol W + atol (a - c*), scaled units. */
double fw_step_error_tol(const fw_case *c, double W, double a);
double fw_step_error_local(fw_case *c, const fw_state *cs, fw_state *tr,
                           double dN, int scheme);
/* Carry the estimates of cs forward into tr (tr's err_* hold the step's
 * local errors on entry, the carried totals on return). */
void fw_step_error_carry(const fw_case *c, const fw_state *cs, fw_state *tr,
                         double dN);

/* ---- stress.c: (4.10) */
double fw_stress_sigma_xx(int m, const double *t, const double *p,
                          const double *q, double mu, double x);

/* ---- asymptotic.c: (5.1)-(5.7), scaled units */
/* FW_ERR_DOMAIN when A = P - Q (A / P = Q* / (mu P)) is too small a share of P
 * for the differences the asymptotic state is made of. */
int fw_asym_check_ratio(double P, double A, char *msg);
int fw_asym_solve(double P, double Q, double d, double cstar, double *a_inf,
                  double *W_removed_inf, char *msg);
double fw_asym_pressure(double x, double P, double Q, double d, double cstar);
double fw_asym_shear(double x, double P, double Q, double cstar);
double fw_asym_sigma(double x, double P, double Q, double d, double cstar,
                     double mu);
double fw_asym_wear_removed(double x, double P, double Q, double d,
                            double cstar, double a_inf);

#endif
