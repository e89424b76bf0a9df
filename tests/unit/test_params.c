/* Unit tests of params.c (and the refusals of fw_case_create): the bounds of
 * every key, unit systems, integer keys, the relations checked when a case
 * is built, NULL pointers, and the SI <-> dimensionless reduction (README
 * correction 3) checked by running an SI case against its dimensionless twin.
 *
 * Independent references: the bounds reported by fw_param_bounds are
 * probed with the neighbouring doubles (nextafter), NaN and +-inf; messages
 * are checked to name the key and the refused value; the SI twin's
 * dimensionless parameters are computed here from the corrected scalings of
 * C3, and every output is converted back with the corrected unit factors. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "fw_case.h"
#include "fw_test_util.h"
#include "fw_test_cases.h"

/* ------------------------------------------------------------ helpers */

typedef struct {
  fw_param key;
  const char *name;
  int dimless, si; /* accepted in the dimensionless / SI system */
} key_row;

/* Every key of fretwear.h, with the unit systems the header assigns. */
static const key_row KEYS[] = {
    {FW_P_BAR, "P_bar", 1, 0},         {FW_Q_BAR, "Q_bar", 1, 0},
    {FW_KW_BAR, "Kw_bar", 1, 0},       {FW_D_BAR, "d_bar", 1, 0},
    {FW_KAPPA_BAR, "kappa_bar", 1, 0}, {FW_KT_BAR, "kt_bar", 1, 0},
    {FW_GAMMA, "gamma", 1, 1},         {FW_MU, "mu", 1, 1},
    {FW_E, "E", 0, 1},                 {FW_NU, "nu", 0, 1},
    {FW_R, "R", 0, 1},                 {FW_D, "d", 0, 1},
    {FW_P, "P", 0, 1},                 {FW_Q_STAR, "Q_star", 0, 1},
    {FW_KW, "Kw", 0, 1},               {FW_KAPPA, "kappa", 0, 1},
    {FW_KT, "kt", 0, 1},               {FW_NODES, "nodes", 1, 1},
    {FW_SCHEME, "scheme", 1, 1},       {FW_RTOL, "rtol", 1, 1},
    {FW_ATOL, "atol", 1, 1},           {FW_MESH_REFINE, "mesh_refine", 1, 1},
};
#define NKEYS (sizeof KEYS / sizeof KEYS[0])

static fw_params *new_set(fw_units u) {
  fw_params *p = NULL;
  assert_int_equal(fw_params_create(u, &p), FW_OK);
  assert_non_null(p);
  return p;
}


/* fw_params_set refuses value for key with FW_ERR_BAD_PARAM, a message
 * naming the key and the value, and leaves the stored value (keep) as it
 * was. */
static void expect_refused(fw_params *p, const key_row *k, double value,
                           double keep) {
  int st = fw_params_set(p, k->key, value);
  if (st != FW_ERR_BAD_PARAM)
    print_error("%s = %.17g: status %d, want FW_ERR_BAD_PARAM\n", k->name,
                value, st);
  assert_int_equal(st, FW_ERR_BAD_PARAM);
  const char *msg = fw_params_errmsg(p);
  if (!strstr(msg, k->name) || !fwt_names_value(msg, value))
    print_error("message \"%s\" does not name %s = %.17g\n", msg, k->name,
                value);
  assert_non_null(strstr(msg, k->name));
  assert_true(fwt_names_value(msg, value));
  double got = NAN;
  assert_int_equal(fw_params_get(p, k->key, &got), FW_OK);
  assert_true(got == keep); /* the refused set is unchanged */
}

/* ------------------------------------------------------------ bounds */

/* Every key: lo (and a finite hi) accepted and read back exactly; the next
 * double outside each bound, NaN, +inf and -inf refused with BAD_PARAM and a
 * message naming key and value; the set stays as it was. */
