/*
 * The [fatigue] section of a case file, the constants of fretwear stress
 * and fatigue (nu, k_findley, k_fs, sigma_y, L), read and checked by every
 * command before its run: each a finite number, L > 0, sigma_y > 0, k_fs
 * and sigma_y together (Fatemi-Socie needs both), no nu in an SI case
 * (its nu is [case] nu), -1 < nu < 0.5.
 */
#ifndef FRETWEAR_CLI_FATIGUE_SECTION_H
#define FRETWEAR_CLI_FATIGUE_SECTION_H

#include <stddef.h>

#include "case_file.h"

typedef struct {
  double nu, k_findley, k_fs, sigma_y, L; /* NAN: not given */
  char err[CLI_ERR_LEN];
} fatigue_section;

/* Read and check [fatigue] of the case file path, read as cf: 0, or -1
 * with the first problem, at its key's line, in err. */
int fatigue_section_read(const char *path, const case_file *cf,
                         fatigue_section *fs, char *err, size_t errlen);

#endif /* FRETWEAR_CLI_FATIGUE_SECTION_H */
