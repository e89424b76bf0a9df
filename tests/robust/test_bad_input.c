/* Bad input, table-driven (label extreme), with GSL's aborting handler in
 * place. For every parameter key (both unit systems) and every public call
 * that takes a handle, values and arguments that are NaN, +-inf, negative,
 * zero, out of range, NULL handles, NULL arrays, a cap shorter than the
 * data, unknown enums, points outside the domain and calls in the wrong
 * order. Each must
 *   - return its documented status (fretwear.h),
 *   - leave a message on the handle that names the value or the argument,
 *   - print nothing (stdout and stderr are captured around every call),
 *   - leave the handle exactly as it was (parameter sets: the stored values;
 *     cases: the whole public state, fw_test_snapshot.h),
 *   - and leave it usable: a good call succeeds right after, with finite
 *     results.
 * The count of bad calls made is printed. */
#define _POSIX_C_SOURCE 200809L /* mkstemp, dup */
#include <fcntl.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fw_test_util.h"
#include "fw_test_cases.h"
#include "fw_test_snapshot.h"

static int CALLS; /* bad calls made */

/* ------------------------------------------------------------ silence */

/* stdout and stderr go to a temporary file between quiet_begin and
 * quiet_end, which returns how many bytes were written there. */
typedef struct { int out, err, tmp; } quiet;

static quiet quiet_begin(void) {
  quiet q;
  char name[] = "/tmp/fw_bad_input_XXXXXX";
  fflush(stdout);
  fflush(stderr);
  q.tmp = mkstemp(name);
  assert_true(q.tmp >= 0);
  unlink(name);
  q.out = dup(1);
  q.err = dup(2);
  dup2(q.tmp, 1);
  dup2(q.tmp, 2);
  return q;
}

static long quiet_end(quiet q) {
  fflush(stdout);
  fflush(stderr);
  dup2(q.out, 1);
  dup2(q.err, 2);
  close(q.out);
  close(q.err);
  long n = (long)lseek(q.tmp, 0, SEEK_END);
  close(q.tmp);
  return n;
}

/* ------------------------------------------------------------ parameters */

typedef struct {
  fw_param key;
  int dimless, si; /* belongs to the dimensionless / SI system */
} key_row;

static const key_row KEYS[] = {
    {FW_P_BAR, 1, 0},  {FW_Q_BAR, 1, 0}, {FW_KW_BAR, 1, 0}, {FW_D_BAR, 1, 0},
    {FW_KAPPA_BAR, 1, 0}, {FW_KT_BAR, 1, 0}, {FW_GAMMA, 1, 1}, {FW_MU, 1, 1},
    {FW_E, 0, 1},      {FW_NU, 0, 1},    {FW_R, 0, 1},      {FW_D, 0, 1},
    {FW_P, 0, 1},      {FW_Q_STAR, 0, 1}, {FW_KW, 0, 1},    {FW_KAPPA, 0, 1},
    {FW_KT, 0, 1},     {FW_NODES, 1, 1}, {FW_SCHEME, 1, 1},
    {FW_MESH_REFINE, 1, 1},
};
#define NKEYS (sizeof KEYS / sizeof KEYS[0])


/* Every key of each of its systems, with every kind of bad value: refused
 * with FW_ERR_BAD_PARAM (the value outside fw_param_bounds, or not finite,
 * or a fraction for an integer key), a message naming key and value, the
 * stored value unchanged; a good value is accepted right after. A value
 * the bounds admit (0 for K_w, a negative nu) must be accepted instead. */
