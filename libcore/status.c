#include "lsph/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int lsph_fail(lsph_error *e, int code, const char *fmt, ...) {
  if (e) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
    /* one line only */
    for (char *c = e->msg; *c; c++)
      if (*c == '\n') *c = ' ';
    e->code = code;
  }
  return code;
}

void lsph_error_clear(lsph_error *e) {
  if (e) {
    e->code = 0;
    e->msg[0] = '\0';
  }
}

int lsph_exit_code(int status) {
  if (status == LSPH_OK) return 0;
  if (status == LSPH_EUSAGE) return 2;
  return 1;
}