static void test_bounds_enforced_for_every_key(void **state) {
  (void)state;
  for (size_t i = 0; i < NKEYS; i++) {
    const key_row *k = &KEYS[i];
    for (int sys = 0; sys < 2; sys++) {
      if (sys == 0 ? !k->dimless : !k->si) continue;
      fw_params *p = new_set(sys == 0 ? FW_UNITS_DIMENSIONLESS : FW_UNITS_SI);
      double lo = NAN, hi = NAN, got = NAN;
      assert_int_equal(fw_param_bounds(k->key, &lo, &hi), FW_OK);
      assert_true(lo <= hi);
      assert_string_equal(fw_param_name(k->key), k->name);
      /* lo accepted exactly */
      assert_int_equal(fw_params_set(p, k->key, lo), FW_OK);
      assert_string_equal(fw_params_errmsg(p), "");
      assert_int_equal(fw_params_get(p, k->key, &got), FW_OK);
      assert_true(got == lo);
      expect_refused(p, k, nextafter(lo, -HUGE_VAL), lo);
      if (isfinite(hi)) {
        assert_int_equal(fw_params_set(p, k->key, hi), FW_OK);
        assert_int_equal(fw_params_get(p, k->key, &got), FW_OK);
        assert_true(got == hi);
        expect_refused(p, k, nextafter(hi, HUGE_VAL), hi);
        assert_int_equal(fw_params_set(p, k->key, lo), FW_OK);
      }
      expect_refused(p, k, NAN, lo);
      expect_refused(p, k, HUGE_VAL, lo);
      expect_refused(p, k, -HUGE_VAL, lo);
      fw_params_destroy(p);
    }
  }
}

/* Integer keys (nodes, scheme, mesh_refine) refuse a non-integer inside their bounds. */
/* A refused value is written in the fewest digits that read back as it:
 * nu = 0.6 as 0.6 (not 0.59999999999999998), 0.5 + 3 eps in its 16; whole
 * numbers without an exponent. */
static void test_refused_value_digits(void **state) {
  (void)state;
  fw_params *p = new_set(FW_UNITS_SI);
  assert_int_equal(fw_params_set(p, FW_NU, 0.6), FW_ERR_BAD_PARAM);
  assert_non_null(strstr(fw_params_errmsg(p), "nu = 0.6: "));
  double v = 0.5 + 3 * FW_EPS; /* 16 digits */
  assert_int_equal(fw_params_set(p, FW_NU, v), FW_ERR_BAD_PARAM);
  assert_non_null(strstr(fw_params_errmsg(p), "nu = 0.5000000000000007: "));
  assert_int_equal(fw_params_set(p, FW_P, -5e5), FW_ERR_BAD_PARAM);
  assert_non_null(strstr(fw_params_errmsg(p), "P = -500000: "));
  fw_params_destroy(p);
}

static void test_integer_keys_refuse_fractions(void **state) {
  (void)state;
  fw_params *p = new_set(FW_UNITS_DIMENSIONLESS);
  const key_row nodes = {FW_NODES, "nodes", 1, 1};
  const key_row scheme = {FW_SCHEME, "scheme", 1, 1};
  assert_int_equal(fw_params_set(p, FW_NODES, 40), FW_OK);
  expect_refused(p, &nodes, 40.5, 40);
  expect_refused(p, &nodes, nextafter(41.0, 0.0), 40);
  assert_int_equal(fw_params_set(p, FW_SCHEME, FW_SCHEME_BDF2), FW_OK);
  expect_refused(p, &scheme, 0.5, FW_SCHEME_BDF2);
  const key_row refine = {FW_MESH_REFINE, "mesh_refine", 1, 1};
  assert_int_equal(fw_params_set(p, FW_MESH_REFINE, 1), FW_OK);
  expect_refused(p, &refine, 1.5, 1);
  expect_refused(p, &refine, 5, 1);
  fw_params_destroy(p);
}

/* A key of the other unit system is FW_ERR_UNKNOWN_KEY with a message naming
 * it; the shared keys are accepted in both; unknown numbers are refused. */