static void test_every_key_every_bad_value(void **state) {
  (void)state;
  for (size_t i = 0; i < NKEYS; i++)
    for (int sys = 0; sys < 2; sys++) {
      const key_row *k = &KEYS[i];
      if (sys == 0 ? !k->dimless : !k->si) continue;
      fw_params *p = NULL;
      assert_int_equal(fw_params_create(sys ? FW_UNITS_SI : FW_UNITS_DIMENSIONLESS,
                                        &p), FW_OK);
      double lo, hi, got;
      assert_int_equal(fw_param_bounds(k->key, &lo, &hi), FW_OK);
      const char *name = fw_param_name(k->key);
      assert_non_null(name);
      assert_int_equal(fw_params_set(p, k->key, lo), FW_OK);
      const double bad[] = {NAN, -NAN, HUGE_VAL, -HUGE_VAL, -1.0, 0.0, -0.0,
                            -DBL_MIN, nextafter(lo, -HUGE_VAL),
                            nextafter(hi, HUGE_VAL), DBL_MAX, -DBL_MAX,
                            lo + 0.5};
      for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
        double v = bad[b];
        int integer = k->key == FW_NODES || k->key == FW_SCHEME ||
                      k->key == FW_MESH_REFINE;
        int admitted = v >= lo && v <= hi && isfinite(v) &&
                       (!integer || v == floor(v));
        quiet q = quiet_begin();
        int st = fw_params_set(p, k->key, v);
        assert_int_equal(quiet_end(q), 0);
        CALLS += !admitted;
        if (admitted) {
          assert_int_equal(st, FW_OK);
          assert_int_equal(fw_params_get(p, k->key, &got), FW_OK);
          assert_true(got == v);
        } else {
          if (st != FW_ERR_BAD_PARAM)
            print_error("%s = %g: status %d\n", name, v, st);
          assert_int_equal(st, FW_ERR_BAD_PARAM);
          const char *msg = fw_params_errmsg(p);
          if (!strstr(msg, name) || !fwt_names_value(msg, v))
            print_error("\"%s\" does not name %s = %.17g\n", msg, name, v);
          assert_non_null(strstr(msg, name));
          assert_true(fwt_names_value(msg, v));
          assert_int_equal(fw_params_get(p, k->key, &got), FW_OK);
          assert_true(got == lo); /* as it was */
        }
        assert_int_equal(fw_params_set(p, k->key, lo), FW_OK); /* still works */
        assert_string_equal(fw_params_errmsg(p), "");
      }
      fw_params_destroy(p);
    }
}

/* The parameter API's other bad arguments: NULL handles and pointers,
 * unknown keys and unit systems, keys of the other system, reading a value
 * never set (the wrong order), with the status of fretwear.h. */
static void test_params_api_bad_arguments(void **state) {
  (void)state;
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0, 40, FW_SCHEME_BDF2);
  assert_non_null(p);
  double v = 0, lo, hi;
  const int unknown[] = {-1, 6, 15, 18, 31, 41, 63, 69, 1 << 30};
  quiet q = quiet_begin();
  for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
    fw_param k = (fw_param)unknown[i];
    char num[16];
    snprintf(num, sizeof num, "%d", unknown[i]);
    assert_int_equal(fw_params_set(p, k, 1.0), FW_ERR_UNKNOWN_KEY);
    assert_non_null(strstr(fw_params_errmsg(p), num));
    assert_int_equal(fw_params_get(p, k, &v), FW_ERR_UNKNOWN_KEY);
    assert_int_equal(fw_param_bounds(k, &lo, &hi), FW_ERR_UNKNOWN_KEY);
    assert_null(fw_param_name(k));
    CALLS += 4;
  }
  assert_int_equal(fw_params_set(p, FW_E, 1e9), FW_ERR_UNKNOWN_KEY);
  assert_non_null(strstr(fw_params_errmsg(p), "E belongs to the SI"));
  assert_int_equal(fw_params_set(NULL, FW_P_BAR, 1e-5), FW_ERR_NULL);
  assert_int_equal(fw_params_get(NULL, FW_P_BAR, &v), FW_ERR_NULL);
  assert_int_equal(fw_params_get(p, FW_P_BAR, NULL), FW_ERR_NULL);
  assert_int_equal(fw_param_bounds(FW_P_BAR, NULL, &hi), FW_ERR_NULL);
  assert_int_equal(fw_param_bounds(FW_P_BAR, &lo, NULL), FW_ERR_NULL);
  assert_int_equal(fw_params_create(FW_UNITS_SI, NULL), FW_ERR_NULL);
  fw_params *r = (fw_params *)&r;
  assert_int_equal(fw_params_create((fw_units)2, &r), FW_ERR_BAD_ARGUMENT);
  assert_null(r);
  assert_int_equal(fw_params_create((fw_units)-1, &r), FW_ERR_BAD_ARGUMENT);
  assert_non_null(fw_params_errmsg(NULL));
  fw_params_destroy(NULL);
  CALLS += 11;
  /* the wrong order: a value read before it is set */
  fw_params *e = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_DIMENSIONLESS, &e), FW_OK);
  assert_int_equal(fw_params_get(e, FW_P_BAR, &v), FW_ERR_MISSING_PARAM);
  CALLS++;
  assert_int_equal(quiet_end(q), 0);
  /* the set still works: a case builds from it */
  fw_case *c = NULL;
  assert_int_equal(fw_case_create(p, &c), FW_OK);
  fw_case_destroy(c);
  fw_params_destroy(p);
  fw_params_destroy(e);
}

/* fw_case_create in the wrong order (an empty or incomplete set) and with
 * NULLs: the status, *out = NULL, a message naming what is missing; the
 * completed set then builds a case. */
