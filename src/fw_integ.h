/* The integrator layer: stepping in N, kept apart from the physics as in
 * GSL odeiv2 (step / control / evolve / driver) and SUNDIALS CVODE. The
 * schemes are data (scheme.c), the step-size law is its own file
 * (control.c), the local error estimate and its carrying forward too
 * (step_error.c), the steady-state monitor is an observer the driver calls
 * after a commit (steady.c); the driver (driver.c) takes steps through the
 * discretisation's stage solve (fw_disc.h) and never sees the equations.
 *
 * The integrator's memory is split as CVODE's is: the committed fields,
 * the multistep history (the fields of earlier states), the time-error
 * estimates and the work counters are separate structs; a trial step
 * writes only the trial fields and estimates, so a rejected step changes
 * nothing, and a commit swaps pointers. */
#ifndef FW_INTEG_H
#define FW_INTEG_H

#include "fw_disc.h"

/* ---- scheme.c: the time schemes, one table entry each */
/* The weights of one step of dN after the steps hpast[0..nhist-1] (most
 * recent first): the stage's history term B = sum_k c[k] w(N_{-k}) + br dN
 * f(N) and the new rate's weight, w(N + dN) = B + b0 dN f(N + dN), f the
 * wear rate; the explicit predictor the error estimate compares with
 * (Milne's device), w_p = sum_k pw[k] w(N_{-k}) + pr dN f(N); the local
 * error constants of the scheme, C (y(N + dN) - y_c = C dN^3 y'''), and of
 * the predictor, Cp (Cp = 0: a first-order predictor, the first step). */
#define FW_SCHEME_PAST 3
typedef struct {
  int n, np;
  double c[FW_SCHEME_PAST], pw[FW_SCHEME_PAST];
  double br, b0, pr;
  double C, Cp;
} fw_step_coef;

typedef struct {
  const char *name;
  int order;
  void (*coef)(const double *hpast, int nhist, double dN, fw_step_coef *k);
} fw_scheme_type;

/* The entry of an fw_scheme value (FW_SCHEME_TRAPEZOID, FW_SCHEME_BDF2). */
const fw_scheme_type *fw_scheme_get(int scheme);

/* ---- the integrator's memory */
#define FW_HIST 2 /* earlier states kept (BDF2 and the error estimate) */
typedef struct {
  int n;                   /* earlier states behind the committed one */
  fw_fields *past[FW_HIST]; /* most recent first */
  double dN[FW_HIST];      /* dN[0]: the last accepted step (N - N_past0),
                              dN[1] the one before */
} fw_history;

typedef struct {
  double vel_a, vel_W; /* |change| / dN over the last step */
  double err_a, err_W; /* carried time-error estimates */
  double *vel_w, *err_w; /* the same for the wear, at each fixed node */
  double *vel_p, *err_p; /* and for the pressure, at each fixed node */
} fw_estimates;

typedef struct {
  long steps;    /* accepted steps since N = 0 */
  long rejected; /* blocks fw_advance rejected */
  fw_solver_stats solver;
} fw_integ_work;

/* ---- steady.c: the end of the running-in, observed after each commit */
#define FW_STEADY_LOG 64
typedef struct {
  double log[FW_STEADY_LOG][3]; /* (N, a, W) about 10 per decade */
  int nlog;
  int found;
  double N_steady;
} fw_steady;
/* Record the committed (N, a, W); the running-in has ended at N_s when a
 * and W changed by less than rtol a and Wtol from N_s to N >= 10 N_s. */
void fw_steady_observe(fw_steady *s, double N, double a, double W,
                       double rtol, double Wtol);

/* The integrator of one case. */
typedef struct {
  fw_fields *cur, *trial; /* committed and trial fields */
  fw_history hist;
  fw_fields pool[2 + FW_HIST]; /* the storage cur, trial, hist point into */
  fw_estimates est, est_trial;
  fw_integ_work work;
  fw_steady steady;
  int scheme;            /* fw_scheme of fw_step_block and fw_advance */
  double rtol, atol_w;   /* tolerances, atol_w on the scaled wear */
  double h_next;         /* block fw_advance tries next; 0: not chosen */
  fw_stage stage;        /* the stage equation of the last step tried ... */
  double stage_dN;       /* ... and its dN */
  int M;                 /* the fixed mesh's elements */
  double *lerr;          /* local error of a step's wear at the fixed nodes */
} fw_integ;