static void test_wrong_unit_system_key(void **state) {
  (void)state;
  fw_params *pd = new_set(FW_UNITS_DIMENSIONLESS);
  fw_params *ps = new_set(FW_UNITS_SI);
  for (size_t i = 0; i < NKEYS; i++) {
    const key_row *k = &KEYS[i];
    double lo, hi;
    assert_int_equal(fw_param_bounds(k->key, &lo, &hi), FW_OK);
    fw_params *sets[2] = {pd, ps};
    int ok[2] = {k->dimless, k->si};
    for (int s = 0; s < 2; s++) {
      int st = fw_params_set(sets[s], k->key, lo);
      if (ok[s]) {
        assert_int_equal(st, FW_OK);
      } else {
        assert_int_equal(st, FW_ERR_UNKNOWN_KEY);
        assert_non_null(strstr(fw_params_errmsg(sets[s]), k->name));
        double v;
        assert_int_equal(fw_params_get(sets[s], k->key, &v),
                         FW_ERR_MISSING_PARAM);
      }
    }
  }
  /* numbers that are no key at all */
  const int bad[] = {-1, 6, 15, 18, 31, 41, 63, 69, 1000};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    double lo, hi, v;
    assert_int_equal(fw_params_set(pd, (fw_param)bad[i], 1.0),
                     FW_ERR_UNKNOWN_KEY);
    assert_int_equal(fw_param_bounds((fw_param)bad[i], &lo, &hi),
                     FW_ERR_UNKNOWN_KEY);
    assert_null(fw_param_name((fw_param)bad[i]));
    assert_int_equal(fw_params_get(pd, (fw_param)bad[i], &v),
                     FW_ERR_UNKNOWN_KEY);
  }
  /* an unknown unit system */
  fw_params *q = (fw_params *)&q;
  assert_int_equal(fw_params_create((fw_units)7, &q), FW_ERR_BAD_ARGUMENT);
  assert_null(q);
  fw_params_destroy(pd);
  fw_params_destroy(ps);
}

/* ------------------------------------------------------------ case_create */

/* fw_case_create fails with status want, *out = NULL, and the set's message
 * contains s1 and s2 (s2 may be NULL). */
static void expect_create_fails(fw_params *p, int want, const char *s1,
                                const char *s2) {
  fw_case *c = (fw_case *)&c; /* not NULL: the call must clear it */
  int st = fw_case_create(p, &c);
  const char *msg = fw_params_errmsg(p);
  if (st != want || !strstr(msg, s1) || (s2 && !strstr(msg, s2)))
    print_error("status %d (want %d), message \"%s\" (want \"%s\", \"%s\")\n",
                st, want, msg, s1, s2 ? s2 : "");
  assert_int_equal(st, want);
  assert_null(c);
  assert_non_null(strstr(msg, s1));
  if (s2) assert_non_null(strstr(msg, s2));
}

static void expect_create_ok(fw_params *p) {
  fw_case *c = NULL;
  int st = fw_case_create(p, &c);
  if (st) print_error("create: %d %s\n", st, fw_params_errmsg(p));
  assert_int_equal(st, FW_OK);
  assert_non_null(c);
  assert_string_equal(fw_params_errmsg(p), "");
  fw_case_destroy(c);
}

static char *fmt17(char *buf, size_t n, double v) {
  snprintf(buf, n, "%.17g", v);
  return buf;
}

/* The SI set of test_si_matches_dimensionless (values of a steel contact of
 * the paper's proportions; R a power of two so that x = R x-bar is exact). */
#define SI_E 200e9
#define SI_NU 0.3
#define SI_R 0.0625
#define SI_D (0.002 * SI_R)
#define SI_P 6.8e4
#define SI_MU 0.8
#define SI_QSTAR 2.77e4
#define SI_KW 3.6e-13
#define SI_KAPPA 1.5e11
#define SI_KT 3.0e11

static fw_params *si_params(double gamma, int nodes) {
  fw_params *p = new_set(FW_UNITS_SI);
  const struct { fw_param k; double v; } kv[] = {
      {FW_E, SI_E},         {FW_NU, SI_NU},     {FW_R, SI_R},
      {FW_D, SI_D},         {FW_P, SI_P},       {FW_Q_STAR, SI_QSTAR},
      {FW_MU, SI_MU},       {FW_KW, SI_KW},     {FW_GAMMA, gamma},
      {FW_KAPPA, SI_KAPPA}, {FW_KT, SI_KT},     {FW_NODES, nodes}};
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
    assert_int_equal(fw_params_set(p, kv[i].k, kv[i].v), FW_OK);
  return p;
}

/* Relations between values are checked by fw_case_create: each refusal has
 * its code and a message naming the value, and the set stays usable: fixing
 * the value makes the same set build a case. */
