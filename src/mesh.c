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
 * segment max(FW_MESH_MIN_WEAR, n / FW_MESH_WEAR_SHARE) each, [d, c*]
 * max(2, n / FW_MESH_STICK_SHARE), [0, d] 2. The wear and the moving edge
 * live in the first two; a thin slip zone (Q* -> 0), whose proportional
 * share would be a fraction of an element, thus still converges as n grows,
 * and so does a thin stick zone (Q* -> mu P) or a thin rounded edge (d ->
 * a(0)). The paper's cases get more than the minimum from their lengths (a
 * twelfth of n or more) and are not affected.
 * The stick side then follows the features next to it (grade_ends): the
 * elements within half the slip zone's width of c* at most
 * FW_MESH_SIZE_RATIO times the slip zone's element at the same distance
 * from c*, and the last one at most the share of the slip zone that
 * resolves asks (a thin slip zone's plain spacing can end in an element
 * wider than half the slip zone, which the first rule does not see); the
 * elements of [0, d] within a(0) - d of d at most
 * FW_MESH_SIZE_RATIO times the largest element of [d, a(0)], the last one
 * at most FW_MESH_SIZE_RATIO times the first of [d, c*] and the share of
 * the rounded edge that resolves asks. Where a segment's own spacing misses
 * these, its end next to the feature is graded further (end_map) over the
 * least share of it that meets them. That happens where c* nears d (Q* ->
 * mu P), the slip zone is thin (Q* -> 0) or the rounded edge is (d ->
 * a(0)). The paper's cases and the Hertz cylinder meet them with their
 * plain spacings (their ratios are below 2 at every n) and keep them.
 * A thin stick zone (Q* -> mu P) asks the slip zone for the same from the
 * other side: its first element at most (c* - d) / RESOLVE_STICK (but not
 * below START_H_MIN). Where the 1 - cos spacing misses that, the slip
 * zone's start at c* is graded (start_map) with the least grading that
 * meets it, down to the rate START_RATE_MIN (a first element about 0.017
 * of the plain one), and the slip zone gets, from the travel
 * segment (down to that one's minimum), the elements that keep its far
 * end at a(0) as it was. This happens for a stick zone narrower than about
 * 20 first slip elements (Q* / (mu P) = 0.999999 and 0.99 on coarse
 * meshes); the paper's cases, also with d = 0, keep the plain spacing.
 * When the slip zone is Q* = 0's empty one, only [0, d], [d, a(0)] and the
 * travel segment are built, ungraded. A mesh that cannot resolve the slip
 * zone or the rounded edge (see resolves) is refused with the nodes that
 * would. */
#include <math.h>
#include <stdlib.h>
#include "fw_disc.h"

enum { UNIFORM, TO_END, TO_BOTH };
/* kind, the minimum count, and the end gradings (see end_map): the power k
 * and the fraction e of the segment's xi next to x1 it acts on (0: none);
 * the start grading (see start_map): the rate ks at x0 (1: none) and the
 * fraction es of xi it acts on */
typedef struct {
  double x0, x1, weight;
  int kind, min;
  double k, e, ks, es;
} segment;
#define NSEG 4
/* An end grading acts on at most END_SHARE_MAX of a segment's xi. */
#define END_SHARE_MAX 0.5
/* The slip zone's first element at most the stick zone's width c* - d over
 * RESOLVE_STICK, graded over the share START_SHARE of its xi, with a rate
 * at c* of at least START_RATE_MIN, and not below START_H_MIN (of a(0)).
 * Measured at n = 200 against the closed forms, with Q* / (mu P) =
 * 0.999999: a(steady) and (1-gamma)W(steady) of the Hertz cylinder are
 * 6.4e-4 and 2.3e-3 off (3.2e-2 and 0.10 with the plain spacing), with d =
 * 0.002 4.5e-5 and 4.1e-4 (1.0e-4 and 8.8e-4). Such first elements, 3e-6
 * of a(0) and below on the meshes refined from them, left Newton
 * unconverged in the running-in while the kernel's divided differences of
 * short elements lost digits (kernel.c); with RESOLVE_STICK 5 and a least
 * rate of 0.5 the Hertz cylinder's errors were 9.5e-3 and 3.2e-2. */
#define RESOLVE_STICK 20.0
#define START_SHARE END_SHARE_MAX
#define START_RATE_MIN 0.1
#define START_H_MIN 4e-5

/* The end grading psi(xi) on [0, 1]: psi' is constant up to 1 - e and
 * falls like ((1 - xi) / e)^k beyond (continuous), so the last elements
 * shrink towards the end; e = 0 is the identity. */
static double end_map(double k, double e, double xi) {
  if (e <= 0) return xi;
  double tot = 1.0 - e * k / (k + 1);
  double v = xi < 1.0 - e
                 ? xi
                 : tot - e / (k + 1) * pow((1.0 - xi) / e, k + 1);
  return v / tot;
}

/* The start grading on [0, 1]: psi' rises linearly from sigma at 0 to 1 at
 * e and stays 1 beyond (continuous), so the first elements shrink by
 * about sigma^2 in a quadratic spacing, as its own clustering does under
 * refinement; sigma = 1 is the identity. */
static double start_map(double sigma, double e, double xi) {
  if (sigma >= 1) return xi;
  double tot = 1.0 - 0.5 * (1.0 - sigma) * e;
  double v = xi < e ? sigma * xi + 0.5 * (1.0 - sigma) * xi * xi / e
                    : xi - 0.5 * (1.0 - sigma) * e;
  return v / tot;
}

static double spacing(const segment *s, double xi) {
  double u = start_map(s->ks, s->es, end_map(s->k, s->e, xi));
  switch (s->kind) {
  case TO_END: return sin(0.5 * M_PI * u);
  case TO_BOTH: return 0.5 * (1.0 - cos(M_PI * u));
  default: return u;
  }
}

/* Element i of a segment of cnt elements. */
static double element(const segment *s, int cnt, int i) {
  return (s->x1 - s->x0) * (spacing(s, (i + 1.0) / cnt) -
                            spacing(s, (double)i / cnt));
}

static double largest_element(const segment *s, int cnt) {
  double h = 0;
  for (int i = 0; i < cnt; i++) h = fmax(h, element(s, cnt, i));
  return h;
}

/* What a stick-side segment's elements must match (see grade_ends): the
 * slip zone [c, c + w] in the 1 - cos spacing of cnt_slip elements (which
 * its far end has); the last element at most h_end, and those that end
 * within reach of x1 at most h_near. */
typedef struct {
  double c, w, cnt_slip;
  double h_end, reach, h_near;
} match;

/* Whether every element of segment s (cnt elements) whose midpoint lies
 * within half the slip zone's width of c* is at most FW_MESH_SIZE_RATIO
 * times the slip zone's element at the same distance r from c* (pi sqrt(r
 * (w - r)) / cnt_slip, its 1 - cos spacing), and the ones near x1 as m
 * asks. */
static int matches(const segment *s, int cnt, const void *crit) {
  const match *m = crit;
  if (element(s, cnt, cnt - 1) > m->h_end) return 0;
  double L = s->x1 - s->x0, xb = s->x1;
  for (int i = cnt - 1; i >= 0; i--) {
    double xa = s->x0 + L * spacing(s, (double)i / cnt), h = xb - xa;
    double r = m->c - 0.5 * (xa + xb);
    int near_slip = r < 0.5 * m->w, near_end = s->x1 - xb < m->reach;
    if (!near_slip && !near_end) break;
    if (near_slip &&
        h > FW_MESH_SIZE_RATIO * M_PI * sqrt(r * (m->w - r)) / m->cnt_slip)
      return 0;
    if (near_end && h > m->h_near) return 0;
    xb = xa;
  }
  return 1;
}

/* Whether the slip zone s (cnt elements) starts with an element of at most
 * the stick zone's width (*crit) over RESOLVE_STICK, or START_H_MIN. */
static int resolves_stick(const segment *s, int cnt, const void *crit) {
  const double *stick = crit;
  return element(s, cnt, 0) <= fmax(*stick / RESOLVE_STICK, START_H_MIN);
}

/* The grading *v (a field of the segment *s, cnt elements) nearest none
 * with which ok holds for crit: none where it holds there, most where it
 * fails even there, else by bisection the value on ok's side. Serves the
 * slip zone's start rate (none 1, resolves_stick) and the stick side's end
 * shares (none 0, matches). */
typedef int (*grading_ok)(const segment *s, int cnt, const void *crit);
static double least_grading(segment *s, double *v, double none, double most,
                            int cnt, grading_ok ok, const void *crit) {
  *v = none;
  if (ok(s, cnt, crit)) return none;
  *v = most;
  if (!ok(s, cnt, crit)) return most;
  double good = most, bad = none;
  for (int it = 0; it < 50; it++) {
    *v = 0.5 * (good + bad);
    if (ok(s, cnt, crit)) good = *v; else bad = *v;
  }
  return good;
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

/* The segments for n elements. The end gradings' powers: 2 on [0, d]'s
 * uniform spacing, 0.5 on [d, c*]'s sine and on the start of [c*, a(0)]'s
 * 1 - cos, which cluster by themselves; in all three the distance to the
 * graded end then goes like (1 - xi)^3 (element sizes like the
 * distance^(2/3)). */
static void segments(int n, double d, double c, double xmax, segment *seg) {
  int wmin = n / FW_MESH_WEAR_SHARE > FW_MESH_MIN_WEAR ? n / FW_MESH_WEAR_SHARE
                                                        : FW_MESH_MIN_WEAR;
  int smin = n / FW_MESH_STICK_SHARE > 2 ? n / FW_MESH_STICK_SHARE : 2;
  const segment s[NSEG] = {
      {0, d, 0.5, UNIFORM, 2, 2, 0, 1, 0},
      {d, c, 1.0, TO_END, smin, 0.5, 0, 1, 0},
      {c, 1.0, 1.5, TO_BOTH, wmin, 0, 0, 1, START_SHARE},
      {1.0, xmax, 3.0, UNIFORM, wmin, 0, 0, 1, 0}};
  for (int k = 0; k < NSEG; k++) seg[k] = s[k];
}

/* The end gradings of the slip zone's start and of the stick side for the
 * counts cnt, and the slip zone's extra elements (see the top). */
static void grade_ends(segment *seg, int *cnt, double d, double c) {
  if (cnt[2] <= 0) return;
  const double stick = c - d; /* cnt[1] >= 2: c* > d */
  segment t = seg[2];
  seg[2].ks = least_grading(&t, &t.ks, 1, START_RATE_MIN, cnt[2],
                            resolves_stick, &stick);
  /* start_map runs through the rest of the slip zone at 1 / tot: with
   * cnt_far / tot elements it keeps the spacing of cnt_far there */
  double tot = 1.0 - 0.5 * (1.0 - seg[2].ks) * seg[2].es;
  int cnt_far = cnt[2], extra = (int)ceil(cnt_far / tot) - cnt_far;
  if (extra > cnt[3] - seg[3].min) extra = cnt[3] - seg[3].min;
  cnt[2] += extra;
  cnt[3] -= extra;
  /* the last element as resolves asks: where the plain spacing misses
   * it, the end is graded until it meets it, if half of [d, c*] can
   * (Q* / (mu P) = 1e-3 is meshed from n = 38 on instead of 91, 1e-4 from
   * 67 instead of 292); where the plain spacing meets it, the bisection
   * sees the same answers as with matches alone and the grading is the
   * same bit for bit */
  match m = {c, 1.0 - c, cnt[2] * tot, (1.0 - c) / FW_MESH_RESOLVE_SLIP, 0,
             HUGE_VAL};
  t = seg[1];
  seg[1].e = least_grading(&t, &t.e, 0, END_SHARE_MAX, cnt[1], matches, &m);
  if (cnt[0] <= 0) return;
  m.h_end = fmin(FW_MESH_SIZE_RATIO * element(&seg[1], cnt[1], 0),
                 (1.0 - d) / FW_MESH_RESOLVE_EDGE);
  m.reach = 1.0 - d;
  m.h_near = FW_MESH_SIZE_RATIO * fmax(largest_element(&seg[1], cnt[1]),
                                       largest_element(&seg[2], cnt[2]));
  t = seg[0];
  seg[0].e = least_grading(&t, &t.e, 0, END_SHARE_MAX, cnt[0], matches, &m);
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
  grade_ends(seg, cnt, d, c);
  double h_d = cnt[0] > 0 ? element(&seg[0], cnt[0], cnt[0] - 1) : 0;
  double h_c = cnt[1] > 0 ? element(&seg[1], cnt[1], cnt[1] - 1) : 0;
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
  grade_ends(seg, cnt, d, c); /* before the scaling: one map, nested */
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
          seg[s].x0 + (seg[s].x1 - seg[s].x0) * spacing(&seg[s],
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
