/*
 * fretwear: wear of a plane elastic contact under fretting with partial slip.
 *
 * The method is Goryacheva's "wear contact problem with partial slippage":
 * two bodies of the same material pressed by a normal load P (per unit
 * length) while a tangential load oscillates between -Q* and Q* (Q* < mu P).
 * A central stick zone |x| < c* never wears; the slip zones c* <= |x| <= a(N)
 * wear by Archard's law, so the pressure moves into the stick zone, the
 * contact widens and the stress at x = -c* grows.
 *
 * Conventions of the whole API
 *   - Every function returns an int status (FW_OK = 0 or a positive fw_status)
 *     unless it says otherwise. Nothing here prints, exits or aborts.
 *   - Handles are opaque. A handle's last error message (what was wrong, with
 *     the value) is read with fw_params_errmsg / fw_case_errmsg; a failed call
 *     leaves the handle as it was and usable. The one exception is a run
 *     (fw_advance, fw_advance_to_steady_state): a failure keeps the blocks
 *     accepted before it, so the case is then at an N between its N before
 *     the call and the target, consistent there (every result, estimate and
 *     getter as after a successful call to that N), and fw_get_cycles says
 *     which N.
 *   - Tiers: everything here is the stable API, covered by the ABI baseline
 *     (abi/), except what is marked "diagnostic" (some scalar keys), whose
 *     values are kept but whose meaning may change between minor versions.
 *   - Units: results are in the unit system the parameters were given in.
 *     Dimensionless (the paper's (6.1)): lengths in R, pressure and shear
 *     p-bar = 2p/(pi E*), q-bar = 2q/(pi mu E*), slip s-bar = s/(mu R),
 *     wear w-bar = w/R, stress sigma-bar = 2 sigma/(pi E*), W-bar = W/R^2.
 *     SI: m, Pa, m (slip and wear), m^2 (W, per unit length), Pa (stress).
 *   - W(N) is one-sided: the integral of w over [c*, a(N)] (as the paper's
 *     Fig. 2). The removed volume is (1 - gamma) W(N).
 *   - Arrays: the caller owns every array; lengths are passed as size_t.
 *   - Thread safety: no global mutable state; distinct handles may be used
 *     from distinct threads at once. One handle is not to be used by two
 *     threads at the same time.
 *   - The library never changes the process's BLAS threading. With OpenBLAS
 *     on a small machine set OPENBLAS_NUM_THREADS=1 (small solves are faster).
 */
#ifndef FRETWEAR_H
#define FRETWEAR_H

#include <stddef.h>
#include "fretwear_version.h"

#if defined(FW_BUILDING_LIBRARY) && defined(__GNUC__)
#define FW_API __attribute__((visibility("default")))
#else
#define FW_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- status */

/* One list gives the enum and fw_strerror (values are never renumbered). */
#define FW_STATUS_LIST(X)                                                     \
  X(FW_OK, 0, "success")                                                     \
  X(FW_ERR_NULL, 1, "a required pointer argument is NULL")                   \
  X(FW_ERR_BAD_PARAM, 2, "a parameter value is out of range or not finite")  \
  X(FW_ERR_MISSING_PARAM, 3, "a constant the request needs was not given")   \
  X(FW_ERR_UNKNOWN_KEY, 4, "unknown or wrong-unit-system parameter key")     \
  X(FW_ERR_MESH, 5, "the mesh cannot resolve the case")                      \
  X(FW_ERR_NO_CONVERGENCE, 6, "an iteration did not converge")               \
  X(FW_ERR_STEP_REJECTED, 7, "the step was rejected; state unchanged")       \
  X(FW_ERR_SINGULAR, 8, "a linear system is singular")                       \
  X(FW_ERR_NOMEM, 9, "out of memory")                                        \
  X(FW_ERR_BAD_ARGUMENT, 10, "an argument of the call is invalid")           \
  X(FW_ERR_DOMAIN, 11, "a result was requested outside its domain")

#define FW_STATUS_ENUM_ENTRY(name, value, text) name = value,
typedef enum { FW_STATUS_LIST(FW_STATUS_ENUM_ENTRY) FW_STATUS_END_ } fw_status;
#undef FW_STATUS_ENUM_ENTRY

/* Static text for a status code ("unknown status" for a value not listed).
 * Never NULL; the string is owned by the library. */
FW_API const char *fw_strerror(int status);

/* ---------------------------------------------------------------- version */

/* FW_VERSION_NUMBER of the library actually linked (the header's macro is the
 * version compiled against). */
FW_API int fw_version_number(void);
/* "major.minor.patch", owned by the library. */
FW_API const char *fw_version_string(void);

/* ---------------------------------------------------------------- parameters */

