/* The steady-state monitor, an observer the driver calls after every
 * commit: the running-in has ended at N_s when a(N) and W(N) changed by
 * less than rtol of themselves (W: plus atol over the slip zone) from N_s
 * to N = 10 N_s or later. A log of (N, a, W) about ten per decade
 * (FW_STEADY_LOG entries, older ones pruned) finds the state at N / 10. */
#include <math.h>
#include "fw_integ.h"

#define LOG_RATIO 1.2589254117941673 /* 10^0.1 */

void fw_steady_observe(fw_steady *sm, double N, double a, double W,
                       double rtol, double Wtol) {
  double (*lg)[3] = sm->log;
  int k = -1; /* the latest entry at or before N / 10 */
  for (int j = 0; j < sm->nlog; j++)
    if (lg[j][0] <= 0.1 * N) k = j;
  if (!sm->found && k >= 0 && fabs(a - lg[k][1]) <= rtol * a &&
      fabs(W - lg[k][2]) <= Wtol) {
    sm->found = 1;
    sm->N_steady = lg[k][0];
  }
  if (k > 0) { /* entries before k are never needed again (N only grows) */
    for (int j = k; j < sm->nlog; j++)
      for (int q = 0; q < 3; q++) lg[j - k][q] = lg[j][q];
    sm->nlog -= k;
  }
  /* with the pruning, about ten entries a decade and one decade: the log
   * never fills */
  if (sm->nlog > 0 && N < LOG_RATIO * lg[sm->nlog - 1][0]) return;
  lg[sm->nlog][0] = N;
  lg[sm->nlog][1] = a;
  lg[sm->nlog][2] = W;
  sm->nlog++;
}
