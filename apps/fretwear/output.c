/*
 * Output files written to a temporary name and renamed when complete
 * (output.h).
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "output.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The process's umask (mkstemp makes files 0600; outputs get the usual
 * 0666 & ~umask). */
static mode_t umask_value(void) {
  mode_t m = umask(0);
  umask(m);
  return m;
}

int out_rename(const char *tmp, const char *path) {
  if (chmod(tmp, 0666 & ~umask_value()) != 0)
    return -1;
  return rename(tmp, path);
}

/* Whether the directory dir (its first dlen characters) is, resolved, in
 * /proc or /sys: kernel file systems that take no new files (whatever the
 * permissions say, also to root). */
static int system_dir(const char *dir, int dlen) {
  static const char *const SYSTEM[] = {"/proc", "/sys"};
  char part[4096], *real;
  size_t i;
  int in = 0;
  snprintf(part, sizeof part, "%.*s", dlen, dir);
  real = realpath(part, NULL);
  for (i = 0; real != NULL && i < sizeof SYSTEM / sizeof *SYSTEM; i++) {
    size_t len = strlen(SYSTEM[i]);
    if (strncmp(real, SYSTEM[i], len) == 0 &&
        (real[len] == '\0' || real[len] == '/'))
      in = 1;
  }
  free(real);
  return in;
}

void out_cannot_make(const char *path, int is_dir, int e, char *err,
                     size_t errlen) {
  const char *slash = strrchr(path, '/');
  int dlen = is_dir ? (int)strlen(path)
             : slash == NULL ? 1
             : slash == path ? 1 : (int)(slash - path);
  const char *dir = is_dir || slash != NULL ? path : ".";
  const char *what = is_dir ? "files in it" : "the file";
  if (system_dir(dir, dlen))
    e = ENOENT; /* said as the system directory it is */
  switch (e) {
  case EACCES:
  case EPERM:
    snprintf(err, errlen, "%s: %s cannot be written: the directory %.*s gives "
             "you no permission to make files", path, what, dlen, dir);
    return;
  case EROFS:
    snprintf(err, errlen, "%s: %s cannot be written: the directory %.*s is on "
             "a read-only file system", path, what, dlen, dir);
    return;
  case ENOSPC:
  case EDQUOT:
    snprintf(err, errlen, "%s: %s cannot be written: the disk of %.*s is full "
             "(or your quota is used up)", path, what, dlen, dir);
    return;
  case ENOENT:
    snprintf(err, errlen, "%s: %s cannot be written: the directory %.*s takes "
             "no new files (a system directory such as /proc or /sys)", path,
             what, dlen, dir);
    return;
  default:
    snprintf(err, errlen, "%s: %s cannot be written in the directory %.*s: %s",
             path, what, dlen, dir, strerror(e));
  }
}

/* The temporary files open now, for out_remove_pending (a copy of each
 * name: the out_file may move). */
#define PENDING_MAX 16
static char pending[PENDING_MAX][sizeof ((out_file *)0)->tmp];

static void pending_set(const char *from, const char *to) {
  size_t i;
  for (i = 0; i < PENDING_MAX; i++)
    if (strcmp(pending[i], from) == 0) {
      snprintf(pending[i], sizeof pending[i], "%s", to);
      return;
    }
}

void out_remove_pending(void) {
  size_t i;
  for (i = 0; i < PENDING_MAX; i++)
    if (pending[i][0] != '\0')
      unlink(pending[i]);
}

int out_open(out_file *o, const char *path, char *err, size_t errlen) {
  int fd, len;
  memset(o, 0, sizeof *o);
  o->path = path;
  if (strcmp(path, "-") == 0) {
    o->fp = stdout;
    return 0;
  }
  len = snprintf(o->tmp, sizeof o->tmp, "%s.tmp-XXXXXX", path);
  if (len < 0 || (size_t)len >= sizeof o->tmp) {
    snprintf(err, errlen, "%s: path too long", path);
    return -1;
  }
  if (out_make_parents(path, err, errlen) != 0) {
    o->tmp[0] = '\0';
    return -1;
  }
  fd = mkstemp(o->tmp);
  if (fd < 0 || (o->fp = fdopen(fd, "w")) == NULL) {
    out_cannot_make(path, 0, errno, err, errlen);
    if (fd >= 0) {
      close(fd);
      unlink(o->tmp);
    }
    o->tmp[0] = '\0';
    return -1;
  }
  pending_set("", o->tmp);
  return 0;
}