static void test_case_create_refusals(void **state) {
  (void)state;
  char b[64];
  /* Q_bar > P_bar means Q* < 0 */
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, 40, 0);
  assert_non_null(p);
  double q_bad = nextafter(FWT_P_BAR, 1.0);
  assert_int_equal(fw_params_set(p, FW_Q_BAR, q_bad), FW_OK);
  expect_create_fails(p, FW_ERR_BAD_PARAM, "Q_bar", fmt17(b, sizeof b, q_bad));
  assert_int_equal(fw_params_set(p, FW_Q_BAR, FWT_Q_BAR_HI), FW_OK);
  expect_create_ok(p);

  /* negative and NaN loads are refused at once (the set is unchanged) */
  const key_row pbar = {FW_P_BAR, "P_bar", 1, 0};
  expect_refused(p, &pbar, -FWT_P_BAR, FWT_P_BAR);
  expect_refused(p, &pbar, 0.0, FWT_P_BAR);
  expect_refused(p, &pbar, NAN, FWT_P_BAR);
  expect_create_ok(p);

  /* gamma >= 1 */
  const key_row gam = {FW_GAMMA, "gamma", 1, 1};
  expect_refused(p, &gam, 1.0, 0.0);
  expect_refused(p, &gam, 1.5, 0.0);

  /* too few nodes: refused by the set below 16 ... */
  const key_row nodes = {FW_NODES, "nodes", 1, 1};
  expect_refused(p, &nodes, 15, 40);
  expect_refused(p, &nodes, 0, 40);
  /* ... and by the mesh when the slip zone is thinner than the mesh
   * (Q* -> 0: a(0) - c* = 5e-5 a(0) at Q_bar = 0.9999 P_bar) */
  assert_int_equal(fw_params_set(p, FW_Q_BAR, 0.9999 * FWT_P_BAR), FW_OK);
  assert_int_equal(fw_params_set(p, FW_NODES, 60), FW_OK);
  expect_create_fails(p, FW_ERR_MESH, "nodes = 60", "raise nodes to 67");
  /* ... and closer still (Q* / (mu P) = 5e-5) the asymptotic closed forms
   * are refused before the mesh is built */
  assert_int_equal(fw_params_set(p, FW_Q_BAR, 0.99995 * FWT_P_BAR), FW_OK);
  expect_create_fails(p, FW_ERR_DOMAIN, "Q*/(mu P)", "5e-05");
  assert_int_equal(fw_params_set(p, FW_Q_BAR, FWT_Q_BAR_HI), FW_OK);
  expect_create_ok(p);
  fw_params_destroy(p);

  /* gamma > 0 needs kappa_bar and kt_bar */
  p = new_set(FW_UNITS_DIMENSIONLESS);
  assert_int_equal(fw_params_set(p, FW_P_BAR, FWT_P_BAR), FW_OK);
  assert_int_equal(fw_params_set(p, FW_Q_BAR, FWT_Q_BAR_HI), FW_OK);
  assert_int_equal(fw_params_set(p, FW_KW_BAR, FWT_KW_BAR), FW_OK);
  assert_int_equal(fw_params_set(p, FW_GAMMA, 0.5), FW_OK);
  assert_int_equal(fw_params_set(p, FW_NODES, 40), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "d_bar", NULL);
  assert_int_equal(fw_params_set(p, FW_D_BAR, FWT_D_BAR), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "kappa_bar", NULL);
  assert_int_equal(fw_params_set(p, FW_KAPPA_BAR, FWT_KAPPA_BAR), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "kt_bar", NULL);
  assert_int_equal(fw_params_set(p, FW_KT_BAR, FWT_KT_BAR), FW_OK);
  expect_create_ok(p);
  fw_params_destroy(p);

  /* a set without gamma, or without the load */
  p = new_set(FW_UNITS_DIMENSIONLESS);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "gamma", NULL);
  assert_int_equal(fw_params_set(p, FW_GAMMA, 0.0), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "P_bar", NULL);
  fw_params_destroy(p);

  /* SI: gross slip Q* >= mu P, a negative load, missing mu and kappa */
  p = si_params(0.5, 40);
  const double muP = SI_MU * SI_P;
  assert_int_equal(fw_params_set(p, FW_Q_STAR, muP), FW_OK);
  expect_create_fails(p, FW_ERR_BAD_PARAM, "Q_star", fmt17(b, sizeof b, muP));
  assert_int_equal(fw_params_set(p, FW_Q_STAR, 2 * muP), FW_OK);
  expect_create_fails(p, FW_ERR_BAD_PARAM, "Q_star",
                      fmt17(b, sizeof b, 2 * muP));
  assert_int_equal(fw_params_set(p, FW_Q_STAR, SI_QSTAR), FW_OK);
  expect_create_ok(p);
  const key_row psi = {FW_P, "P", 0, 1};
  expect_refused(p, &psi, -SI_P, SI_P);
  expect_refused(p, &psi, NAN, SI_P);
  fw_params_destroy(p);

  p = new_set(FW_UNITS_SI);
  const struct { fw_param k; double v; } kv[] = {
      {FW_E, SI_E}, {FW_NU, SI_NU}, {FW_R, SI_R}, {FW_D, SI_D},
      {FW_P, SI_P}, {FW_Q_STAR, SI_QSTAR}, {FW_KW, SI_KW}, {FW_GAMMA, 0.5},
      {FW_NODES, 40}};
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
    assert_int_equal(fw_params_set(p, kv[i].k, kv[i].v), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "mu", NULL);
  assert_int_equal(fw_params_set(p, FW_MU, SI_MU), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "kappa", NULL);
  assert_int_equal(fw_params_set(p, FW_KAPPA, SI_KAPPA), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "kt", NULL);
  assert_int_equal(fw_params_set(p, FW_KT, SI_KT), FW_OK);
  expect_create_ok(p);
  fw_params_destroy(p);
}

