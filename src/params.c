/* Parameter sets: one table of keys (name, unit system, bounds), the setters,
 * and the reduction of either unit system to the dimensionless model (6.1)
 * with the corrected scalings (docs/internals.md, correction 3):
 *   E* = E / (2 (1 - nu^2)),  P-bar = 2P/(pi R E*),
 *   Q-bar = 2 (mu P - Q*)/(pi mu R E*),  K_w-bar = pi mu E* K_w / 2,
 *   d-bar = d/R,  kappa-bar = pi E* / (2 kappa),  k_t-bar = pi E* / (2 k_t),
 *   p = (pi E* / 2) p-bar,  q = (pi mu E* / 2) q-bar,  s = mu R s-bar,
 *   x = R x-bar,  w = R w-bar,  W = R^2 W-bar,  sigma = (pi E* / 2) sigma-bar.
 * A case asks only for what it uses: kappa and k_t only if gamma > 0; mu in
 * the dimensionless system only when stresses are asked for. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fw_params.h"

enum { SYS_DIMLESS = 1, SYS_SI = 2, SYS_BOTH = 3 };

typedef struct {
  fw_param key;
  const char *name;
  int sys;
  double lo, hi;  /* closed bounds after the open ones are nudged inside */
  int integer;
} key_info;

#define POS 4.9406564584124654e-324 /* smallest double > 0: bound "> 0" */
#define BELOW1 0.99999999999999989  /* largest double < 1 */
#define BELOWHALF 0.49999999999999994

static const key_info KEYS[] = {
    {FW_P_BAR, "P_bar", SYS_DIMLESS, POS, 1.0, 0},
    {FW_Q_BAR, "Q_bar", SYS_DIMLESS, POS, 1.0, 0},
    {FW_KW_BAR, "Kw_bar", SYS_DIMLESS, 0, 1e6, 0},
    {FW_D_BAR, "d_bar", SYS_DIMLESS, 0, 1e6, 0},
    {FW_KAPPA_BAR, "kappa_bar", SYS_DIMLESS, 0, 1e12, 0},
    {FW_KT_BAR, "kt_bar", SYS_DIMLESS, 0, 1e12, 0},
    {FW_GAMMA, "gamma", SYS_BOTH, 0, BELOW1, 0},
    {FW_MU, "mu", SYS_BOTH, POS, 1e3, 0},
    {FW_E, "E", SYS_SI, POS, HUGE_VAL, 0},
    {FW_NU, "nu", SYS_SI, -BELOW1, BELOWHALF, 0},
    {FW_R, "R", SYS_SI, POS, HUGE_VAL, 0},
    {FW_D, "d", SYS_SI, 0, HUGE_VAL, 0},
    {FW_P, "P", SYS_SI, POS, HUGE_VAL, 0},
    {FW_Q_STAR, "Q_star", SYS_SI, 0, HUGE_VAL, 0},
    {FW_KW, "Kw", SYS_SI, 0, HUGE_VAL, 0},
    {FW_KAPPA, "kappa", SYS_SI, POS, HUGE_VAL, 0},
    {FW_KT, "kt", SYS_SI, POS, HUGE_VAL, 0},
    {FW_NODES, "nodes", SYS_BOTH, FW_NODES_MIN, FW_NODES_MAX, 1},
    {FW_SCHEME, "scheme", SYS_BOTH, FW_SCHEME_TRAPEZOID, FW_SCHEME_BDF2, 1},
    {FW_RTOL, "rtol", SYS_BOTH, 1e-12, 0.5, 0},
    {FW_ATOL, "atol", SYS_BOTH, 0, HUGE_VAL, 0},
    {FW_MESH_REFINE, "mesh_refine", SYS_BOTH, 0, 4, 1},
};
#define NKEYS ((int)(sizeof KEYS / sizeof KEYS[0]))
#define DEFAULT_NODES 200
#define DEFAULT_RTOL 1e-4

struct fw_params {
  fw_units units;
  double value[NKEYS];
  int set[NKEYS];
  char msg[FW_MSG_LEN];
  fw_gprofile *profile; /* general profile (owned); NULL: (7.1) */
};

static int key_index(fw_param key) {
  for (int i = 0; i < NKEYS; i++)
    if (KEYS[i].key == key) return i;
  return -1;
}

const char *fw_param_name(fw_param key) {
  int i = key_index(key);
  return i < 0 ? NULL : KEYS[i].name;
}