typedef enum {
  FW_UNITS_DIMENSIONLESS = 0, /* the paper's (6.1) set */
  FW_UNITS_SI = 1             /* E, nu, R, d, P, Q*, mu, K_w, gamma, kappa, k_t */
} fw_units;

/* Parameter keys. Fixed numbers, never renumbered or removed. A key belongs
 * to one unit system (or to both: gamma, mu, the solver keys); setting a key
 * of the other system is FW_ERR_UNKNOWN_KEY. */
typedef enum {
  /* dimensionless (6.1) */
  FW_P_BAR = 0,     /* 2P/(pi R E*) > 0 */
  FW_Q_BAR = 1,     /* 2(mu P - Q*)/(pi mu R E*), 0 < Q-bar <= P-bar;
                       Q-bar = P-bar is Q* = 0 (no slip, no wear: exact) */
  FW_KW_BAR = 2,    /* pi mu E* K_w / 2 >= 0 */
  FW_D_BAR = 3,     /* d/R >= 0: half-width of the flat part */
  FW_KAPPA_BAR = 4, /* pi E* / (2 kappa) >= 0; needed only if gamma > 0 */
  FW_KT_BAR = 5,    /* pi E* / (2 k_t) >= 0; needed only if gamma > 0 */
  /* both systems */
  FW_GAMMA = 16, /* share of wear kept as third body, 0 <= gamma < 1 */
  FW_MU = 17,    /* friction coefficient; dimensionless: only for stresses */
  /* SI */
  FW_E = 32,      /* Young's modulus of both bodies, Pa */
  FW_NU = 33,     /* Poisson's ratio, -1 < nu < 0.5 */
  FW_R = 34,      /* radius of the rounded edges, m */
  FW_D = 35,      /* half-width of the flat part, m */
  FW_P = 36,      /* normal load per unit length, N/m */
  FW_Q_STAR = 37, /* tangential load amplitude per unit length, N/m;
                     0 <= Q* < mu P (0: no slip, no wear, exact) */
  FW_KW = 38,     /* wear coefficient K_w of dw/dN = 2 K_w |s| p, 1/Pa
                     (twice an Archard coefficient k per metre slid:
                     K_w = 2 k; not k itself) */
  FW_KAPPA = 39,  /* Winkler modulus of the third body, Pa; only if gamma > 0 */
  FW_KT = 40,     /* shear modulus of the third body, Pa; only if gamma > 0 */
  /* solver */
  FW_NODES = 64,  /* number of mesh elements n (an integer), default 200 */
  FW_SCHEME = 65, /* time scheme of fw_step_block and fw_advance, an
                     fw_scheme value */
  FW_RTOL = 66,   /* relative tolerance of fw_advance's local error per
                     block, default 1e-4; below about 1e-5 the edge's
                     discrete events (nodes joining the contact) set the
                     floor */
  FW_ATOL = 67,   /* absolute tolerance on the wear w, in the case's wear
                     units, default 0 (purely relative) */
  FW_MESH_REFINE = 68 /* an integer k >= 0, default 0: the mesh of FW_NODES
                     with every element split into 2^k equal ones in its
                     segment's spacing (2^k n elements), so that k = 0, 1,
                     2, ... are nested meshes of one family, as the
                     mesh-error companions are (a convergence study of
                     one's own) */
} fw_param;

/* Time schemes for blocks of cycles (values of FW_SCHEME). */
typedef enum {
  FW_SCHEME_TRAPEZOID = 0, /* the paper's (6.3) with dN for 1 (default);
                              rings for blocks far beyond the fastest wear
                              time scale */
  FW_SCHEME_BDF2 = 1       /* variable-step BDF2: L-stable, second order */
} fw_scheme;

typedef struct fw_params fw_params;

/* Create an empty parameter set for one unit system. *out receives a new
 * object owned by the caller (free with fw_params_destroy). FW_ERR_NULL (out
 * NULL), FW_ERR_BAD_ARGUMENT (an unknown unit system; *out = NULL),
 * FW_ERR_NOMEM. */
FW_API int fw_params_create(fw_units units, fw_params **out);
/* Free; NULL is allowed. */
FW_API void fw_params_destroy(fw_params *prm);
/* Set one value (units as documented at the key). Values are checked against
 * fw_param_bounds at once; relations between values (Q* < mu P, ...) are
 * checked by fw_case_create. A refused value leaves the set unchanged:
 * FW_ERR_BAD_PARAM (outside the bounds, not finite, a fraction for an
 * integer key), FW_ERR_UNKNOWN_KEY (no such key, or the other system's),
 * FW_ERR_NULL (prm NULL); the message names the key and the value. */
FW_API int fw_params_set(fw_params *prm, fw_param key, double value);
/* Read a value back; FW_ERR_MISSING_PARAM if it was never set. */
FW_API int fw_params_get(const fw_params *prm, fw_param key, double *value);
/* Closed bounds [lo, hi] a key accepts (hi may be +HUGE_VAL); an open bound
 * is reported as the nearest representable value inside it. */