/* NULL pointers: FW_ERR_NULL, no crash; *out cleared where there is one. */
/* Every missing key is named in one message, the first with why it is
 * needed, the status FW_ERR_MISSING_PARAM; set, the next refusal names
 * only what is still missing. */
static void test_every_missing_key_named(void **state) {
  (void)state;
  static const char *const SI_REQUIRED[] = {"gamma", "E",      "nu", "R", "d",
                                            "P",     "Q_star", "mu", "Kw"};
  static const char *const DIMLESS_REQUIRED[] = {"gamma", "P_bar", "Q_bar",
                                                 "Kw_bar", "d_bar"};
  /* an empty set of either system: each required key, in one message
   * (within its buffer: the last is named whole, at the end) */
  fw_params *p = new_set(FW_UNITS_SI);
  expect_create_fails(p, FW_ERR_MISSING_PARAM,
                      "gamma is missing (share of wear kept as third body",
                      "; also missing: E, nu, R, d, P, Q_star, mu, Kw");
  for (size_t i = 0; i < sizeof SI_REQUIRED / sizeof *SI_REQUIRED; i++)
    assert_non_null(strstr(fw_params_errmsg(p), SI_REQUIRED[i]));
  fw_params_destroy(p);
  p = new_set(FW_UNITS_DIMENSIONLESS);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "gamma is missing",
                      "; also missing: P_bar, Q_bar, Kw_bar, d_bar");
  for (size_t i = 0; i < sizeof DIMLESS_REQUIRED / sizeof *DIMLESS_REQUIRED;
       i++)
    assert_non_null(strstr(fw_params_errmsg(p), DIMLESS_REQUIRED[i]));
  fw_params_destroy(p);

  /* a complete SI set less gamma and Kw: both, and then Kw alone */
  p = new_set(FW_UNITS_SI);
  const struct { fw_param k; double v; } kv[] = {
      {FW_E, SI_E}, {FW_NU, SI_NU}, {FW_R, SI_R}, {FW_D, SI_D},
      {FW_P, SI_P}, {FW_Q_STAR, SI_QSTAR}, {FW_MU, SI_MU}, {FW_NODES, 40}};
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
    assert_int_equal(fw_params_set(p, kv[i].k, kv[i].v), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "gamma is missing",
                      "; also missing: Kw");
  assert_int_equal(fw_params_set(p, FW_GAMMA, 0.0), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM,
                      "Kw is missing (wear coefficient)", NULL);
  assert_null(strstr(fw_params_errmsg(p), "also"));
  assert_int_equal(fw_params_set(p, FW_KW, SI_KW), FW_OK);
  expect_create_ok(p);
  fw_params_destroy(p);

  /* a missing key is said before a check across the set (Q* >= mu P) */
  p = new_set(FW_UNITS_SI);
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
    assert_int_equal(fw_params_set(p, kv[i].k, kv[i].v), FW_OK);
  assert_int_equal(fw_params_set(p, FW_Q_STAR, 2 * SI_MU * SI_P), FW_OK);
  assert_int_equal(fw_params_set(p, FW_GAMMA, 0.0), FW_OK);
  expect_create_fails(p, FW_ERR_MISSING_PARAM, "Kw is missing", NULL);
  fw_params_destroy(p);
}

