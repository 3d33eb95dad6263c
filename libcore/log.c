#include "lsph/log.h"

#include <stdarg.h>
#include <stdio.h>

void lsph_logf(const lsph_log *lg, int level, const char *fmt, ...) {
  if (!lg || !lg->log) return;
  char line[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  lg->log(level, line, lg->user);
}

int lsph_progress(const lsph_log *lg, double fraction, const char *text) {
  if (!lg || !lg->progress) return 0;
  return lg->progress(fraction, text ? text : "", lg->user);
}