FW_API int fw_param_bounds(fw_param key, double *lo, double *hi);
/* Name of a key as used in case files ("P_bar", "Q_star", ...); NULL if the
 * key is unknown. Owned by the library. */
FW_API const char *fw_param_name(fw_param key);
/* Last error of this parameter set (also set by a failed fw_case_create).
 * Owned by prm, valid until the next call on prm; "" when none. */
FW_API const char *fw_params_errmsg(const fw_params *prm);

/* ---------------------------------------------------------------- general profiles */

/* Any symmetric profile f(x) = f(-x), non-decreasing for x >= 0 (the
 * paper's section 1), instead of the flat punch with rounded edges (7.1).
 * Lengths x and f are in the set's length unit: R (x-bar, f-bar) in the
 * dimensionless system, metres in SI. A profile replaces d (FW_D_BAR, FW_D)
 * and, in SI, R (the length unit is then 1 m): a set with a profile and
 * one of those is refused by fw_case_create, naming the key. f(0) is
 * subtracted (only differences of f enter). The stick zone (3.6)-(3.7), the
 * initial half-width and the asymptotic state (5.1)-(5.7) are then computed
 * by quadrature and root finding (a few ms to a few 100 ms at create); the
 * stepping is the same as for the closed forms. Results, a(0) included,
 * are as for the closed forms (FW_SCALAR_A0 is then the quadrature value). */

/* A caller's profile: f(x) and f'(x) at x >= 0 into *f, *fprime; return 0,
 * or non-zero to report a failure (the library then refuses the case or the
 * step with FW_ERR_BAD_PARAM, naming x and the code). It must be a pure
 * function of x: it is called at create and in every step, from the
 * thread that calls the library; f' must be >= 0 (checked at every call). */
typedef int (*fw_profile_fn)(double x, void *user, double *f, double *fprime);

/* A table of n points (x[k], f[k]): x[0] = 0, x strictly ascending, f
 * non-decreasing and not all equal, all finite, n >= 4. It is interpolated
 * by Steffen's monotone cubic (GSL gsl_interp_steffen), continued
 * linearly beyond x[n-1]; the case refuses a table that ends before
 * 1.05 a_inf (the contact's reach). The arrays are copied. A refused table
 * leaves the set unchanged; the message names the entry. */
FW_API int fw_params_set_profile_table(fw_params *prm, size_t n,
                                       const double *x, const double *f);
/* A function profile (fn NULL: FW_ERR_NULL); user is passed to fn as is
 * and must stay valid as long as any case made from the set exists (cases
 * keep fn and user). The end of its flat part f = f(0), if any, is found by
 * bisection (a mesh node goes there, as at d for (7.1)). */
FW_API int fw_params_set_profile_function(fw_params *prm, fw_profile_fn fn,
                                          void *user);
/* Back to the closed form (7.1) (then d, and in SI R, are needed again). */
FW_API int fw_params_clear_profile(fw_params *prm);

/* ---------------------------------------------------------------- case */

typedef struct fw_case fw_case;

/* Build a case from a complete parameter set: the stick zone c*, q*(x), the
 * asymptotic state, the mesh, and the initial contact (N = 0) from the
 * discrete contact solver. On failure *out = NULL and the reason is in
 * fw_params_errmsg(prm). The case keeps no reference to prm. Refusals:
 *   FW_ERR_NULL           prm or out is NULL;
 *   FW_ERR_MISSING_PARAM  a constant the case needs was not set (every
 *                         missing one named);
 *   FW_ERR_BAD_PARAM      Q-bar > P-bar (Q* < 0), Q* >= mu P (gross slip),
 *                         or SI values whose dimensionless ones leave their
 *                         bounds (named, with the value);
 *   FW_ERR_DOMAIN         0 < Q* / (mu P) < 1e-4: the asymptotic closed forms
 *                         lose their accuracy (Q* = 0 itself is exact);
 *   FW_ERR_MESH           nodes cannot resolve the case: the element before
 *                         c* wider than 2/3 of the slip zone a(0) - c*, or
 *                         the flat part's wider than half of a(0) - d; the
 *                         message names both widths and the nodes that
 *                         would do (or that none up to 4000 does);
 *   FW_ERR_NO_CONVERGENCE a root bracket or the initial contact's Newton
 *                         failed (extreme P-bar, Q-bar near their bounds);
 *   FW_ERR_NOMEM. */