int fw_param_bounds(fw_param key, double *lo, double *hi) {
  int i = key_index(key);
  if (i < 0) return FW_ERR_UNKNOWN_KEY;
  if (!lo || !hi) return FW_ERR_NULL;
  *lo = KEYS[i].lo;
  *hi = KEYS[i].hi;
  return FW_OK;
}

int fw_params_create(fw_units units, fw_params **out) {
  if (!out) return FW_ERR_NULL;
  *out = NULL;
  if (units != FW_UNITS_DIMENSIONLESS && units != FW_UNITS_SI)
    return FW_ERR_BAD_ARGUMENT;
  fw_params *p = calloc(1, sizeof *p);
  if (!p) return FW_ERR_NOMEM;
  p->units = units;
  *out = p;
  return FW_OK;
}

void fw_params_destroy(fw_params *prm) {
  if (prm) fw_gprofile_free(prm->profile);
  free(prm);
}

const char *fw_params_errmsg(const fw_params *prm) {
  return prm ? prm->msg : "NULL parameter set";
}

/* A bound as the user writes it: the open bounds (nudged inside by one
 * ulp in KEYS) as "> 0", "< 1", the closed ones as ">= 0", "<= 1e6". */
static void bound_in_words(double b, int upper, char *buf, size_t cap) {
  if (b == POS || b == -BELOW1 || b == BELOW1 || b == BELOWHALF)
    snprintf(buf, cap, "%s %g", upper ? "<" : ">",
             b == POS ? 0.0 : b == BELOWHALF ? 0.5 : b > 0 ? 1.0 : -1.0);
  else
    snprintf(buf, cap, "%s %g", upper ? "<=" : ">=", b);
}

/* "> 0", ">= 0 and < 1", "from 16 to 4000" (integers). */
static void bounds_in_words(const key_info *k, char *buf, size_t cap) {
  char lo[32], hi[32];
  if (k->integer) {
    snprintf(buf, cap, "a whole number from %g to %g", k->lo, k->hi);
    return;
  }
  bound_in_words(k->lo, 0, lo, sizeof lo);
  if (isinf(k->hi)) {
    snprintf(buf, cap, "%s", lo);
    return;
  }
  bound_in_words(k->hi, 1, hi, sizeof hi);
  snprintf(buf, cap, "%s and %s", lo, hi);
}

static int sys_of(fw_units u) {
  return u == FW_UNITS_SI ? SYS_SI : SYS_DIMLESS;
}

int fw_params_set(fw_params *prm, fw_param key, double value) {
  if (!prm) return FW_ERR_NULL;
  int i = key_index(key);
  if (i < 0)
    return fw_error(prm->msg, FW_ERR_UNKNOWN_KEY, "unknown parameter key %d",
                    (int)key);
  const key_info *k = &KEYS[i];
  if (!(k->sys & sys_of(prm->units)))
    return fw_error(prm->msg, FW_ERR_UNKNOWN_KEY,
                    "%s belongs to the %s unit system, this set is %s "
                    "(a set for %s is made with fw_params_create(%s))",
                    k->name, k->sys == SYS_SI ? "SI" : "dimensionless",
                    prm->units == FW_UNITS_SI ? "SI" : "dimensionless",
                    k->name,
                    k->sys == SYS_SI ? "FW_UNITS_SI" : "FW_UNITS_DIMENSIONLESS");
  if (isnan(value) || (!isfinite(value) && value >= k->lo && value <= k->hi))
    return fw_error(prm->msg, FW_ERR_BAD_PARAM, "%s = %g is not a finite "
                    "number", k->name, value);
  if (!(value >= k->lo && value <= k->hi)) {
    char range[96];
    bounds_in_words(k, range, sizeof range);
    char v[32];
    return fw_error(prm->msg, FW_ERR_BAD_PARAM, "%s = %s: %s must be %s",
                    k->name, fw_shortest(value, v), k->name, range);
  }
  if (k->integer && value != floor(value)) {
    char v[32];
    return fw_error(prm->msg, FW_ERR_BAD_PARAM,
                    "%s = %s: %s must be a whole number", k->name,
                    fw_shortest(value, v), k->name);
  }
  prm->value[i] = value;
  prm->set[i] = 1;
  prm->msg[0] = '\0';
  return FW_OK;
}

int fw_params_get(const fw_params *prm, fw_param key, double *value) {
  if (!prm || !value) return FW_ERR_NULL;
  int i = key_index(key);
  if (i < 0) return FW_ERR_UNKNOWN_KEY;
  if (!prm->set[i]) return FW_ERR_MISSING_PARAM;
  *value = prm->value[i];
  return FW_OK;
}

