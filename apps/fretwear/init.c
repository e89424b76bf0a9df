/*
 * The case-file templates of `fretwear init` (init.h).
 */
#include "init.h"

#include <stddef.h>
#include <strings.h>

static const char SI[] =
    "; A fretwear case in SI units: a steel pad (a flat part with rounded\n"
    "; edges) pressed on a steel body by P and rubbed by a tangential load\n"
    "; going from -Q_star to Q_star every cycle. Run it with\n"
    ";   fretwear run case.ini --history history.csv --csv-dir profiles\n"
    "; Loads are per metre of contact length (plane strain).\n"
    "[case]\n"
    "units = si\n"
    "profile = flat_rounded ; flat part of half-width d, edges of radius R\n"
    "E = 210e9       ; Pa, Young's modulus of both bodies\n"
    "nu = 0.3        ; Poisson's ratio\n"
    "R = 0.05        ; m, radius of the rounded edges\n"
    "d = 0.002       ; m, half-width of the flat part (0: a cylinder)\n"
    "P = 6e5         ; N/m, normal load\n"
    "Q_star = 1.8e5  ; N/m, tangential load amplitude, below mu P\n"
    "mu = 0.5        ; friction coefficient\n"
    "; Wear law: dw/dN = 2 Kw |s| p per cycle (s: slip amplitude). From a\n"
    "; measured Archard coefficient k (wear volume per load and sliding\n"
    "; distance) Kw = 2 k, with k in 1/Pa = m^3/(N m); k in mm^3/(N m):\n"
    "; Kw = 2e-9 k. Use the k of the pair (the volume both bodies lose\n"
    "; together), as w counts both.\n"
    "Kw = 5.5e-13    ; 1/Pa\n"
    "gamma = 0       ; share of the debris kept as a third body (0: none)\n"
    "\n"
    "[solver]\n"
    "nodes = 200     ; mesh elements\n"
    "; cycle counts to report; also logspace(1e2, 1e6, 9), steady, inf\n"
    "report = 1e3, 1e4, 1e5, 1e6\n";

static const char DIMENSIONLESS[] =
    "; A fretwear case in the paper's dimensionless units (6.1): lengths\n"
    "; in R, pressures in pi E*/2, E* = E/(2(1 - nu^2)). This is the\n"
    "; paper's example of section 7. Run it with\n"
    ";   fretwear run case.ini --history history.csv --csv-dir profiles\n"
    "[case]\n"
    "units = dimensionless\n"
    "profile = flat_rounded ; flat part of half-width d_bar, edge radius 1\n"
    "P_bar = 0.631e-5  ; normal load 2P/(pi R E*)\n"
    "Q_bar = 0.310e-5  ; stick-zone load 2(mu P - Q*)/(pi mu R E*)\n"
    "Kw_bar = 0.0495   ; wear coefficient pi mu E* Kw/2\n"
    "d_bar = 0.002     ; flat half-width d/R (0: a cylinder)\n"
    "gamma = 0         ; share of the debris kept as a third body\n"
    "mu = 0.5          ; only needed for the surface stress sigma_xx\n"
    "\n"
    "[solver]\n"
    "nodes = 200       ; mesh elements\n"
    "; cycle counts to report; also logspace(1e2, 1e6, 9), steady, inf\n"
    "report = 1e3, 1e4, 1e5, 1e6\n";

const char *init_template(const char *units) {
  if (strcasecmp(units, "si") == 0)
    return SI;
  if (strcasecmp(units, "dimensionless") == 0)
    return DIMENSIONLESS;
  return NULL;
}