static void test_null_pointers(void **state) {
  (void)state;
  fw_case *c = (fw_case *)&c;
  assert_int_equal(fw_case_create(NULL, &c), FW_ERR_NULL);
  assert_null(c);
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, 40, 0);
  assert_int_equal(fw_case_create(p, NULL), FW_ERR_NULL);
  assert_int_equal(fw_params_create(FW_UNITS_SI, NULL), FW_ERR_NULL);
  assert_int_equal(fw_params_set(NULL, FW_P_BAR, 1e-6), FW_ERR_NULL);
  double v, lo, hi;
  assert_int_equal(fw_params_get(NULL, FW_P_BAR, &v), FW_ERR_NULL);
  assert_int_equal(fw_params_get(p, FW_P_BAR, NULL), FW_ERR_NULL);
  assert_int_equal(fw_param_bounds(FW_P_BAR, NULL, &hi), FW_ERR_NULL);
  assert_int_equal(fw_param_bounds(FW_P_BAR, &lo, NULL), FW_ERR_NULL);
  assert_non_null(fw_params_errmsg(NULL));
  fw_params_destroy(NULL);
  /* the set still works after all this */
  expect_create_ok(p);
  fw_params_destroy(p);
}

/* ------------------------------------------------------------ SI twin */

#define TWIN_NODES 60
#define TWIN_CYCLES 300
#define TWIN_NX 257

typedef struct {
  double a, cstar, W, Wr, a0, a0d, ainf, Winf, Wrinf, N;
  double x[TWIN_NX], p[TWIN_NX], q[TWIN_NX], s[TWIN_NX], w[TWIN_NX],
      sig[TWIN_NX];
} twin_out;

static void read_out(fw_case *c, const double *x, twin_out *o) {
  assert_int_equal(fw_get_half_width(c, &o->a), FW_OK);
  assert_int_equal(fw_get_stick_half_width(c, &o->cstar), FW_OK);
  assert_int_equal(fw_get_wear_volume(c, &o->W), FW_OK);
  assert_int_equal(fw_get_removed_volume(c, &o->Wr), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0, &o->a0), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A0_DISCRETE, &o->a0d), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_A_INF, &o->ainf), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_W_INF, &o->Winf), FW_OK);
  assert_int_equal(fw_get_scalar(c, FW_SCALAR_W_REMOVED_INF, &o->Wrinf), FW_OK);
  assert_int_equal(fw_get_cycles(c, &o->N), FW_OK);
  memcpy(o->x, x, sizeof o->x);
  assert_int_equal(fw_get_pressure(c, TWIN_NX, x, o->p), FW_OK);
  assert_int_equal(fw_get_shear(c, TWIN_NX, x, o->q), FW_OK);
  assert_int_equal(fw_get_slip(c, TWIN_NX, x, o->s), FW_OK);
  assert_int_equal(fw_get_wear(c, TWIN_NX, x, o->w), FW_OK);
  assert_int_equal(fw_get_sigma_xx(c, TWIN_NX, x, o->sig), FW_OK);
}

static double absmax(const double *v, int n) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
  return m;
}

/* Profile si[] against scale * dl[], to rtol of the profile's maximum. */
static void same_profile(const double *si, const double *dl, double scale,
                         double rtol, const char *what) {
  double ref = fabs(scale) * absmax(dl, TWIN_NX), worst = 0;
  for (int i = 0; i < TWIN_NX; i++)
    worst = fmax(worst, fabs(si[i] - scale * dl[i]));
  if (!(worst <= rtol * ref))
    print_error("%s: max |SI - converted| = %.3g of max %.3g\n", what,
                worst / ref, ref);
  assert_true(worst <= rtol * ref);
}