FW_API int fw_case_create(fw_params *prm, fw_case **out);
/* A case of prm on a mesh chosen for a tolerance on its mesh error at N:
 * the case is run to N on meshes of n = 50, ... elements, each with its
 * mesh-error companion (fw_estimate_mesh_error), until the mesh-error
 * estimates of a(N) and of W(N), each relative to its value (W's once
 * there is wear), are at most mesh_tol. The results converge at second
 * order in n, so each next n is the last times sqrt(estimate / mesh_tol)
 * (times 1.2, and at least 1.5 times the last); a mesh refused as too
 * coarse for the case is doubled. Returns that case at N with its
 * companion, so FW_ERROR_MESH and FW_ERROR_TOTAL can be read at once;
 * FW_SCALAR_NODES tells the n. The whole search costs about 2 to 3 runs
 * to N on the n it chooses (with the companions). prm's FW_NODES is not
 * used, and prm is unchanged. Statuses: those of fw_case_create and
 * fw_advance (the message names the n); FW_ERR_BAD_ARGUMENT (N not finite
 * or < 0, mesh_tol not in (0, 1)); FW_ERR_MESH when even n = 2000 (the
 * largest with a companion) does not meet mesh_tol (the message gives the
 * least estimate reached and its n). Messages in fw_params_errmsg(prm). */
FW_API int fw_case_create_for_mesh_tol(fw_params *prm, double N,
                                       double mesh_tol, fw_case **out);
/* Free; NULL is allowed. */
FW_API void fw_case_destroy(fw_case *c);
/* Last error of this case; owned by the case, "" when none. */
FW_API const char *fw_case_errmsg(const fw_case *c);

/* One load cycle with the paper's scheme: the trapezoid rule (6.3) in N with
 * dN = 1, the contact (6.2) and slip (6.4) solved by Newton. Fails as
 * fw_step_block does (a case too stiff for one cycle, K_w-bar ~ 1e6: use
 * fw_step_block with dN < 1). */
FW_API int fw_step_cycle(fw_case *c);
/* A block of dN cycles (dN > 0, not necessarily integer) with the case's
 * FW_SCHEME: by default the same trapezoid rule with dN in place of 1. If
 * Newton fails, or (dN > 1) the step would decrease the wear by more than
 * 1e-4 of its peak, drive a slip-zone pressure below -1e-4 of the peak (the
 * signs of a scheme that rings) or lift the removed wear above its
 * asymptotic profile (5.7) by 5 % of its peak (a block far too long), the
 * case is left exactly as it was and FW_ERR_STEP_REJECTED or
 * FW_ERR_NO_CONVERGENCE is returned: retry with a smaller dN.
 * FW_ERR_BAD_ARGUMENT: dN not > 0, or N + dN not finite. FW_ERR_SINGULAR
 * (dgesv INFO > 0) is mapped but not reachable from valid input: the
 * Jacobian is that of the difference kernel ln|a^2 - t^2| - ln|x^2 - t^2|
 * on distinct nodes (no logarithmic-capacity degeneracy), and the node set
 * keeps its elements from degenerating. */
FW_API int fw_step_block(fw_case *c, double dN);

/* Advance to N_target cycles (> the current N) with blocks chosen by local
 * error control, as an ODE integrator does: each block's local error is
 * estimated by comparing the implicit solution with an explicit predictor
 * (Milne's device) on the wear w, the pressure p and the half-width a, and
 * kept below FW_RTOL times their size (plus FW_ATOL on w); a block that fails
 * the test, does not converge or rings is rejected (nothing changes) and
 * retried smaller; accepted blocks grow by at most 2x. The case's FW_SCHEME
 * is used (FW_SCHEME_BDF2 is recommended: it stays accurate in blocks far
 * longer than the fastest wear time). The last block ends exactly at
 * N_target. N_target = +infinity jumps to the closed-form asymptotic state
 * (5.1)-(5.7): afterwards the getters return p_inf, w_inf, a_inf, W_inf (N is
 * reported as +HUGE_VAL) and stepping is refused (FW_ERR_DOMAIN). A case
 * where nothing wears (Q* = 0, or K_w = 0) goes to N_target at once, exactly;
 * with K_w = 0 (and Q* > 0), N_target = +infinity is refused
 * (FW_ERR_DOMAIN): the asymptotic state is that of a wearing contact, and
 * FW_SCALAR_A_INF, FW_SCALAR_W_INF keep describing it.
 * On a failure (FW_ERR_NO_CONVERGENCE after 30 rejections in a row, blocks
 * below 1e-12 N, or 20000 blocks in one call: the trapezoid rule rings near
 * the steady state, a very tight FW_RTOL takes many blocks; the message
 * says which) the case holds the last accepted state, consistent, at the N
 * fw_get_cycles reports, and a further call goes on from there. */
