/* The wear law at a point. Archard's law over a cycle gives (2.3), (6.3):
 * the wear grows at the rate dw/dN = 2 K_w |s| p, s the slip amplitude. A
 * step of a time scheme (scheme.c) makes it w = B + h |s| p with B, h known
 * before the step (stage.c); with the third-body slip term
 * s = sigma + gamma k_t p w (6.4) the wear at a node solves, given p, sigma,
 *   w (1 - sg h gamma k_t p^2) = B + sg h p sigma,  sg = sign(s).
 * The pressure enters as it is: the model has no separation condition. */
#include <math.h>
#include "fw_disc.h"

int fw_wear_point(double B, double h, double gkt, double p, double sig,
                  double *w, double *s, double *dw_dsig, double *dw_dp,
                  double *dw_dB) {
  for (int sg = 1; sg >= -1; sg -= 2) {
    double D = 1.0 - sg * h * gkt * p * p;
    if (!(D > 0)) continue; /* no solution with this sign of s */
    double wv = (B + sg * h * p * sig) / D;
    double sv = sig + gkt * p * wv;
    if (sg == 1 ? sv >= 0 : sv <= 0) {
      *w = wv;
      *s = sv;
      *dw_dsig = sg * h * p / D;
      *dw_dp = sg * h * (sig + 2.0 * gkt * p * wv) / D;
      *dw_dB = 1.0 / D;
      return 0;
    }
  }
  if (!(1.0 - h * gkt * p * p > 0)) return -1; /* neither sign of s works */
  /* sv changed sign between the branches only through rounding: s = 0 */
  *w = B;
  *s = 0;
  *dw_dsig = *dw_dp = 0;
  *dw_dB = 1.0;
  return 0;
}
