/*
 * The option or command a mistyped one was meant to be
 * (option_nearest.h).
 */
#include "option_nearest.h"

#include <string.h>

#include "keys.h"

const char *option_nearest(const char *arg, const char *const *names) {
  char name[64];
  const char *best = NULL;
  size_t len = strcspn(arg, "="), i, d_best = 3; /* at most 2 edits */
  if (len >= sizeof name)
    return NULL;
  memcpy(name, arg, len);
  name[len] = '\0';
  for (i = 0; names[i] != NULL; i++) {
    size_t d = key_distance(names[i], name);
    if (d < d_best) {
      d_best = d;
      best = names[i];
    }
  }
  if (best != NULL || len < 3)
    return best;
  /* else the one name it begins (--hist: --history), if only one */
  for (i = 0; names[i] != NULL; i++)
    if (strncmp(names[i], name, len) == 0) {
      if (best != NULL)
        return NULL;
      best = names[i];
    }
  return best;
}

void option_unknown(FILE *fp, const char *cmd, const char *arg,
                    const char *const *options) {
  const char *best = option_nearest(arg, options);
  fprintf(fp, "fretwear%s%s: unknown option %s", cmd ? " " : "",
          cmd ? cmd : "", arg);
  if (best != NULL)
    fprintf(fp, " (did you mean %s?)", best);
  fputc('\n', fp);
}