FW_API int fw_advance(fw_case *c, double N_target);
/* Advance as fw_advance until the running-in has ended: a(N) and W(N) have
 * changed by less than FW_RTOL of themselves over the last decade of N.
 * FW_SCALAR_N_STEADY then gives the start of that decade (the N at which the
 * running-in ended, to the tolerance); the case is left at the N where it was
 * detected (about 10x that). FW_ERR_NO_CONVERGENCE if N_max is reached first
 * (the case is then at N_max). */
FW_API int fw_advance_to_steady_state(fw_case *c, double N_max);

/* ---------------------------------------------------------------- results */

/* Fields at caller-given points x[0..n-1] (the contact is symmetric; x < 0
 * is allowed). out[0..n-1] receives the values, in the case's units; on an
 * error the status says why and out is not to be used: FW_ERR_NULL (x or out
 * NULL with n > 0), FW_ERR_BAD_ARGUMENT (a non-finite x, an unknown field),
 * FW_ERR_MISSING_PARAM (sigma_xx without mu), FW_ERR_DOMAIN (x too far out
 * to scale to the internal units, about 1e308 a(0)). */
typedef enum {
  FW_FIELD_PRESSURE = 0, /* p(x,N) >= 0; 0 outside |x| <= a(N) */
  FW_FIELD_SHEAR = 1,    /* q(x,N) at Q = Q* (3.3); dimensionless q-bar
                            needs no mu */
  FW_FIELD_SLIP = 2,     /* slip amplitude s(x,N) (6.4); 0 in the stick zone */
  FW_FIELD_WEAR = 3,     /* total linear wear w(x,N) */
  FW_FIELD_SIGMA_XX = 4  /* surface stress sigma_xx(x,N) (4.10), needs mu;
                            defined on the whole line */
} fw_field;

FW_API int fw_get_field(fw_case *c, fw_field field, size_t n, const double *x,
                        double *out);
/* Named shortcuts for fw_get_field. */
FW_API int fw_get_pressure(fw_case *c, size_t n, const double *x, double *out);
FW_API int fw_get_shear(fw_case *c, size_t n, const double *x, double *out);
FW_API int fw_get_slip(fw_case *c, size_t n, const double *x, double *out);
FW_API int fw_get_wear(fw_case *c, size_t n, const double *x, double *out);
FW_API int fw_get_sigma_xx(fw_case *c, size_t n, const double *x, double *out);

/* Mesh nodes in [0, a(N)] of the current state: *count receives the number
 * of nodes; if x is not NULL, up to cap nodes are written to x (ascending,
 * starting at 0 and ending at a(N)), nothing beyond x[cap - 1]. Useful for
 * plotting profiles. FW_ERR_NULL (c or count NULL). */
FW_API int fw_get_nodes(fw_case *c, size_t cap, double *x, size_t *count);

/* The asymptotic state N -> infinity (5.1)-(5.7) in closed form, at x:
 * FW_FIELD_PRESSURE p_inf (unbounded at x = +-c*, where +inf is NOT returned:
 * FW_ERR_DOMAIN), FW_FIELD_SHEAR q_inf (5.4), FW_FIELD_SIGMA_XX sigma_inf
 * (5.6), FW_FIELD_WEAR w_inf (5.7), FW_FIELD_SLIP: 0. */
FW_API int fw_get_asymptotic_field(fw_case *c, fw_field field, size_t n,
                                   const double *x, double *out);

/* Scalar results. The stable keys are the results; the diagnostic keys
 * (after the marked line) describe the work and the internals of the
 * numerics: their values never change, but what they count may change
 * between minor versions as the numerics improve (zstd's "advanced" tier).
 * FW_SCALAR_N_STEADY and the work totals are stable. */
typedef enum {
  FW_SCALAR_N = 0,             /* cycles done */
  FW_SCALAR_A = 1,             /* half-width a(N) */
  FW_SCALAR_C_STAR = 2,        /* stick-zone half-width c* */
  FW_SCALAR_W = 3,             /* W(N) = int_{c*}^{a(N)} w dx (one side) */
  FW_SCALAR_W_REMOVED = 4,     /* (1 - gamma) W(N) */
  FW_SCALAR_A0 = 5,            /* a(0), closed form */
  FW_SCALAR_A_INF = 6,         /* a_inf: w_inf(c*) = 0 */
  FW_SCALAR_W_INF = 7,         /* W_inf (one side) */
  FW_SCALAR_W_REMOVED_INF = 8, /* (1 - gamma) W_inf, independent of gamma */
  FW_SCALAR_P_MAX = 9,         /* max p(x,N) over the unknown nodes */
  FW_SCALAR_A0_DISCRETE = 11,  /* a(0) of the discrete contact solver */
  FW_SCALAR_N_STEADY = 14,     /* N at which the running-in ended (see
                                  fw_advance_to_steady_state); FW_ERR_DOMAIN
                                  until it has been detected */
  FW_SCALAR_STEPS = 15,        /* accepted steps (cycles or blocks) so far */
  FW_SCALAR_REJECTED = 16,     /* blocks fw_advance rejected so far */
  FW_SCALAR_NODES = 19,        /* mesh elements (FW_NODES, or the n
                                  fw_case_create_for_mesh_tol chose,
                                  times 2^FW_MESH_REFINE) */
  /* ---- diagnostic keys: values fixed, meaning may change */
  FW_SCALAR_P_MIN_RAW = 10,    /* min(0, min nodal p before clipping) over the
                                  unknown nodes (< 0 shows the
                                  undershoot the getters clip away) */
  FW_SCALAR_DN_LAST = 12,      /* block size of the last accepted step */
  FW_SCALAR_NEWTON_ITERS = 13, /* Newton iterations of the last step */
  FW_SCALAR_ITERATIONS = 17,   /* Newton iterations so far, N = 0's and
                                  rejected steps' included: the work done */
  FW_SCALAR_FACTORIZATIONS = 18 /* of them, with a fresh Jacobian (one
                                   dgesv each; the others reuse the LU
                                   factors of an earlier one, also across
                                   steps) */
} fw_scalar;

