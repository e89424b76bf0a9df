/*
 * Output paths that hold a file fretwear did not write (output_foreign.h).
 */
#include "output_foreign.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

/* How fretwear's text outputs begin: the JSON summary (as cJSON prints
 * it), the history CSV, the stress and the fatigue tables. */
static const char *const text_starts[] = {"{\n\t\"version\":", "N,a,W,",
                                          "x,z,branch,", "x,z,swt,"};
static const char png_start[] = "\x89PNG";

static int begins(const char *head, size_t got, const char *start) {
  size_t len = strlen(start);
  return got >= len && memcmp(head, start, len) == 0;
}

int output_foreign(const char *option, const char *path, int png, char *err,
                   size_t errlen) {
  char head[64] = "", line[48];
  size_t got, i;
  int ours = 0;
  FILE *fp;
  if (path == NULL || strcmp(path, "-") == 0 ||
      (fp = fopen(path, "rb")) == NULL)
    return 0; /* missing (or unreadable: out_open says why) */
  got = fread(head, 1, sizeof head - 1, fp);
  fclose(fp);
  if (png)
    ours = begins(head, got, png_start);
  else
    for (i = 0; i < sizeof text_starts / sizeof *text_starts; i++)
      ours |= begins(head, got, text_starts[i]);
  if (got == 0 || ours)
    return 0;
  /* its first line, if it is text */
  for (i = 0; i < got && i < sizeof line - 1 &&
              (isprint((unsigned char)head[i]) || head[i] == '\t');
       i++)
    line[i] = head[i];
  line[i] = '\0';
  int end = i == got || head[i] == '\n' || head[i] == '\r';
  int text = end || i == sizeof line - 1;
  snprintf(err, errlen,
           "%s %s holds something other than %s (%s%s%s): %s, or remove %s "
           "first",
           option, path, png ? "a PNG image" : "an output of fretwear",
           text ? "its first line: '" : "it is not text", text ? line : "",
           !text ? "" : end ? "'" : "...'",
           png ? "name the plots with --out PREFIX" : "give it another name",
           path);
  return -1;
}
