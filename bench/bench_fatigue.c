/* Cost of a fatigue map: SWT (with its critical plane) on a grid of 100 x 50
 * points below the contact over a cycle of 2 x 21 instants, next to the run
 * time of the case itself (created and advanced to N with fw_advance),
 * both timed in the same run. The paper's case, gamma = 0, mu = 0.5.
 * Usage: bench_fatigue [nodes] [N]. Run with OPENBLAS_NUM_THREADS=1. */
#include <stdio.h>
#include <stdlib.h>
#include "dgesv_clock.h"
#include "fretwear.h"

#define NX 100
#define NZ 50

int main(int argc, char **argv) {
  int nodes = argc > 1 ? atoi(argv[1]) : 200;
  double N = argc > 2 ? atof(argv[2]) : 1e5;
  fw_params *p;
  fw_case *c;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
  const struct { fw_param k; double v; } paper[] = {
      {FW_P_BAR, 0.631e-5}, {FW_Q_BAR, 0.31e-5}, {FW_KW_BAR, 0.0495},
      {FW_D_BAR, 0.002}, {FW_GAMMA, 0}, {FW_MU, 0.5}, {FW_NODES, nodes},
      {FW_SCHEME, FW_SCHEME_BDF2}};
  for (size_t i = 0; i < sizeof paper / sizeof paper[0]; i++)
    fw_params_set(p, paper[i].k, paper[i].v);
  double t0 = bench_now();
  if (fw_case_create(p, &c) || fw_advance(c, N)) {
    fprintf(stderr, "bench_fatigue: %s %s\n", fw_params_errmsg(p),
            c ? fw_case_errmsg(c) : "");
    return 1;
  }
  double t_case = bench_now() - t0, a;
  fw_get_half_width(c, &a);
  static double x[NX * NZ], z[NX * NZ], out[6 * NX * NZ];
  for (int i = 0; i < NX; i++)
    for (int j = 0; j < NZ; j++) {
      x[i * NZ + j] = -1.5 * a + 3.0 * a * i / (NX - 1);
      z[i * NZ + j] = 0.5 * a * j / (NZ - 1);
    }
  fw_fatigue_constants k = {FW_FATIGUE_SWT, 0.3, 0, 0, 0};
  t0 = bench_now();
  if (fw_fatigue_parameters(c, &k, 21, NX * NZ, x, z, out)) {
    fprintf(stderr, "bench_fatigue: %s\n", fw_case_errmsg(c));
    return 1;
  }
  double t_map = bench_now() - t0, best = -1e300;
  int ib = 0;
  for (int i = 0; i < NX * NZ; i++)
    if (out[6 * i] > best) {
      best = out[6 * i];
      ib = i;
    }
  printf("nodes %d, N = %g: case %.3f s; SWT map %d x %d over 2 x 21 "
         "instants %.3f s (%.1f x the case)\n",
         nodes, N, t_case, NX, NZ, t_map, t_map / t_case);
  printf("max SWT %.6g at x/a = %.4f, z/a = %.4f, plane %.2f deg\n", best,
         x[ib] / a, z[ib] / a, out[6 * ib + 1]);
  fw_case_destroy(c);
  fw_params_destroy(p);
  return 0;
}