/* FW_ERR_NULL (c or value NULL), FW_ERR_BAD_ARGUMENT (an unknown key). */
FW_API int fw_get_scalar(fw_case *c, fw_scalar key, double *value);
/* Named shortcuts for fw_get_scalar. */
FW_API int fw_get_cycles(fw_case *c, double *N);
FW_API int fw_get_half_width(fw_case *c, double *a);
FW_API int fw_get_stick_half_width(fw_case *c, double *c_star);
FW_API int fw_get_wear_volume(fw_case *c, double *W);
FW_API int fw_get_removed_volume(fw_case *c, double *W_removed);

/* ---------------------------------------------------------------- errors */

/* Every result can say how accurate it is. Two sources, reported apart:
 *   FW_ERROR_TIME  the error of the stepping in N: each step's local error
 *                  (Milne's device, as in fw_advance, also for
 *                  fw_step_cycle and fw_step_block) carried forward with
 *                  the decay the solution itself shows (errors made during
 *                  the running-in fade as the state approaches the
 *                  asymptote); 0 at N = 0 and at N = infinity;
 *   FW_ERROR_MESH  the discretisation error of the mesh of n elements,
 *                  by Richardson extrapolation against a companion run on
 *                  the same mesh with every element split in two (2n
 *                  elements, nested) brought to the same N
 *                  (fw_estimate_mesh_error;
 *                  first order assumed: 2 |y(n) - y(2n)|, which also bounds
 *                  a second-order error, by 1.5x); for the scalars the
 *                  larger of that and |y(n/2) - y(n)| / 3 from a second
 *                  companion with the elements joined in pairs (n/2; where
 *                  it can run the case), which sees an error that y(n) and y(2n)
 *                  share by chance;
 *   FW_ERROR_TOTAL their sum.
 * Estimates are absolute, in the units of the result. */
typedef enum {
  FW_ERROR_TIME = 0,
  FW_ERROR_MESH = 1,
  FW_ERROR_TOTAL = 2
} fw_error_kind;

/* Bring the mesh-error companions (the case's mesh with every element split
 * in two, and with pairs joined; same tolerances) to the case's current N.
 * fw_advance does not move them: call this after each fw_advance whose N
 * the mesh error is wanted at, before FW_ERROR_MESH or FW_ERROR_TOTAL is
 * asked for (FW_ERR_DOMAIN otherwise). The companions are kept in the case
 * and continue from where the last call left them, so estimating at
 * several N along a run costs one run on 2n elements and one on n/2 in
 * all. Memory: about 4x that of the case. */
FW_API int fw_estimate_mesh_error(fw_case *c);
/* Error estimate of a scalar: FW_SCALAR_A, FW_SCALAR_W, FW_SCALAR_W_REMOVED,
 * FW_SCALAR_P_MAX (FW_ERR_DOMAIN at N = infinity, as its value); the closed
 * forms (c*, a(0), a_inf, W_inf, ...) and N report 0, FW_SCALAR_A0_DISCRETE
 * its exact error |a0_discrete - a(0)| as its mesh (and total) error, at any
 * N. Other keys: FW_ERR_BAD_ARGUMENT. The mesh part includes the difference
 * of the two runs' time errors: it means most where those are smaller. */
FW_API int fw_get_scalar_error(fw_case *c, fw_scalar key, fw_error_kind kind,
                               double *err);
/* Error estimate of a field at x[0..n-1]: FW_FIELD_PRESSURE, FW_FIELD_SHEAR
 * and FW_FIELD_WEAR for every kind, point by point (the time part from
 * each node's own estimate, interpolated between the nodes, 0 outside the
 * contact; the mesh part from the companion at x); FW_FIELD_SLIP and
 * FW_FIELD_SIGMA_XX for FW_ERROR_MESH only. */