static void test_case_create_wrong_order(void **state) {
  (void)state;
  /* set key = v (none in the first row), then fw_case_create lacks name
   * (NULL: it succeeds) */
  const struct { int set; fw_param key; double v; const char *name; } steps[] = {
      {0, FW_GAMMA, 0, "gamma"},
      {1, FW_GAMMA, 0, "P_bar"},
      {1, FW_P_BAR, FWT_P_BAR, "Q_bar"},
      {1, FW_Q_BAR, FWT_Q_BAR_HI, "Kw_bar"},
      {1, FW_KW_BAR, FWT_KW_BAR, "d_bar"},
      {1, FW_D_BAR, FWT_D_BAR, NULL},
      {1, FW_GAMMA, 0.5, "kappa_bar"},
      {1, FW_KAPPA_BAR, FWT_KAPPA_BAR, "kt_bar"},
      {1, FW_KT_BAR, FWT_KT_BAR, NULL}};
  fw_params *p = NULL;
  assert_int_equal(fw_params_create(FW_UNITS_DIMENSIONLESS, &p), FW_OK);
  for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++) {
    if (steps[i].set)
      assert_int_equal(fw_params_set(p, steps[i].key, steps[i].v), FW_OK);
    fw_case *c = (fw_case *)&c;
    quiet q = quiet_begin();
    int st = fw_case_create(p, &c);
    assert_int_equal(quiet_end(q), 0);
    if (!steps[i].name) {
      assert_int_equal(st, FW_OK);
      fw_case_destroy(c);
      continue;
    }
    CALLS++;
    assert_int_equal(st, FW_ERR_MISSING_PARAM);
    assert_null(c);
    if (!strstr(fw_params_errmsg(p), steps[i].name))
      print_error("step %zu: \"%s\" lacks %s\n", i, fw_params_errmsg(p),
                  steps[i].name);
    assert_non_null(strstr(fw_params_errmsg(p), steps[i].name));
  }
  fw_case *c = (fw_case *)&c;
  assert_int_equal(fw_case_create(NULL, &c), FW_ERR_NULL);
  assert_null(c);
  assert_int_equal(fw_case_create(p, NULL), FW_ERR_NULL);
  CALLS += 2;
  assert_int_equal(fw_case_create(p, &c), FW_OK);
  assert_int_equal(fw_step_cycle(c), FW_OK);
  fw_case_destroy(c);
  fw_params_destroy(p);
}

/* ------------------------------------------------------------ case calls */

enum { PT_GOOD, PT_X_NULL, PT_OUT_NULL, PT_NAN, PT_INF, PT_MINF, PT_HUGE, PT_CSTAR };
static const char *XKIND[] = {"good",   "x NULL", "out NULL", "x NaN",
                              "x +inf", "x -inf", "x 1e308",  "x = c*"};

/* One bad call on a case: its status, and a phrase of the message (NULL:
 * only non-empty). */
typedef struct {
  int status;
  const char *says;
} outcome;

/* Points: 0.3 a, the bad one at index 1, 2 a (outside the contact: fine). */
static int field_call(fw_case *c, int has_mu, int asym, fw_field f, int kind,
                      double *out, outcome *want) {
  double a, cs;
  fw_get_half_width(c, &a);
  fw_get_stick_half_width(c, &cs);
  double x[3] = {0.3 * a, -0.5 * a, 2 * a};
  const double badx[] = {0, 0, 0, NAN, HUGE_VAL, -HUGE_VAL, 1e308, -cs};
  if (kind >= PT_NAN) x[1] = badx[kind];
  want->says = NULL;
  switch (kind) {
  case PT_X_NULL: case PT_OUT_NULL:
    want->status = FW_ERR_NULL;
    want->says = "NULL with n = 3";
    break;
  case PT_NAN: case PT_INF: case PT_MINF:
    want->status = FW_ERR_BAD_ARGUMENT;
    want->says = "x[1]";
    break;
  case PT_HUGE: /* x / a(0) overflows: the current fields refuse it, the
                * closed forms take their limit (0) */
    want->status = asym ? FW_OK : FW_ERR_DOMAIN;
    want->says = asym ? NULL : "x[1] = 1e+308";
    break;
  case PT_CSTAR: /* p_inf, q_inf, sigma_inf unbounded there */
    want->status = asym && f != FW_FIELD_WEAR && f != FW_FIELD_SLIP
                       ? FW_ERR_DOMAIN : FW_OK;
    want->says = want->status ? "x[1]" : NULL;
    break;
  default: want->status = FW_OK;
  }
  /* sigma needs mu, checked after the points' NULLs and finiteness */
  if (!has_mu && f == FW_FIELD_SIGMA_XX &&
      (kind == PT_GOOD || kind == PT_HUGE || kind == PT_CSTAR)) {
    want->status = FW_ERR_MISSING_PARAM;
    want->says = "mu";
  }
  const double *px = kind == PT_X_NULL ? NULL : x;
  double *po = kind == PT_OUT_NULL ? NULL : out;
  return asym ? fw_get_asymptotic_field(c, f, 3, px, po)
              : fw_get_field(c, f, 3, px, po);
}

