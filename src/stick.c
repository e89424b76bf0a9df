/* The stick zone (section 3). For the same elastic constants q*(x) solves
 * (3.4)-(3.5); its half-width c* follows from (3.7), which for the flat punch
 * with rounded edges is (7.2): c^2 acos(d/c) - d sqrt(c^2 - d^2) = pi Q-bar,
 * the half-width equation of a contact carrying the load Q-bar. Hence
 * q*-bar(x) = pi-bar(x, c*). c* and q* do not change with N. */
#include "fw_profile.h"

int fw_stick_solve(double Q, double d, double *cstar, char *msg) {
  return fw_halfwidth_solve(Q, d, cstar, msg);
}

double fw_stick_qstar(double x, double cstar, double d) {
  return fw_punch_pressure(x, cstar, d);
}
