/* The fixed mesh on [0, xmax], xmax just beyond a_inf (known before the run
 * from the asymptotic analysis), so the wear history lives on fixed nodes
 * and never has to be transferred as a(N) grows. Segments, each with its
 * own spacing:
 *   [0, d]        uniform (the flat part)
 *   [d, c*]       clustered towards c* (sine spacing)
 *   [c*, a(0)]    clustered towards both ends (1 - cos spacing): c* carries a
 *                 square-root behaviour at N = 0 and a 1/sqrt singularity as
 *                 N -> infinity, a(0) the initial square-root edge
 *   [a(0), xmax]  uniform and fine: the edge a(N) travels through it
 * d, c* and a(0) are nodes (a(0) = 1 in the scaled units). */
#include <math.h>
#include <stdlib.h>
#include "fw_internal.h"

enum { UNIFORM, TO_END, TO_BOTH };
typedef struct { double x0, x1, weight; int kind; } segment;

static double spacing(int kind, double xi) {
  switch (kind) {
  case TO_END: return sin(0.5 * M_PI * xi);
  case TO_BOTH: return 0.5 * (1.0 - cos(M_PI * xi));
  default: return xi;
  }
}

int fw_mesh_build(fw_mesh *mesh, int n, double d, double c, double xmax,
                  char *msg) {
  const segment seg[4] = {{0, d, 0.5, UNIFORM},
                          {d, c, 1.0, TO_END},
                          {c, 1.0, 1.5, TO_BOTH},
                          {1.0, xmax, 3.0, UNIFORM}};
  int cnt[4], used = 0;
  double tot = 0;
  for (int s = 0; s < 4; s++) tot += (seg[s].x1 - seg[s].x0) * seg[s].weight;
  for (int s = 0; s < 4; s++) {
    double len = seg[s].x1 - seg[s].x0;
    cnt[s] = len > 0 ? (int)floor(n * len * seg[s].weight / tot) : 0;
    if (len > 0 && cnt[s] < 2) cnt[s] = 2;
    used += cnt[s];
  }
  cnt[2] += n - used;
  if (cnt[2] < 4 || cnt[3] < 4)
    return fw_error(msg, FW_ERR_MESH,
                    "nodes = %d is too few for this case: the slip zone "
                    "(%.3g of a(0) wide) gets %d elements and the edge's "
                    "travel (%.3g of a(0)) %d; 4 each are needed",
                    n, 1.0 - c, cnt[2] > 0 ? cnt[2] : 0, xmax - 1.0, cnt[3]);
  mesh->M = cnt[0] + cnt[1] + cnt[2] + cnt[3];
  mesh->h_travel = (xmax - 1.0) / cnt[3];
  mesh->X = malloc((size_t)(mesh->M + 1) * sizeof *mesh->X);
  if (!mesh->X) return fw_error(msg, FW_ERR_NOMEM, "out of memory (mesh)");
  int k = 0;
  mesh->X[k++] = 0.0;
  for (int s = 0; s < 4; s++) {
    for (int i = 1; i <= cnt[s]; i++)
      mesh->X[k++] =
          seg[s].x0 + (seg[s].x1 - seg[s].x0) * spacing(seg[s].kind,
                                                        (double)i / cnt[s]);
    if (cnt[s] > 0) mesh->X[k - 1] = seg[s].x1; /* exact segment ends */
    if (s == 0) mesh->id = k - 1;
    if (s == 1) mesh->ic = k - 1;
  }
  return FW_OK;
}

void fw_mesh_free(fw_mesh *mesh) {
  free(mesh->X);
  mesh->X = NULL;
}