/* The case after N = 200 cycles, with mu (so sigma_xx is available). */
static fw_case *good_case(int mu) {
  fw_params *p = fwt_paper_params(FWT_Q_BAR_HI, 0.5, 60, FW_SCHEME_BDF2);
  assert_non_null(p);
  if (mu) assert_int_equal(fw_params_set(p, FW_MU, 0.5), FW_OK);
  fw_case *c = fwt_case_of(p);
  assert_non_null(c);
  assert_int_equal(fwt_run_blocks(c, 200, 0.02, 0, NULL, NULL, NULL), FW_OK);
  return c;
}

/* A bad call must leave the state as it was and the case usable: a good
 * getter call then succeeds with finite values. */
static void still_works(fw_case *c, const snapshot *before) {
  static snapshot after;
  snap(c, &after);
  same_bits(before, &after);
  double x[2] = {0, 1e-3}, v[2] = {NAN, NAN};
  assert_int_equal(fw_get_pressure(c, 2, x, v), FW_OK);
  assert_true(isfinite(v[0]) && isfinite(v[1]) && v[0] > 0);
}

static void check_outcome(fw_case *c, int st, const outcome *want,
                          const char *what) {
  if (st != want->status)
    print_error("%s: status %d (%s), want %d\n", what, st, fw_case_errmsg(c),
                want->status);
  assert_int_equal(st, want->status);
  if (st) {
    const char *msg = fw_case_errmsg(c);
    assert_true(strlen(msg) > 0);
    if (want->says && !strstr(msg, want->says))
      print_error("%s: \"%s\" lacks \"%s\"\n", what, msg, want->says);
    if (want->says) assert_non_null(strstr(msg, want->says));
  }
}

/* Every field of fw_get_field and fw_get_asymptotic_field (and the named
 * shortcuts, which are the same calls) with every kind of bad point
 * argument; sigma_xx and sigma_inf without mu; unknown fields. */
static void test_field_getters(void **state) {
  (void)state;
  static snapshot before;
  for (int mu = 0; mu < 2; mu++) {
    fw_case *c = good_case(mu);
    snap(c, &before);
    for (int asym = 0; asym < 2; asym++)
      for (int f = 0; f < 5; f++)
        for (int kind = 0; kind <= PT_CSTAR; kind++) {
          double out[3] = {NAN, NAN, NAN};
          outcome want;
          quiet q = quiet_begin();
          int st = field_call(c, mu, asym, (fw_field)f, kind, out, &want);
          assert_int_equal(quiet_end(q), 0);
          char what[96];
          snprintf(what, sizeof what, "%s field %d, %s, mu %d",
                   asym ? "asymptotic" : "current", f, XKIND[kind], mu);
          check_outcome(c, st, &want, what);
          CALLS += want.status != FW_OK;
          if (st == FW_OK)
            for (int i = 0; i < 3; i++) assert_true(isfinite(out[i]));
          still_works(c, &before);
        }
    const int badf[] = {-1, 5, 99};
    for (size_t i = 0; i < 3; i++) {
      double x[1] = {0}, v[1];
      char num[32];
      snprintf(num, sizeof num, "unknown field %d", badf[i]);
      outcome want = {FW_ERR_BAD_ARGUMENT, num};
      quiet q = quiet_begin();
      int st = fw_get_field(c, (fw_field)badf[i], 1, x, v);
      int sa = fw_get_asymptotic_field(c, (fw_field)badf[i], 1, x, v);
      assert_int_equal(quiet_end(q), 0);
      check_outcome(c, st, &want, "unknown field");
      check_outcome(c, sa, &want, "unknown asymptotic field");
      CALLS += 2;
      still_works(c, &before);
    }
    fw_case_destroy(c);
  }
}