/* The required keys found missing so far: the first named with why it is
 * needed, "gamma is missing (...)", the others after it by name, "; also
 * missing: Kw, E", so that one message names every missing key. */
typedef struct {
  char *msg;
  int n;
} missing_keys;

/* The value of a required key into *v, or the key added to the missing
 * ones. */
static void need(const fw_params *prm, fw_param key, const char *why,
                 double *v, missing_keys *miss) {
  int i = key_index(key);
  size_t len;
  if (prm->set[i]) {
    *v = prm->value[i];
  } else if (miss->n++ == 0) {
    fw_error(miss->msg, FW_ERR_MISSING_PARAM, "%s is missing (%s)",
             KEYS[i].name, why);
  } else {
    len = strlen(miss->msg);
    snprintf(miss->msg + len, FW_MSG_LEN - len, "%s%s",
             miss->n == 2 ? "; also missing: " : ", ", KEYS[i].name);
  }
}

#define NEED(key, why, var) need(prm, key, why, &(var), miss)

/* A general profile replaces the keys of (7.1): refuse a set with both. */
static int no_closed_form_key(const fw_params *prm, fw_param key, char *msg) {
  int i = key_index(key);
  if (prm->set[i])
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "%s = %.17g is set, and so is a general profile, which "
                    "replaces it: give one of them", KEYS[i].name,
                    prm->value[i]);
  return FW_OK;
}

/* A key of the closed-form profile (7.1): required without a general
 * profile, refused with one (unless a key is missing already, which is
 * said first). */
#define NEED_SHAPE(key, why, var)                                      \
  do {                                                                 \
    if (!prm->profile)                                                 \
      NEED(key, why, var);                                             \
    else if (miss->n == 0 && no_closed_form_key(prm, key, miss->msg))  \
      return FW_ERR_BAD_PARAM;                                         \
  } while (0)

static int from_dimensionless(const fw_params *prm, fw_model *m,
                              missing_keys *miss) {
  char *msg = miss->msg;
  NEED(FW_P_BAR, "normal load", m->P);
  NEED(FW_Q_BAR, "stick-zone load (mu P - Q*) scaled", m->Q);
  NEED(FW_KW_BAR, "wear coefficient", m->Kw);
  NEED_SHAPE(FW_D_BAR, "flat half-width; 0 for the Hertz cylinder", m->d);
  if (m->gamma > 0) {
    NEED(FW_KAPPA_BAR, "gamma > 0 needs the third-body compression "
         "compliance", m->kappa);
    NEED(FW_KT_BAR, "gamma > 0 needs the third-body shear compliance",
         m->kt);
  }
  if (miss->n > 0)
    return FW_ERR_MISSING_PARAM;
  if (m->Q > m->P)
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "Q_bar = %.17g must be <= P_bar = %.17g (a larger Q_bar "
                    "means a negative Q*)", m->Q, m->P);
  m->Lx = m->Lp = m->Lq = m->Ls = m->Lw = m->LW = 1.0;
  return FW_OK;
}

