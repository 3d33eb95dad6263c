#include "tool_common.h"

#include <malloc.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lsph/cli.h"
#include "lsph/version.h"

static const char *program = "lsph";
static int progress_drawn = 0;

void tool_init(const char *name) {
  program = name;
  /* a reader that closes the pipe early gives a write error we report,
     not a silent death */
  signal(SIGPIPE, SIG_IGN);
  /* blocks of 32 MiB and more from mmap, always: glibc's own threshold
     moves up to the largest block freed (at most 32 MiB), so whether a
     growing file image and its serialised copy come from the heap, where
     the copies its growth leaves stay resident, depends on what was freed
     before. Fixed at glibc's largest, the solver's arrays come from the
     heap, as they do once glibc has raised its threshold (one of 1 MiB
     put each on pages of its own, and the step loop of 10^6 particles
     took 15-20% longer); the
     peak of a 3D dam break of 65 536 particles: 202 MiB with glibc's
     rule, 180 with this; docs/performance.md, "Memory" */
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
}
const char *tool_program(void) { return program; }

void tool_usage_error(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "%s: ", program);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fprintf(stderr, "\nTry 'lsph-%s --help'.\n", program);
  exit(2);
}

int tool_report(int status, const lsph_error *e) {
  if (status == LSPH_OK) return 0;
  tool_progress_done();
  fprintf(stderr, "%s: %s\n", program,
          e && e->msg[0] ? e->msg : "failed (no message)");
  return lsph_exit_code(status);
}

void tool_print_version(void) {
  char buf[512];
  lsph_version_report(buf, sizeof buf);
  printf("lsph-%s (%s)", program, buf);
}

const char *tool_input(const char *path) {
  if (path) return path;
  if (isatty(STDIN_FILENO))
    tool_usage_error("no input: give a file, or '-' and a pipe on stdin");
  return "-";
}

const char *tool_output(const char *path) {
  if (path) return path;
  if (isatty(STDOUT_FILENO))
    tool_usage_error("no output: give -o FILE, or redirect stdout");
  return "-";
}

void tool_refuse_same_file(const char *in, const char *out) {
  struct stat a, b;
  if (!in || !out || !strcmp(in, "-") || !strcmp(out, "-")) return;
  if (stat(in, &a) == 0 && stat(out, &b) == 0 && a.st_dev == b.st_dev &&
      a.st_ino == b.st_ino)
    tool_usage_error("%s: output would overwrite the input; choose another -o", out);
}

/* libcore's parsers (lsph/cli.h), their message as a usage error */
double tool_parse_double(const char *option, const char *text) {
  double v = 0;
  lsph_error e;
  if (lsph_cli_number(option, text, &v, &e)) tool_usage_error("%s", e.msg);
  return v;
}

long tool_parse_long(const char *option, const char *text) {
  long v = 0;
  lsph_error e;
  if (lsph_cli_long(option, text, &v, &e)) tool_usage_error("%s", e.msg);
  return v;
}

int tool_parse_list(const char *option, const char *text, double *v, int max) {
  int n = 0;
  lsph_error e;
  if (lsph_cli_numbers(option, text, v, max, &n, &e)) tool_usage_error("%s", e.msg);
  return n;
}

static void log_line(int level, const char *line, void *user) {
  int quiet = *(int *)user;
  if (quiet && level == LSPH_LOG_INFO) return;
  tool_progress_done();
  fprintf(stderr, "%s: %s%s\n", program, level == LSPH_LOG_WARN ? "warning: " : "",
          line);
}

static int progress_line(double fraction, const char *text, void *user) {
  (void)user;
  fprintf(stderr, "\r%s: %5.1f%% %s\033[K", program, 100.0 * fraction, text);
  fflush(stderr);
  progress_drawn = 1;
  return 0;
}

lsph_log tool_log(int quiet) {
  static int q;
  q = quiet;
  lsph_log lg = {log_line, isatty(STDERR_FILENO) && !quiet ? progress_line : NULL,
                 &q};
  return lg;
}

void tool_progress_done(void) {
  if (progress_drawn) {
    fputc('\n', stderr);
    progress_drawn = 0;
  }
}

int tool_info(int help, int list_options, int version, char *(*help_text)(void),
              char *(*list_text)(void)) {
  if (help || list_options) {
    char *text = help ? help_text() : list_text();
    if (!text) {
      lsph_error e;
      return tool_report(lsph_fail(&e, LSPH_ENOMEM, "out of memory"), &e);
    }
    fputs(text, stdout);
    free(text);
    return 0;
  }
  if (version) {
    tool_print_version();
    return 0;
  }
  return -1;
}
