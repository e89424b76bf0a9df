/* n from a tolerance on the mesh error (fw_case_create_for_mesh_tol): the
 * case is run to N on a growing sequence of meshes, each with its
 * companion on 2n elements (estimate.c), until the mesh-error estimates of
 * a(N) and W(N) meet the tolerance. The results converge at second order
 * in n (README, "Accuracy and performance"), so the next n is the last
 * times sqrt(estimate / tolerance), with a margin, and at least
 * MESH_TOL_GROWTH times it; a mesh refused as too coarse for the case is
 * doubled. */
#include <math.h>
#include "fw_case.h"

#define MESH_TOL_N0 50        /* the first mesh */
#define MESH_TOL_GROWTH 1.5   /* the least growth of n from one try to the next */
#define MESH_TOL_MARGIN 1.2   /* on the second-order prediction of n */
#define MESH_TOL_N_MAX (FW_NODES_MAX / 2) /* the companion needs 2n */

/* The larger of the mesh-error estimates of a(N) and W(N), each relative
 * to its value (W's once there is wear). */
static int relative_mesh_error(fw_case *c, double *e) {
  double a, W, sa, sW;
  int st = fw_estimate_mesh_error(c);
  if (!st) st = fw_get_scalar(c, FW_SCALAR_A, &a);
  if (!st) st = fw_get_scalar(c, FW_SCALAR_W, &W);
  if (!st) st = fw_get_scalar_error(c, FW_SCALAR_A, FW_ERROR_MESH, &sa);
  if (!st) st = fw_get_scalar_error(c, FW_SCALAR_W, FW_ERROR_MESH, &sW);
  if (st) return st;
  *e = fmax(sa / a, W > 0 ? sW / W : 0);
  return FW_OK;
}

/* The next n, at most MESH_TOL_N_MAX. */
static int capped(double n) {
  return n < MESH_TOL_N_MAX ? (int)ceil(n) : MESH_TOL_N_MAX;
}

int fw_case_create_for_mesh_tol(fw_params *prm, double N, double mesh_tol,
                                fw_case **out) {
  if (!out) return FW_ERR_NULL;
  *out = NULL;
  if (!prm) return FW_ERR_NULL;
  char *msg = fw_params_msgbuf(prm);
  if (!(N >= 0) || !isfinite(N))
    return fw_error(msg, FW_ERR_BAD_ARGUMENT,
                    "N = %.17g: the mesh is chosen at a finite N >= 0", N);
  if (!(mesh_tol > 0 && mesh_tol < 1))
    return fw_error(msg, FW_ERR_BAD_ARGUMENT,
                    "mesh_tol = %.17g must be > 0 and < 1 (a relative "
                    "error of a(N) and W(N))", mesh_tol);
  fw_model m;
  int st = fw_params_to_model(prm, &m, msg);
  if (st) return st;
  double best = HUGE_VAL;
  int best_n = 0;
  for (int n = MESH_TOL_N0;;) {
    fw_case *c = NULL;
    m.nodes = n;
    st = fw_case_from_model(&m, fw_params_profile(prm), &c, msg);
    double e = 0;
    if (st == FW_ERR_MESH && n < MESH_TOL_N_MAX) { /* too coarse to start */
      n = capped(2.0 * n);
      continue;
    }
    if (!st) st = fw_advance(c, N);
    if (!st) st = relative_mesh_error(c, &e);
    if (st) {
      if (c) fw_error(msg, st, "nodes = %d: %s", n, c->msg);
      fw_case_destroy(c);
      return st;
    }
    if (e <= mesh_tol) {
      msg[0] = '\0';
      *out = c;
      return FW_OK;
    }
    fw_case_destroy(c);
    if (e < best) {
      best = e;
      best_n = n;
    }
    if (n >= MESH_TOL_N_MAX)
      return fw_error(msg, FW_ERR_MESH,
                      "no mesh up to nodes = %d meets mesh_tol = %.3g at N = "
                      "%.6g: the least mesh-error estimate of a(N) and W(N) "
                      "was %.3g (relative), at nodes = %d; a larger mesh_tol "
                      "would do",
                      MESH_TOL_N_MAX, mesh_tol, N, best, best_n);
    n = capped(n * fmax(MESH_TOL_GROWTH,
                        MESH_TOL_MARGIN * sqrt(e / mesh_tol)));
  }
}