static int from_si(const fw_params *prm, fw_model *m, missing_keys *miss) {
  char *msg = miss->msg;
  double E = 0, nu = 0, R = 0, d = 0, P = 0, Qs = 0, Kw = 0, kappa = 0, kt = 0;
  NEED(FW_E, "Young's modulus", E);
  NEED(FW_NU, "Poisson's ratio", nu);
  R = 1.0; /* a general profile's length unit: 1 m */
  NEED_SHAPE(FW_R, "edge radius", R);
  NEED_SHAPE(FW_D, "flat half-width; 0 for the Hertz cylinder", d);
  NEED(FW_P, "normal load per unit length", P);
  NEED(FW_Q_STAR, "tangential load amplitude", Qs);
  NEED(FW_MU, "SI cases need the friction coefficient", m->mu);
  NEED(FW_KW, "wear coefficient", Kw);
  if (m->gamma > 0) {
    NEED(FW_KAPPA, "gamma > 0 needs the third-body compression modulus",
         kappa);
    NEED(FW_KT, "gamma > 0 needs the third-body shear modulus", kt);
  }
  if (miss->n > 0)
    return FW_ERR_MISSING_PARAM;
  if (!(Qs < m->mu * P))
    return fw_error(msg, FW_ERR_BAD_PARAM,
                    "Q_star = %.17g must be < mu P = %.17g (Q_star >= mu P is "
                    "gross slip: no stick zone)", Qs, m->mu * P);
  double Es = E / (2.0 * (1.0 - nu * nu));
  m->P = 2.0 * P / (M_PI * R * Es);
  /* Q* = 0 gives Q-bar = P-bar exactly: the no-slip case (case_create.c) */
  m->Q = Qs == 0 ? m->P : 2.0 * (m->mu * P - Qs) / (M_PI * m->mu * R * Es);
  m->Kw = M_PI * m->mu * Es * Kw / 2.0;
  m->d = d / R;
  m->kappa = m->gamma > 0 ? M_PI * Es / (2.0 * kappa) : 0;
  m->kt = m->gamma > 0 ? M_PI * Es / (2.0 * kt) : 0;
  /* the dimensionless bounds hold for the derived values too */
  const struct { fw_param key; double v; } derived[] = {
      {FW_P_BAR, m->P}, {FW_KW_BAR, m->Kw}, {FW_D_BAR, m->d},
      {FW_KAPPA_BAR, m->kappa}, {FW_KT_BAR, m->kt}};
  for (size_t i = 0; i < sizeof derived / sizeof derived[0]; i++) {
    const key_info *k = &KEYS[key_index(derived[i].key)];
    if (!(derived[i].v >= k->lo && derived[i].v <= k->hi)) {
      char range[96];
      bounds_in_words(k, range, sizeof range);
      return fw_error(msg, FW_ERR_BAD_PARAM,
                      "the SI values give %s = %.6g, and %s must be %s "
                      "(check the units of E, R, P, Kw, kappa, kt: Pa, m, "
                      "N/m, 1/Pa)", k->name, derived[i].v, k->name, range);
    }
  }
  m->Lx = R;
  m->Lp = M_PI * Es / 2.0;
  m->Lq = M_PI * m->mu * Es / 2.0;
  m->Ls = m->mu * R;
  m->Lw = R;
  m->LW = R * R;
  return FW_OK;
}

int fw_params_to_model(const fw_params *prm, fw_model *m, char *msg) {
  missing_keys missing = {msg, 0}, *miss = &missing;
  memset(m, 0, sizeof *m);
  m->units = prm->units;
  /* without gamma, as with gamma = 0, the third body's keys are not needed */
  NEED(FW_GAMMA, "share of wear kept as third body; 0 removes all", m->gamma);
  int imu = key_index(FW_MU), in = key_index(FW_NODES);
  m->has_mu = prm->set[imu];
  m->mu = m->has_mu ? prm->value[imu] : NAN;
  m->nodes = prm->set[in] ? (int)prm->value[in] : DEFAULT_NODES;
  int irf = key_index(FW_MESH_REFINE);
  m->refine = prm->set[irf] ? (int)prm->value[irf] : 0;
  int isch = key_index(FW_SCHEME);
  m->scheme = prm->set[isch] ? (int)prm->value[isch] : FW_SCHEME_TRAPEZOID;
  int irt = key_index(FW_RTOL), iat = key_index(FW_ATOL);
  m->rtol = prm->set[irt] ? prm->value[irt] : DEFAULT_RTOL;
  m->atol = prm->set[iat] ? prm->value[iat] : 0.0;
  return prm->units == FW_UNITS_SI ? from_si(prm, m, miss)
                                   : from_dimensionless(prm, m, miss);
}

/* fw_case_create reports into the parameter set's message. */
char *fw_params_msgbuf(fw_params *prm) { return prm->msg; }

/* ------------------------------------------------------------ general profiles */

const fw_gprofile *fw_params_profile(const fw_params *prm) {
  return prm->profile;
}

/* Replace the profile by gp (a new one, or NULL) once it was accepted. */
static int take_profile(fw_params *prm, int st, fw_gprofile *gp) {
  if (st) return st;
  fw_gprofile_free(prm->profile);
  prm->profile = gp;
  prm->msg[0] = '\0';
  return FW_OK;
}

int fw_params_set_profile_table(fw_params *prm, size_t n, const double *x,
                                const double *f) {
  if (!prm) return FW_ERR_NULL;
  fw_gprofile *gp = NULL;
  int st = fw_gprofile_table(n, x, f, &gp, prm->msg);
  return take_profile(prm, st, gp);
}

int fw_params_set_profile_function(fw_params *prm, fw_profile_fn fn,
                                   void *user) {
  if (!prm) return FW_ERR_NULL;
  fw_gprofile *gp = NULL;
  int st = fw_gprofile_function(fn, user, &gp, prm->msg);
  return take_profile(prm, st, gp);
}

int fw_params_clear_profile(fw_params *prm) {
  if (!prm) return FW_ERR_NULL;
  return take_profile(prm, FW_OK, NULL);
}
