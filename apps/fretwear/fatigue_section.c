/*
 * The [fatigue] section of a case file (fatigue_section.h).
 */
#include "fatigue_section.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#include "decimal_comma.h"
#include "indented_key.h"

static int on_fatigue(void *user, const char *section, const char *name,
                      const char *value) {
  fatigue_section *fs = user;
  static const char *const keys[] = {"nu", "k_findley", "k_fs", "sigma_y",
                                     "L"};
  double *slots[] = {&fs->nu, &fs->k_findley, &fs->k_fs, &fs->sigma_y,
                     &fs->L};
  if (strcmp(section, "fatigue") != 0 || fs->err[0] != '\0') return 1;
  char key[32], line[512];
  const char *v;
  value = indented_uncomment(value, line, sizeof line);
  if (indented_key_split(value, key, sizeof key, &v)) {
    name = key; /* a key line written indented (case_file.c read it so) */
    value = v;
  }
  for (size_t i = 0; i < sizeof keys / sizeof *keys; i++) {
    if (strcmp(name, keys[i]) != 0) continue;
    char *end;
    errno = 0;
    double v = strtod(value, &end);
    while (isspace((unsigned char)*end)) end++;
    char comma[128];
    if (end == value || *end != '\0' || errno == ERANGE || !isfinite(v))
      snprintf(fs->err, sizeof fs->err,
               "[fatigue] %s = '%s': not a finite number%s", name, value,
               decimal_comma_hint(value, comma, sizeof comma) ? comma
               : strpbrk(value, "#;") != NULL
                   ? " (a comment after a value starts with ' ;', a blank "
                     "and a semicolon: write the value alone)"
                   : "");
    else
      *slots[i] = v;
    return 1;
  }
  snprintf(fs->err, sizeof fs->err, "unknown key '%s' in [fatigue]", name);
  return 1;
}

int fatigue_section_read(const char *path, const case_file *cf,
                         fatigue_section *fs, char *err, size_t errlen) {
  memset(fs, 0, sizeof *fs);
  fs->nu = fs->k_findley = fs->k_fs = fs->sigma_y = fs->L = NAN;
  if (ini_parse(path, on_fatigue, fs) < 0) {
    snprintf(err, errlen, "cannot read the file");
    return -1;
  }
  if (fs->err[0] == '\0' && fs->L <= 0)
    snprintf(fs->err, sizeof fs->err, "[fatigue] L = %g: L must be > 0 (the "
             "critical distance, in the case's length unit%s)", fs->L,
             cf->units == FW_UNITS_SI ? ": m" : "");
  if (fs->err[0] == '\0' && fs->sigma_y <= 0)
    snprintf(fs->err, sizeof fs->err, "[fatigue] sigma_y = %g: sigma_y must "
             "be > 0 (the yield stress, in the case's stress unit%s)",
             fs->sigma_y, cf->units == FW_UNITS_SI ? ": Pa" : "");
  if (fs->err[0] == '\0' && isnan(fs->k_fs) != isnan(fs->sigma_y))
    snprintf(fs->err, sizeof fs->err, "[fatigue] %s = %g is given without %s "
             "(Fatemi-Socie needs both; leave both out for SWT and Findley "
             "only)", isnan(fs->k_fs) ? "sigma_y" : "k_fs",
             isnan(fs->k_fs) ? fs->sigma_y : fs->k_fs,
             isnan(fs->k_fs) ? "k_fs" : "sigma_y");
  if (fs->err[0] == '\0' && cf->units == FW_UNITS_SI && !isnan(fs->nu))
    snprintf(fs->err, sizeof fs->err, "[fatigue] nu = %g: an SI case's nu "
             "is [case] nu (remove nu from [fatigue])", fs->nu);
  if (fs->err[0] == '\0' && !isnan(fs->nu) && !(fs->nu > -1 && fs->nu < 0.5))
    snprintf(fs->err, sizeof fs->err, "[fatigue] nu = %g: nu must be > -1 "
             "and < 0.5 (Poisson's ratio)", fs->nu);
  if (fs->err[0] != '\0') {
    snprintf(err, errlen, "%s", fs->err);
    case_file_locate(cf, err, errlen);
    return -1;
  }
  return 0;
}
