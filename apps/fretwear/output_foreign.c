/*
 * Output paths that hold a file of something else (output_foreign.h).
 */
#include "output_foreign.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

/* How fretwear's outputs begin (the JSON summary as cJSON prints it), the
 * kind each is of, and the output in words. */
static const struct {
  const char *start;
  foreign_kind kind;
  const char *what;
} outputs[] = {
    {"{\n\t\"version\":", FOREIGN_JSON, "a fretwear JSON summary"},
    {"N,a,W,", FOREIGN_HISTORY, "a fretwear history CSV"},
    {"x,z,branch,", FOREIGN_CYCLE, "a fretwear stress table"},
    {"x,z,swt,", FOREIGN_CYCLE, "a fretwear fatigue table"},
    {"\x89PNG", FOREIGN_PLOT, "a PNG image"},
    {"x,p,q,s,w,", FOREIGN_PROFILE, "a fretwear profile CSV"},
};

/* Of each kind of output path: what it may hold, a file name to give for
 * a directory, and the fix for a file of something else. */
static const struct {
  const char *wanted, *example, *fix;
} kinds[] = {
    [FOREIGN_JSON] = {"a JSON summary of fretwear", "summary.json",
                      "give it another name"},
    [FOREIGN_HISTORY] = {"a history CSV of fretwear", "history.csv",
                         "give it another name"},
    [FOREIGN_CYCLE] = {"a stress or fatigue table of fretwear", "stress.csv",
                       "give it another name"},
    [FOREIGN_PLOT] = {"a PNG image", "plot.png",
                      "name the plots with --out PREFIX"},
    [FOREIGN_PROFILE] = {"a profile CSV of fretwear", "case_N0.csv",
                         "give the run another --csv-dir"},
};

int output_foreign(const char *option, const char *path, foreign_kind kind,
                   char *err, size_t errlen) {
  char head[64] = "", line[48];
  size_t got, i, len;
  FILE *fp;
  struct stat st;
  if (path == NULL || strcmp(path, "-") == 0)
    return 0;
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "%s %s is a directory: give the name of a file "
             "(%s/%s, say)", option, path, path, kinds[kind].example);
    return -1;
  }
  if ((fp = fopen(path, "rb")) == NULL)
    return 0; /* missing (or unreadable: out_open says why) */
  got = fread(head, 1, sizeof head - 1, fp);
  fclose(fp);
  if (got == 0)
    return 0;
  const char *fix = kinds[kind].fix;
  for (i = 0; i < sizeof outputs / sizeof *outputs; i++) {
    len = strlen(outputs[i].start);
    if (got < len || memcmp(head, outputs[i].start, len) != 0)
      continue;
    if (outputs[i].kind == kind)
      return 0;
    snprintf(err, errlen, "%s %s holds %s, not %s: %s, or remove %s first",
             option, path, outputs[i].what, kinds[kind].wanted, fix, path);
    return -1;
  }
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
           option, path, kinds[kind].wanted,
           text ? "its first line: '" : "it is not text", text ? line : "",
           !text ? "" : end ? "'" : "...'", fix, path);
  return -1;
}