FW_API int fw_get_field_error(fw_case *c, fw_field field, fw_error_kind kind,
                              size_t n, const double *x, double *out);

/* ---------------------------------------------------------------- load cycle and stresses below the surface */

/* Over one load cycle at the case's current N the tangential load runs
 * down from +Q* to -Q* (unloading) and back up (reloading); the pressure p
 * does not change (identical bodies). The shear follows the
 * Ciavarella-Jaeger superposition: unloading to Q,
 *   q(x, Q) = q(x, Q*) - 2 mu (p - p'),
 * p' the bounded solution of the contact equation with the current (worn)
 * gap on |x| < c', whose load is P - (Q* - Q) / (2 mu); reloading from -Q*
 * mirrors it. At Q = +Q* the shear is fw_get_shear's, at -Q* its negative;
 * |q| <= mu p, with |q| = mu p where the slip has reversed. At N = infinity
 * (fw_advance to +infinity) the whole contact |x| < c* sticks and the shear
 * is proportional to the load: q(x, Q) = (Q/Q*) q_inf(x).
 * The load is given as the ratio load_ratio = Q/Q* in [-1, 1].
 * gamma > 0 with a tangential third-body stiffness (k_t) is refused at
 * finite N (FW_ERR_DOMAIN): the layer's tangential compliance couples the
 * stick condition to q itself and the superposition does not hold. At
 * N = infinity it is not refused: the slip zones carry no pressure and the
 * stick zone has not worn, so the layer is nowhere loaded and the cycle is
 * that of gamma = 0. */
typedef enum {
  FW_BRANCH_UNLOAD = 0, /* Q from +Q* down to -Q* */
  FW_BRANCH_RELOAD = 1  /* Q from -Q* up to +Q* */
} fw_branch;

/* Shear q(x, Q) on a branch at x[0..n-1], in the units of fw_get_shear.
 * FW_ERR_BAD_ARGUMENT: an unknown branch, load_ratio outside [-1, 1], a
 * non-finite x (named). */
FW_API int fw_cycle_get_shear(fw_case *c, fw_branch branch, double load_ratio,
                              size_t n, const double *x, double *out);

/* Stresses in the lower body at the points (x[i], z[i]), z >= 0 the depth
 * (the case's length unit), at Q = load_ratio Q* on a branch, in the case's
 * stress unit (dimensionless: sigma-bar = 2 sigma / (pi E*); needs mu, as
 * sigma_xx does). out[4 i + 0..3] = sigma_xx, sigma_zz, tau_xz, sigma_yy.
 * Conventions (Johnson, Contact Mechanics): tension positive; z into the
 * lower body; the shear acts on the lower body's surface in +x at
 * Q = +Q*; sigma_zz(x, 0) = -p, tau_xz(x, 0) = -q, and sigma_xx(x, 0) at
 * Q = Q* is fw_get_sigma_xx. Plane strain: sigma_yy = nu (sigma_xx +
 * sigma_zz), nu the Poisson's ratio of the bodies (-1 < nu < 0.5; in SI
 * the FW_NU the case was made with). Closed form element by element for
 * the piecewise-linear tractions; at N = infinity the 1/sqrt parts of
 * p_inf and q_inf in closed form and the bounded part pi(x, c*) on the
 * mesh nodes. Refusals name the value: a z < 0 or a non-finite x, z
 * (FW_ERR_BAD_ARGUMENT), nu out of range (FW_ERR_BAD_PARAM), no mu
 * (FW_ERR_MISSING_PARAM), at N = infinity a surface point at x = +-c*
 * (FW_ERR_DOMAIN: unbounded). */
FW_API int fw_cycle_get_stress(fw_case *c, fw_branch branch,
                               double load_ratio, double nu, size_t n,
                               const double *x, const double *z, double *out);

/* The same over the whole cycle: M >= 2 instants equally spaced in Q on
 * each branch, ends included (unloading Q_j = (1 - 2j/(M-1)) Q*, reloading
 * Q_j = -(1 - 2j/(M-1)) Q*); out[((i * 2 + branch) * M + j) * 4 + k], k as
 * in fw_cycle_get_stress (8 M n values). Faster than M calls (the bounded
 * solutions and the logarithms of each point are shared). */
FW_API int fw_cycle_get_stress_history(fw_case *c, size_t M, double nu,
                                       size_t n, const double *x,
                                       const double *z, double *out);

/* ---------------------------------------------------------------- fatigue parameters */