int out_commit(out_file *o, char *err, size_t errlen) {
  int bad;
  if (o->fp == NULL)
    return 0;
  if (o->fp == stdout) {
    o->fp = NULL;
    if (fflush(stdout) != 0 || ferror(stdout)) {
      snprintf(err, errlen, "standard output: write error");
      return -1;
    }
    return 0;
  }
  bad = ferror(o->fp);
  if (fclose(o->fp) != 0)
    bad = 1;
  o->fp = NULL;
  pending_set(o->tmp, "");
  if (bad || out_rename(o->tmp, o->path) != 0) {
    snprintf(err, errlen, "%s: write error: %s", o->path, strerror(errno));
    unlink(o->tmp);
    o->tmp[0] = '\0';
    return -1;
  }
  o->tmp[0] = '\0';
  return 0;
}

void out_abort(out_file *o) {
  if (o->fp != NULL && o->fp != stdout)
    fclose(o->fp);
  if (o->tmp[0] != '\0') {
    pending_set(o->tmp, "");
    unlink(o->tmp);
  }
  o->fp = NULL;
  o->tmp[0] = '\0';
}

/* The directories this process made, in the order made, for
 * out_remove_made_dirs (one beyond MADE_MAX is made but not recorded). */
#define MADE_MAX 32
static char made[MADE_MAX][4096];
static volatile size_t n_made;

void out_remove_made_dirs(void) {
  size_t i;
  for (i = n_made; i > 0; i--)
    rmdir(made[i - 1]); /* fails, and keeps it, if anything is in it */
}

/* mkdir of dir, recorded if it made it (with the first one recorded,
 * out_remove_made_dirs is registered to run at exit); 0, or -1 with
 * errno. */
static int make_dir(const char *dir) {
  if (mkdir(dir, 0777) != 0)
    return errno == EEXIST ? 0 : -1;
  if (n_made < MADE_MAX) {
    if (n_made == 0)
      atexit(out_remove_made_dirs);
    snprintf(made[n_made], sizeof made[n_made], "%s", dir);
    n_made++;
  }
  return 0;
}

int out_make_parents(const char *path, char *err, size_t errlen) {
  char part[4096];
  size_t i, len = strlen(path);
  if (len >= sizeof part) {
    snprintf(err, errlen, "%s: the name is too long", path);
    return -1;
  }
  /* every level before the last '/', as mkdir -p: a/b/c makes a and a/b */
  for (i = 1; i < len; i++)
    if (path[i] == '/' && path[i - 1] != '/') {
      memcpy(part, path, i);
      part[i] = '\0';
      if (make_dir(part) != 0) {
        int e = errno;
        if (system_dir(part, strrchr(part, '/') == part
                                 ? 1 : (int)(strrchr(part, '/') - part)))
          snprintf(err, errlen, "%s: cannot make the directory %s: a system "
                   "directory such as /proc or /sys takes no new files",
                   path, part);
        else
          snprintf(err, errlen, "%s: cannot make the directory %s: %s", path,
                   part, strerror(e));
        return -1;
      }
    }
  return 0;
}

int out_make_dir(const char *dir, char *err, size_t errlen) {
  if (out_make_parents(dir, err, errlen) != 0)
    return -1;
  if (make_dir(dir) != 0) {
    const char *slash = strrchr(dir, '/');
    int e = errno;
    if (slash != NULL &&
        system_dir(dir, slash == dir ? 1 : (int)(slash - dir)))
      snprintf(err, errlen, "%s: cannot make the directory: a system "
               "directory such as /proc or /sys takes no new files", dir);
    else
      snprintf(err, errlen, "%s: cannot make the directory: %s", dir,
               strerror(e));
    return -1;
  }
  struct stat st;
  if (stat(dir, &st) == 0 && !S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "%s: not a directory, an existing file (--csv-dir "
             "needs a directory: a new name makes one)", dir);
    return -1;
  }
  if (access(dir, W_OK | X_OK) != 0) {
    out_cannot_make(dir, 1, errno, err, errlen);
    return -1;
  }
  return 0;
}