/* Scalars, nodes and stepping with bad arguments; NULL handles everywhere. */
static void test_scalar_nodes_step(void **state) {
  (void)state;
  static snapshot before;
  fw_case *c = good_case(1);
  snap(c, &before);
  double v = NAN;
  size_t n = 0;
  const int badk[] = {-1, 20, 99, 1 << 30};
  quiet q = quiet_begin();
  for (size_t i = 0; i < sizeof badk / sizeof badk[0]; i++) {
    char num[40];
    snprintf(num, sizeof num, "unknown scalar key %d", badk[i]);
    outcome want = {FW_ERR_BAD_ARGUMENT, num};
    check_outcome(c, fw_get_scalar(c, (fw_scalar)badk[i], &v), &want, num);
    CALLS++;
  }
  for (int k = 0; k < NSCALAR; k++) {
    outcome want = {FW_ERR_NULL, "NULL"};
    check_outcome(c, fw_get_scalar(c, (fw_scalar)k, NULL), &want, "NULL value");
    CALLS++;
  }
  outcome wnull = {FW_ERR_NULL, "count pointer is NULL"};
  check_outcome(c, fw_get_nodes(c, 4, before.nodes, NULL), &wnull, "nodes");
  CALLS++;
  /* blocks that are no blocks */
  const double badN[] = {0.0, -0.0, -1.0, -DBL_MIN, NAN, HUGE_VAL, -HUGE_VAL};
  for (size_t i = 0; i < sizeof badN / sizeof badN[0]; i++) {
    outcome want = {FW_ERR_BAD_ARGUMENT, "block dN = "};
    check_outcome(c, fw_step_block(c, badN[i]), &want, "bad dN");
    assert_true(fwt_names_value(fw_case_errmsg(c), badN[i]));
    CALLS++;
  }
  assert_int_equal(quiet_end(q), 0);
  still_works(c, &before);
  /* a cap shorter than the nodes: only cap are written */
  size_t total = 0;
  assert_int_equal(fw_get_nodes(c, 0, NULL, &total), FW_OK);
  double x[8] = {-7, -7, -7, -7, -7, -7, -7, -7};
  assert_int_equal(fw_get_nodes(c, 3, x, &n), FW_OK);
  assert_int_equal(n, total);
  assert_true(x[0] == 0 && x[1] > 0 && x[2] > x[1]);
  for (int i = 3; i < 8; i++) assert_true(x[i] == -7);
  /* NULL handles: every call */
  q = quiet_begin();
  double xs[1] = {0}, o[1];
  int st[] = {fw_step_cycle(NULL), fw_step_block(NULL, 1),
              fw_get_field(NULL, FW_FIELD_PRESSURE, 1, xs, o),
              fw_get_asymptotic_field(NULL, FW_FIELD_PRESSURE, 1, xs, o),
              fw_get_pressure(NULL, 1, xs, o), fw_get_shear(NULL, 1, xs, o),
              fw_get_slip(NULL, 1, xs, o), fw_get_wear(NULL, 1, xs, o),
              fw_get_sigma_xx(NULL, 1, xs, o),
              fw_get_scalar(NULL, FW_SCALAR_A, &v), fw_get_cycles(NULL, &v),
              fw_get_half_width(NULL, &v), fw_get_stick_half_width(NULL, &v),
              fw_get_wear_volume(NULL, &v), fw_get_removed_volume(NULL, &v),
              fw_get_nodes(NULL, 1, xs, &n)};
  assert_int_equal(quiet_end(q), 0);
  for (size_t i = 0; i < sizeof st / sizeof st[0]; i++)
    assert_int_equal(st[i], FW_ERR_NULL);
  CALLS += (int)(sizeof st / sizeof st[0]);
  assert_non_null(fw_case_errmsg(NULL));
  fw_case_destroy(NULL);
  /* and the case steps on */
  assert_int_equal(fw_step_block(c, 10), FW_OK);
  assert_string_equal(fw_case_errmsg(c), "");
  fw_case_destroy(c);
}

/* The capture would see output (so "nothing printed" means something), and
 * the tables ran in full: 500 bad calls (a shorter count means rows were
 * skipped). */
static void test_capture_and_count(void **state) {
  (void)state;
  quiet q = quiet_begin();
  fputs("x", stdout);
  fputs("yz", stderr);
  assert_int_equal(quiet_end(q), 3);
  print_message("%d bad calls, each refused with its status and a message, "
                "nothing printed, the handle unchanged and usable\n", CALLS);
  assert_int_equal(CALLS, 500);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_key_every_bad_value),
      cmocka_unit_test(test_params_api_bad_arguments),
      cmocka_unit_test(test_case_create_wrong_order),
      cmocka_unit_test(test_field_getters),
      cmocka_unit_test(test_scalar_nodes_step),
      cmocka_unit_test(test_capture_and_count),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