/* Critical-plane parameters over the load cycle (M instants per branch as
 * fw_cycle_get_stress_history) at points (x, z), z >= 0, over the planes
 * normal to the x-z plane; a plane is given by the angle theta of its
 * normal n = (cos theta, sin theta) in (x, z), in degrees in [0, 180),
 * searched on a 0.5 degree grid and refined to 1e-6 degree:
 *   SWT          max sigma_n,max (eps_n,max - eps_n,min) / 2 (stress unit)
 *   Findley      max (tau_max - tau_min) / 2 + k_findley sigma_n,max
 *   Fatemi-Socie max (gamma_max - gamma_min) / 2
 *                    (1 + k_fs sigma_n,max / sigma_y) (strain)
 * Strains by plane-strain Hooke's law with E = 2 (1 - nu^2) E*; they are
 * true strains in both unit systems (dimensionless: E = 4 (1 - nu^2) / pi in
 * the stress unit sigma-bar). Stresses and sigma_y in the case's stress
 * unit. */
#define FW_FATIGUE_SWT 1u
#define FW_FATIGUE_FINDLEY 2u
#define FW_FATIGUE_FATEMI_SOCIE 4u
typedef struct {
  unsigned criteria; /* FW_FATIGUE_* bits: what to compute */
  double nu;         /* Poisson's ratio (as in fw_cycle_get_stress) */
  double k_findley;  /* Findley's constant (needed by FW_FATIGUE_FINDLEY) */
  double k_fs;       /* Fatemi-Socie's constant and the yield stress */
  double sigma_y;    /* (needed by FW_FATIGUE_FATEMI_SOCIE; sigma_y > 0) */
} fw_fatigue_constants;

/* out[6 i + 0..5] = SWT, its angle, Findley, its angle, Fatemi-Socie, its
 * angle at point i; entries of criteria not asked for are not written.
 * Refusals as fw_cycle_get_stress_history, and FW_ERR_MISSING_PARAM for a
 * criterion asked for without its constants (not finite; named),
 * FW_ERR_BAD_ARGUMENT for no criterion or unknown bits. */
FW_API int fw_fatigue_parameters(fw_case *c, const fw_fatigue_constants *k,
                                 size_t M, size_t n, const double *x,
                                 const double *z, double *out);

/* Ruiz's F2 at surface points x[0..n-1]: the largest tensile sigma_xx(x, 0)
 * over the cycle (M instants per branch) times the largest shear traction
 * |q(x)| over the cycle times the slip amplitude s(x, N) (fw_get_slip);
 * in stress^2 length (SI: Pa^2 m). 0 in the stick zone and outside the
 * contact. Needs mu. At N = infinity the slip is 0, so F2 = 0. */
FW_API int fw_fatigue_ruiz(fw_case *c, size_t M, size_t n, const double *x,
                           double *out);

/* Taylor's critical-distance averages of the three parameters at hot
 * spots (x[i], z[i]) along the direction into the body at beta degrees
 * from +x (d = (cos beta, sin beta), 0 <= beta <= 180; 90 is straight
 * down): the point method takes each parameter at the point L/2 along d,
 * the line method averages it over the segment of length 2L along d
 * (32-point Gauss-Legendre in s = 2L u^2, so that a 1/sqrt(s) behaviour
 * at the start is integrated exactly). L > 0 in the case's length unit.
 * out[6 i + 0..2] = point-method SWT, Findley, Fatemi-Socie; out[6 i +
 * 3..5] the line method's; entries of criteria not asked for are not
 * written. Refusals as fw_fatigue_parameters (for the points along the
 * lines too), and FW_ERR_BAD_ARGUMENT for L or beta out of range. */
FW_API int fw_fatigue_critical_distance(fw_case *c,
                                        const fw_fatigue_constants *k,
                                        size_t M, double L, double beta,
                                        size_t n, const double *x,
                                        const double *z, double *out);

/* The strengths of the singularities of the asymptotic state at x = +-c*
 * (closed form, any N; what a crack-analogue assessment needs):
 *   p_inf(x)     = pi(x, c*) + K_p / sqrt(c*^2 - x^2)        |x| < c*
 *   q_inf(x)     = K_q / sqrt(c*^2 - x^2)                    |x| < c*
 *   sigma_inf(x) = -K_sigma sign(x) / sqrt(x^2 - c*^2)      |x| > c*
 * K_p = Q* / (pi mu) (in the case's pressure unit times its length unit), K_q = mu K_p in the units of
 * fw_get_shear (dimensionless: q-bar, so K_q = K_p), K_sigma = 2 mu K_p in
 * the stress unit times the length unit. Needs mu for K_sigma (NULL
 * pointers are skipped). */
FW_API int fw_get_singularity_strengths(fw_case *c, double *K_p, double *K_q,
                                        double *K_sigma);

#ifdef __cplusplus
}
#endif
#endif /* FRETWEAR_H */
