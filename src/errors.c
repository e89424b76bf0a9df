/* The status list (one X-macro table in fretwear.h) and message formatting. */
#include <stdarg.h>
#include <stdio.h>
#include "fw_base.h"

const char *fw_strerror(int status) {
#define FW_STATUS_CASE(name, value, text) \
  case value:                             \
    return text;
  switch (status) { FW_STATUS_LIST(FW_STATUS_CASE) default: break; }
#undef FW_STATUS_CASE
  return "unknown status";
}

int fw_error(char *buf, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, FW_MSG_LEN, fmt, ap);
  va_end(ap);
  return status;
}
