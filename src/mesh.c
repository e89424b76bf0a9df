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
 * d, c* and a(0) are nodes (a(0) = 1 in the scaled units).
 * The n elements are shared in proportion to length times weight. Each
 * segment that exists then gets a minimum count, taken from the segment with
 * the most elements above its own minimum: the slip zone and the travel
 * segment max(FW_MESH_MIN_WEAR, n / FW_MESH_WEAR_SHARE) each, the others 2.
 * The wear and the moving edge live in those two; a thin slip zone (Q* ->
 * 0), whose proportional share would be a fraction of an element, thus
 * still converges as n grows. The paper's cases get more than the minimum
 * from their lengths (a fifth of n or more) and are not affected. When the slip zone is Q* = 0's empty one, only
 * [0, d], [d, a(0)] and the travel segment are built. A mesh that cannot
 * resolve the slip zone or the rounded edge (see resolves) is refused with
 * the nodes that would. */
#include <math.h>
#include <stdlib.h>
#include "fw_disc.h"

enum { UNIFORM, TO_END, TO_BOTH };
typedef struct { double x0, x1, weight; int kind, min; } segment;
#define NSEG 4

static double spacing(int kind, double xi) {
  switch (kind) {
  case TO_END: return sin(0.5 * M_PI * xi);
  case TO_BOTH: return 0.5 * (1.0 - cos(M_PI * xi));
  default: return xi;
  }
}

/* Element counts of the segments for n elements (see the top); returns the
 * sum of the minimums, which must not exceed n. */
static int counts(const segment *seg, int n, int *cnt) {
  double tot = 0;
  int used = 0, need = 0;
  for (int s = 0; s < NSEG; s++) tot += (seg[s].x1 - seg[s].x0) * seg[s].weight;
  for (int s = 0; s < NSEG; s++) {
    double len = seg[s].x1 - seg[s].x0;
    cnt[s] = len > 0 ? (int)floor(n * len * seg[s].weight / tot) : 0;
    used += cnt[s];
    need += len > 0 ? seg[s].min : 0;
  }
  cnt[2 - (seg[2].x1 == seg[2].x0)] += n - used; /* the rounding's leftover */
  if (need > n) return need;
  for (int s = 0; s < NSEG; s++) {
    int want = seg[s].x1 > seg[s].x0 ? seg[s].min : 0;
    while (cnt[s] < want) {
      int donor = -1; /* the most elements above its own minimum */
      for (int k = 0; k < NSEG; k++)
        if (k != s && cnt[k] > seg[k].min &&
            (donor < 0 || cnt[k] - seg[k].min > cnt[donor] - seg[donor].min))
          donor = k;
      cnt[donor]--; /* exists: need <= n */
      cnt[s]++;
    }
  }
  return need;
}

/* The segments for n elements. */
static void segments(int n, double d, double c, double xmax, segment *seg) {
  int wmin = n / FW_MESH_WEAR_SHARE > FW_MESH_MIN_WEAR ? n / FW_MESH_WEAR_SHARE
                                                        : FW_MESH_MIN_WEAR;
  const segment s[NSEG] = {{0, d, 0.5, UNIFORM, 2},
                           {d, c, 1.0, TO_END, 2},
                           {c, 1.0, 1.5, TO_BOTH, wmin},
                           {1.0, xmax, 3.0, UNIFORM, wmin}};
  for (int k = 0; k < NSEG; k++) seg[k] = s[k];
}

/* The mesh resolves the case when the minimums fit in n and the elements on
 * the stick side of the two narrow features are no wider than a share of
 * them: the last one of [d, c*] at most (a(0) - c*) / FW_MESH_RESOLVE_SLIP
 * (the slip zone: the pressure and the slip vary on its width; measured at
 * Q* / (mu P) = 1e-3, the share 0.4 gives W(1000) 27 % off the n = 1600 run,
 * 0.1 gives 8 %, 0.025 2 %; the paper's case at the smallest n = 16 has
 * 0.58 and is 20 % off: the bound 2/3 asks a thin slip zone for the
 * resolution the paper's case has there), the last one of [0, d] at most
 * (a(0) - d) /
 * FW_MESH_RESOLVE_EDGE (the rounded edge, where the pressure of a nearly
 * flat punch varies). */