/* Storage for a mesh of M elements, cur and trial zero. */
int fw_integ_alloc(fw_integ *ig, int M);
void fw_integ_free(fw_integ *ig);
/* Make trial the committed state at N = 0 (the initial contact). */
void fw_integ_start(fw_integ *ig);

/* ---- step_error.c: the local error of a step by Milne's device, carried
 * forward as the time-error estimate */
/* The tolerance on (a change of) the wear volume W at half-width a:
 * rtol W + atol (a - c*). */
double fw_step_error_tol(const fw_integ *ig, const fw_disc *d, double W,
                         double a);
/* Local error of the trial fields tr from the committed state over dN
 * (weights k): the errors of w and p (at each node), W and a into e;
 * returns the norm against the tolerances (1 = at tolerance). */
double fw_step_error_local(const fw_integ *ig, fw_disc *d,
                           const fw_step_coef *k, const fw_fields *tr,
                           double dN, fw_estimates *e);
/* Carry the committed estimates forward into e (the step's local errors
 * on entry, the carried totals on return). */
void fw_step_error_carry(const fw_integ *ig, const fw_fields *tr, double dN,
                         fw_estimates *e);

/* ---- control.c: the step-size law of fw_advance */
/* The block after an accepted one of dN with error norm err (1 = at the
 * tolerance) of a scheme of the given order; no growth right after a
 * rejection. */
double fw_control_accepted(double dN, double err, int order, int after_fail);
/* The block to retry after a rejected one: by the error law, or by a fixed
 * shrink when the solve failed. */
double fw_control_rejected(double dN, double err, int order, int solve_failed);
/* The largest block after an accepted one of dN_last. */
double fw_control_max_growth(double dN_last);
/* Give up: too many rejections in a row, a block below the floor. */
int fw_control_give_up(int fails, double dN, double N);
#define FW_CONTROL_MAX_FAILS 30
#define FW_CONTROL_DN_FLOOR 1e-12 /* blocks below this share of N */
#define FW_CONTROL_MAX_BLOCKS 20000 /* per call */

/* ---- driver.c: steps and runs */
/* Newton's tolerance over rtol while stepping: the iteration error (p, a ~
 * 1 in the scaled units) FW_NEWTON_SHARE of what a block may commit; and
 * FW_POLISH_SHARE for the state fw_advance returns with (driver.c solves
 * its block once more from it), so that the states a user reads satisfy
 * the cycle equations as closely as the load cycle's continuity at its
 * branch ends needs (tests/unit/test_cycle.c) and the equations' own checks
 * measure (tests/verify). On the paper's case (n = 200, rtol 1e-4, N = 0
 * to 1e6, four reports) 3e-3 took 457 Newton iterations, the polishes'
 * included, where 1e-3 throughout took 490: 173.0e6 instructions instead
 * of 177.9e6 when it was measured.
 * Looser was measured and left: at 5e-3 (435 iterations) the running-in's
 * end is seen a block later (tests/cli, steady_row), at 1e-2 (412) the runs
 * with and without the stick block eliminated differ by 1.3e-8 in W
 * (tests/unit/test_newton_matrix.c: the stepping's Newton error is carried
 * by the history, which no polish at the end removes). */
#define FW_NEWTON_SHARE 3e-3
#define FW_POLISH_SHARE 1e-3
/* One step of dN with a scheme, Newton to FW_NEWTON_TOL from the committed
 * state, committed when it succeeded, whatever its local error (the single
 * steps of the API). */
int fw_integ_step(fw_integ *ig, fw_disc *d, double dN, int scheme,
                  char *msg);
/* Where nothing wears: a step of dN that changes nothing else. */
void fw_integ_idle(fw_integ *ig, double dN);
/* fw_advance (to_steady = 0) and fw_advance_to_steady_state. */
int fw_integ_advance(fw_integ *ig, fw_disc *d, double N_target,
                     int to_steady, char *msg);

#endif