/* An SI case (E, nu, R, d, P, Q*, mu, Kw, gamma, kappa, kt) and its
 * dimensionless twin built here with the corrected scalings (README
 * correction 3) give the same state after TWIN_CYCLES cycles and a few BDF2-free
 * trapezoid blocks: a, c*, W, p, q, s, w, sigma agree after converting units
 * (x = R x-bar, p = (pi E* / 2) p-bar, q = (pi mu E* / 2) q-bar, s = mu R s-bar,
 * w = R w-bar, W = R^2 W-bar, sigma = (pi E* / 2) sigma-bar).
 *
 * Tolerance 32 eps (of each profile's maximum, or of each scalar). Both cases
 * reduce to the same dimensionless model: the twin's inputs differ from the
 * library's reduction by at most a rounding each, x-bar -> x is exact
 * because R is a power of two, and each output passes through at most three
 * roundings of unit factors in the library and two in this test. Measured:
 * every profile bit-identical (difference 0) with the correction-3 formulas
 * written out here. A wrong scaling (the printed s/R or
 * pi mu E* / (2 k_t)) changes the results at order 1 (mu = 0.8 here). */
static void test_si_matches_dimensionless(void **state) {
  (void)state;
  const double gamma = 0.5, E = SI_E, nu = SI_NU, R = SI_R, d = SI_D,
               P = SI_P, Qs = SI_QSTAR, mu = SI_MU, Kw = SI_KW,
               kappa = SI_KAPPA, kt = SI_KT;
  const double Es = E / (2.0 * (1.0 - nu * nu));
  fw_params *pd = new_set(FW_UNITS_DIMENSIONLESS);
  const struct { fw_param k; double v; } kv[] = {
      {FW_P_BAR, 2.0 * P / (M_PI * R * Es)},
      {FW_Q_BAR, 2.0 * (mu * P - Qs) / (M_PI * mu * R * Es)},
      {FW_KW_BAR, M_PI * mu * Es * Kw / 2.0},
      {FW_D_BAR, d / R},
      {FW_KAPPA_BAR, M_PI * Es / (2.0 * kappa)},
      {FW_KT_BAR, M_PI * Es / (2.0 * kt)},
      {FW_GAMMA, gamma},
      {FW_MU, mu},
      {FW_NODES, TWIN_NODES}};
  for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
    assert_int_equal(fw_params_set(pd, kv[i].k, kv[i].v), FW_OK);
  /* the twin is the paper's regime: Q* / (mu P) and P-bar as in section 7 */
  double Pb, Qb;
  assert_int_equal(fw_params_get(pd, FW_P_BAR, &Pb), FW_OK);
  assert_int_equal(fw_params_get(pd, FW_Q_BAR, &Qb), FW_OK);
  assert_true(Pb > 0.5 * FWT_P_BAR && Pb < 2 * FWT_P_BAR);
  assert_close(1.0 - Qb / Pb, Qs / (mu * P), 1e-14, 0);

  fw_case *cd = fwt_case_of(pd);
  fw_case *cs = fwt_case_of(si_params(gamma, TWIN_NODES));
  assert_non_null(cd);
  assert_non_null(cs);
  for (int k = 0; k < TWIN_CYCLES; k++) {
    assert_int_equal(fw_step_cycle(cd), FW_OK);
    assert_int_equal(fw_step_cycle(cs), FW_OK);
  }
  const double blocks[] = {10, 20, 40, 80};
  for (size_t k = 0; k < sizeof blocks / sizeof blocks[0]; k++) {
    assert_int_equal(fw_step_block(cd, blocks[k]), FW_OK);
    assert_int_equal(fw_step_block(cs, blocks[k]), FW_OK);
  }

  static twin_out od, os;
  double ainf_bar;
  assert_int_equal(fw_get_scalar(cd, FW_SCALAR_A_INF, &ainf_bar), FW_OK);
  double xb[TWIN_NX], xs[TWIN_NX];
  for (int i = 0; i < TWIN_NX; i++) {
    xb[i] = 1.1 * ainf_bar * (2.0 * i / (TWIN_NX - 1.0) - 1.0); /* both sides */
    xs[i] = R * xb[i];
  }
  read_out(cd, xb, &od);
  read_out(cs, xs, &os);

  const double rt = 32 * FW_EPS;
  const double Lp = M_PI * Es / 2.0, Lq = M_PI * mu * Es / 2.0, Ls = mu * R;
  assert_true(os.N == od.N);
  assert_close(os.a, R * od.a, rt, 0);
  assert_close(os.cstar, R * od.cstar, rt, 0);
  assert_close(os.a0, R * od.a0, rt, 0);
  assert_close(os.a0d, R * od.a0d, rt, 0);
  assert_close(os.ainf, R * od.ainf, rt, 0);
  assert_close(os.W, R * R * od.W, rt, 0);
  assert_close(os.Wr, R * R * od.Wr, rt, 0);
  assert_close(os.Winf, R * R * od.Winf, rt, 0);
  assert_close(os.Wrinf, R * R * od.Wrinf, rt, 0);
  assert_true(od.W > 0 && od.a > od.a0d); /* wear happened */
  same_profile(os.p, od.p, Lp, rt, "p");
  same_profile(os.q, od.q, Lq, rt, "q");
  same_profile(os.s, od.s, Ls, rt, "s");
  same_profile(os.w, od.w, R, rt, "w");
  same_profile(os.sig, od.sig, Lp, rt, "sigma_xx");
  fw_case_destroy(cd);
  fw_case_destroy(cs);
}