static int resolves(int n, double d, double c, double xmax) {
  segment seg[NSEG];
  int cnt[NSEG];
  segments(n, d, c, xmax, seg);
  if (counts(seg, n, cnt) > n) return 0;
  double h_d = cnt[0] > 0 ? d / cnt[0] : 0;
  double h_c = (c - d) * (1.0 - spacing(TO_END, 1.0 - 1.0 / cnt[1]));
  return h_d <= (1.0 - d) / FW_MESH_RESOLVE_EDGE &&
         (c == 1.0 || h_c <= (1.0 - c) / FW_MESH_RESOLVE_SLIP);
}

/* The counts scaled by 2^refine (see fw_mesh_build); returns their sum. */
static int scaled(int *cnt, int refine) {
  int sum = 0;
  for (int s = 0; s < NSEG; s++) {
    if (refine >= 0)
      cnt[s] <<= refine;
    else
      cnt[s] = (cnt[s] + (1 << -refine) - 1) >> -refine;
    sum += cnt[s];
  }
  return sum;
}

int fw_mesh_build(fw_mesh *mesh, int n, int refine, double d, double c,
                  double xmax, char *msg) {
  if (!resolves(n, d, c, xmax)) {
    int need = n + 1;
    while (need <= FW_NODES_MAX && !resolves(need, d, c, xmax)) need++;
    if (need > FW_NODES_MAX)
      return fw_error(msg, FW_ERR_MESH,
                      "no mesh up to nodes = %d resolves this case: the slip "
                      "zone is %.3g of a(0) wide (a larger Q* widens it), the "
                      "rounded edge a(0) - d %.3g of a(0) (a larger P or a "
                      "smaller d widens it)",
                      FW_NODES_MAX, 1.0 - c, 1.0 - d);
    return fw_error(msg, FW_ERR_MESH,
                    "nodes = %d is too few for this case: the slip zone is "
                    "%.3g of a(0) wide, the rounded edge a(0) - d %.3g of "
                    "a(0): raise nodes to %d or more",
                    n, 1.0 - c, 1.0 - d, need);
  }
  segment seg[NSEG];
  int cnt[NSEG];
  segments(n, d, c, xmax, seg);
  counts(seg, n, cnt);
  if (refine > 0 && (long)n << refine > FW_NODES_MAX)
    return fw_error(msg, FW_ERR_MESH,
                    "nodes = %d refined %d times is %ld elements, more than "
                    "%d", n, refine, (long)n << refine, FW_NODES_MAX);
  mesh->M = scaled(cnt, refine);
  mesh->h_travel = (xmax - 1.0) / cnt[3];
  mesh->X = malloc((size_t)(mesh->M + 1) * sizeof *mesh->X);
  if (!mesh->X) return fw_error(msg, FW_ERR_NOMEM, "out of memory (mesh)");
  int k = 0;
  mesh->X[k++] = 0.0;
  for (int s = 0; s < NSEG; s++) {
    for (int i = 1; i <= cnt[s]; i++)
      mesh->X[k++] =
          seg[s].x0 + (seg[s].x1 - seg[s].x0) * spacing(seg[s].kind,
                                                        (double)i / cnt[s]);
    if (cnt[s] > 0) mesh->X[k - 1] = seg[s].x1; /* exact segment ends */
    if (s == 0) mesh->id = k - 1;
    if (s == 1) mesh->ic = k - 1;
    if (s == 2) mesh->h_a0 = mesh->X[k - 1] - mesh->X[k - 2];
  }
  mesh->h_min = HUGE_VAL;
  for (int i = 0; i < mesh->M; i++)
    mesh->h_min = fmin(mesh->h_min, mesh->X[i + 1] - mesh->X[i]);
  return FW_OK;
}

void fw_mesh_free(fw_mesh *mesh) {
  free(mesh->X);
  mesh->X = NULL;
}

/* The fixed element [X_k, X_k+1] holding x (binary search). */
static int interval(const fw_mesh *mesh, double x) {
  int lo = 0, hi = mesh->M;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (mesh->X[mid] <= x) lo = mid; else hi = mid;
  }
  return lo;
}

static double lin(double x0, double v0, double x1, double v1, double x) {
  return v0 + (v1 - v0) * (x - x0) / (x1 - x0);
}

double fw_mesh_interp(const fw_mesh *mesh, const double *v, double xb,
                      double vb, double x) {
  int k = interval(mesh, x);
  const double *X = mesh->X;
  if (xb > X[k] && xb < X[k + 1])
    return x <= xb ? lin(X[k], v[k], xb, vb, x)
                   : lin(xb, vb, X[k + 1], v[k + 1], x);
  return lin(X[k], v[k], X[k + 1], v[k + 1], x);
}
