/* The profile layer: the shape of the bodies and what follows from it
 * alone, the initial contact, the stick zone and the asymptotic state in
 * closed form (7.1) or by quadrature for a general profile, and the two
 * behind one table of operations (profile_backend.c), so that the layers
 * above never ask which one a case has. */
#ifndef FW_PROFILE_H
#define FW_PROFILE_H

#include "fw_base.h"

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

/* ---- monotone_cubic.c: Steffen's monotone cubic on n >= 2 knots x
 * ascending: the slopes yp at the knots, and f, f' at xq (the end cubics
 * continued outside [x_0, x_n-1]) */
void fw_cubic_slopes(size_t n, const double *x, const double *y, double *yp);
void fw_cubic_eval(size_t n, const double *x, const double *y,
                   const double *yp, double xq, double *f, double *fp);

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
typedef struct fw_gprofile fw_gprofile;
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

/* ---- profile_backend.c: one table of operations per profile family, as
 * libCEED's backends; chosen once when a case is made. Scaled units (a(0)
 * of the case = 1) throughout, after fw_profile_create. */
typedef struct {
  const char *kind; /* "flat_rounded" (7.1) or "general" */
  /* f(X) */
  double (*f)(void *data, double X);
  /* Half-width a > 0 of the bounded contact carrying load ((3.7), (7.2);
   * c* for the load Q-bar). */
  int (*halfwidth)(void *data, double load, double *a, char *msg);
  /* pi-bar(x, a) of (3.6), |x| < a. */
  int (*pressure)(void *data, double x, double a, double *p, char *msg);
  /* The asymptotic state (5.1)-(5.7): a_inf and (1 - gamma) W_inf, p_inf,
   * (1 - gamma) w_inf. */
  int (*asym_solve)(void *data, double P, double Q, double cstar,
                    double *a_inf, double *W_removed_inf, char *msg);
  int (*asym_pressure)(void *data, double x, double P, double Q,
                       double cstar, double *p, char *msg);
  int (*asym_wear_removed)(void *data, double x, double P, double Q,
                           double cstar, double a_inf, double *w, char *msg);
  /* FW_OK, or the first failure of a caller's function since creation. */
  int (*status)(void *data, char *msg);
  /* Where the definition ends (+inf: everywhere). */
  double (*end)(void *data);
  /* The general profile to make another case of the same shape from (NULL:
   * the closed form). */
  const fw_gprofile *(*definition)(void *data);
  void (*destroy)(void *data);
} fw_profile_ops;

typedef struct {
  const fw_profile_ops *ops;
  void *data;
  double d; /* end of the flat part (scaled): a mesh node goes there */
} fw_profile;

/* The profile of a case: the general profile gp (copied; NULL: the flat
 * punch with rounded edges of flat half-width d_bar), scaled by the a(0)
 * it gives for the load P_bar, which goes into *a0 (the case's length
 * scale, in the parameter set's units). */
int fw_profile_create(const fw_gprofile *gp, double d_bar, double P_bar,
                      fw_profile *out, double *a0, char *msg);
void fw_profile_destroy(fw_profile *pr);

#endif
