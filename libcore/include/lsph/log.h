/* A log sink and a progress callback, in the manner of GDAL's
 * GDALProgressFunc: the library reports, the caller decides where it goes. */
#ifndef LSPH_LOG_H
#define LSPH_LOG_H

#ifdef __cplusplus
extern "C" {
#endif

enum lsph_log_level { LSPH_LOG_INFO = 0, LSPH_LOG_WARN = 1 };

/* Receives one message line (no trailing newline). */
typedef void (*lsph_log_fn)(int level, const char *line, void *user);

/* Receives the fraction done in [0,1] and a short status text; returning
 * non-zero asks the library to stop (it then fails with LSPH_EINTR). */
typedef int (*lsph_progress_fn)(double fraction, const char *text, void *user);

typedef struct lsph_log {
  lsph_log_fn log;            /* may be NULL: messages are dropped */
  lsph_progress_fn progress;  /* may be NULL: no progress reported */
  void *user;
} lsph_log;

/* Send a formatted line to the sink (no-op when lg or lg->log is NULL). */
void lsph_logf(const lsph_log *lg, int level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Report progress; returns non-zero when the caller asked to stop. */
int lsph_progress(const lsph_log *lg, double fraction, const char *text);

#ifdef __cplusplus
}
#endif
#endif