/* The bounds are said in words, as the user writes them: open bounds with
 * < and > (not the ulp-nudged doubles), integers as a range of whole
 * numbers; a key of the other system names the set it needs. */
static void test_messages_in_words(void **state) {
  (void)state;
  static const struct {
    fw_units units;
    fw_param key;
    double value;
    const char *want;
  } rows[] = {
      {FW_UNITS_SI, FW_P, -5e5, "P = -500000: P must be > 0"},
      {FW_UNITS_SI, FW_E, 0, "E = 0: E must be > 0"},
      {FW_UNITS_SI, FW_NU, 0.5, "nu = 0.5: nu must be > -1 and < 0.5"},
      {FW_UNITS_SI, FW_NU, -1, "nu = -1: nu must be > -1 and < 0.5"},
      {FW_UNITS_SI, FW_GAMMA, 1, "gamma = 1: gamma must be >= 0 and < 1"},
      {FW_UNITS_SI, FW_Q_STAR, -1, "Q_star = -1: Q_star must be >= 0"},
      {FW_UNITS_DIMENSIONLESS, FW_P_BAR, 2,
       "P_bar = 2: P_bar must be > 0 and <= 1"},
      {FW_UNITS_DIMENSIONLESS, FW_RTOL, 0,
       "rtol = 0: rtol must be >= 1e-12 and <= 0.5"},
      {FW_UNITS_DIMENSIONLESS, FW_NODES, 15,
       "nodes = 15: nodes must be a whole number from 16 to 4000"},
      {FW_UNITS_DIMENSIONLESS, FW_NODES, 20.5,
       "nodes = 20.5: nodes must be a whole number"},
      {FW_UNITS_DIMENSIONLESS, FW_MU, NAN, "mu = nan is not a finite number"},
      {FW_UNITS_DIMENSIONLESS, FW_E, 2e11,
       "E belongs to the SI unit system, this set is dimensionless (a set "
       "for E is made with fw_params_create(FW_UNITS_SI))"},
  };
  for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    fw_params *p = new_set(rows[i].units);
    assert_int_not_equal(fw_params_set(p, rows[i].key, rows[i].value), FW_OK);
    const char *msg = fw_params_errmsg(p);
    if (!strstr(msg, rows[i].want))
      print_error("message \"%s\" lacks \"%s\"\n", msg, rows[i].want);
    assert_non_null(strstr(msg, rows[i].want));
    assert_null(strstr(msg, "e-324"));
    assert_null(strstr(msg, "0.99999"));
    fw_params_destroy(p);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_bounds_enforced_for_every_key),
      cmocka_unit_test(test_refused_value_digits),
      cmocka_unit_test(test_integer_keys_refuse_fractions),
      cmocka_unit_test(test_wrong_unit_system_key),
      cmocka_unit_test(test_messages_in_words),
      cmocka_unit_test(test_case_create_refusals),
      cmocka_unit_test(test_every_missing_key_named),
      cmocka_unit_test(test_null_pointers),
      cmocka_unit_test(test_si_matches_dimensionless),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
