/* The whole public state of a case, for tests that a call changed nothing
 * (a refused step, a bad argument) or that two cases are in the same state:
 * every scalar of the state (not the work counters FW_SCALAR_ITERATIONS and
 * FW_SCALAR_FACTORIZATIONS, which count refused attempts too, nor
 * FW_SCALAR_N_STEADY, a domain error until it is known), the time-error
 * estimates, the nodes, and the five fields at every node and at NX points
 * of [-1.1 a_inf, 1.1 a_inf] (sigma_xx only if the case has mu: its status
 * is recorded), compared bit for bit. CMocka asserts; include after
 * fw_test_util.h. */
#ifndef FW_TEST_SNAPSHOT_H
#define FW_TEST_SNAPSHOT_H
#include <string.h>
#include "fretwear.h"

#define FWT_SNAP_CAP 8192
#define NX 301
#define NSCALAR 14 /* the keys 0 .. NSCALAR - 1, then the SNAP_MORE */
static const fw_scalar SNAP_MORE[2] = {FW_SCALAR_STEPS, FW_SCALAR_REJECTED};
static const fw_scalar SNAP_ERR[4] = {FW_SCALAR_A, FW_SCALAR_W,
                                      FW_SCALAR_W_REMOVED, FW_SCALAR_P_MAX};
static const fw_field FIELDS[5] = {FW_FIELD_PRESSURE, FW_FIELD_SHEAR,
                                   FW_FIELD_SLIP, FW_FIELD_WEAR,
                                   FW_FIELD_SIGMA_XX};
typedef struct {
  double scalar[NSCALAR + 2];
  double err[4];
  size_t nnodes;
  double nodes[FWT_SNAP_CAP];
  int status[5];
  double field[5][NX];
  double at_nodes[5][FWT_SNAP_CAP];
} snapshot;

static inline void snap(fw_case *c, snapshot *s) {
  memset(s, 0, sizeof *s);
  for (int k = 0; k < NSCALAR + 2; k++)
    assert_int_equal(fw_get_scalar(c, k < NSCALAR ? (fw_scalar)k
                                                  : SNAP_MORE[k - NSCALAR],
                                   &s->scalar[k]), FW_OK);
  for (int k = 0; k < 4; k++)
    assert_int_equal(fw_get_scalar_error(c, SNAP_ERR[k], FW_ERROR_TIME,
                                         &s->err[k]), FW_OK);
  assert_int_equal(fw_get_nodes(c, FWT_SNAP_CAP, s->nodes, &s->nnodes), FW_OK);
  assert_true(s->nnodes <= FWT_SNAP_CAP);
  double ainf = s->scalar[FW_SCALAR_A_INF], x[NX];
  for (int i = 0; i < NX; i++) x[i] = 1.1 * ainf * (2.0 * i / (NX - 1.0) - 1.0);
  for (int f = 0; f < 5; f++) {
    s->status[f] = fw_get_field(c, FIELDS[f], NX, x, s->field[f]);
    if (s->status[f] == FW_OK)
      assert_int_equal(fw_get_field(c, FIELDS[f], s->nnodes, s->nodes,
                                    s->at_nodes[f]), FW_OK);
    else
      memset(s->field[f], 0, sizeof s->field[f]); /* out is not to be used */
  }
}

static inline void same_bits(const snapshot *a, const snapshot *b) {
  for (int k = 0; k < NSCALAR + 2; k++) {
    if (memcmp(&a->scalar[k], &b->scalar[k], sizeof(double)))
      print_error("scalar %d: %.17g != %.17g\n", k, a->scalar[k], b->scalar[k]);
    assert_memory_equal(&a->scalar[k], &b->scalar[k], sizeof(double));
  }
  assert_memory_equal(a->err, b->err, sizeof a->err);
  assert_int_equal(a->nnodes, b->nnodes);
  assert_memory_equal(a->nodes, b->nodes, a->nnodes * sizeof(double));
  for (int f = 0; f < 5; f++) {
    assert_int_equal(a->status[f], b->status[f]);
    assert_memory_equal(a->field[f], b->field[f], sizeof a->field[f]);
    assert_memory_equal(a->at_nodes[f], b->at_nodes[f],
                        a->nnodes * sizeof(double));
  }
}
#endif
