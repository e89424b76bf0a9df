/* Cost of one fw_step_cycle against one LAPACK dgesv of the same size, timed
 * side by side in one run (the machine is noisy: the ratio is what counts).
 * Usage: bench_cycle [nodes] [cycles]. Run with OPENBLAS_NUM_THREADS=1. */
#include <stdio.h>
#include <stdlib.h>
#include "dgesv_clock.h"
#include "fretwear.h"

int main(int argc, char **argv) {
  int nodes = argc > 1 ? atoi(argv[1]) : 200;
  int cycles = argc > 2 ? atoi(argv[2]) : 200;
  fw_params *p;
  fw_case *c;
  fw_params_create(FW_UNITS_DIMENSIONLESS, &p);
  const struct { fw_param k; double v; } paper[] = {
      {FW_P_BAR, 0.631e-5}, {FW_Q_BAR, 0.31e-5}, {FW_KW_BAR, 0.0495},
      {FW_D_BAR, 0.002}, {FW_GAMMA, 0.5}, {FW_KAPPA_BAR, 1.1},
      {FW_KT_BAR, 0.57}, {FW_NODES, nodes}};
  for (size_t i = 0; i < sizeof paper / sizeof paper[0]; i++)
    fw_params_set(p, paper[i].k, paper[i].v);
  if (fw_case_create(p, &c)) {
    fprintf(stderr, "bench_cycle: %s\n", fw_params_errmsg(p));
    return 1;
  }
  size_t m;
  fw_get_nodes(c, 0, NULL, &m); /* unknowns: m - 1 pressures and a */
  int n = (int)m;
  double t_solve = 0, t_cycle = 0;
  int rounds = 10;
  for (int r = 0; r < rounds; r++) {
    t_solve += bench_dgesv_seconds(n, 20, 0); /* interleaved with the cycles */
    double t0 = bench_now();
    for (int k = 0; k < cycles / rounds; k++)
      if (fw_step_cycle(c)) {
        fprintf(stderr, "bench_cycle: %s\n", fw_case_errmsg(c));
        return 1;
      }
    t_cycle += (bench_now() - t0) / (cycles / rounds);
  }
  t_solve /= rounds;
  t_cycle /= rounds;
  double it;
  fw_get_scalar(c, FW_SCALAR_NEWTON_ITERS, &it);
  printf("nodes = %d (system size %d): dgesv %.3f ms, fw_step_cycle %.3f ms,"
         " ratio %.2f (Newton iterations in the last cycle: %.0f)\n",
         nodes, n, 1e3 * t_solve, 1e3 * t_cycle, t_cycle / t_solve, it);
  fw_case_destroy(c);
  fw_params_destroy(p);
  return 0;
}
