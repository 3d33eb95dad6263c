/* libFuzzer target: the shared option parsers of tools/tool_common.c
 * (numbers, integers, lists). The first byte picks the parser, the rest is
 * the option's text. A usage error exits 2 from inside the parser, so each
 * input is parsed in a child process: it must exit 0 with a finite value or
 * 2 with a message, never die of a signal. Built by scripts/fuzz.sh only. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include "tool_common.h"

/* Linked with --wrap=exit (scripts/fuzz.sh): the parsers' exit(2) ends the
 * child at once with that status. */
void __wrap_exit(int status) { _exit(status); }

static void parse_all(const char *text) {
  double v[8];
  int n = tool_parse_list("--list", text, v, 8);
  if (n < 1 || n > 8) abort();
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 256) return 0;
  char text[257];
  memcpy(text, data, size);
  text[size] = '\0';
  pid_t pid = fork();
  if (pid == 0) {
    int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    tool_init("fuzz");
    int which = size ? data[0] % 3 : 0;
    const char *t = size ? text + 1 : text;
    if (which == 0) {
      double x = tool_parse_double("--x", t);
      if (!isfinite(x)) abort();
    } else if (which == 1) {
      (void)tool_parse_long("--n", t);
    } else {
      parse_all(t);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  /* 0: accepted, 2: a usage error; anything else (a signal) is a bug */
  if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 2)) abort();
  return 0;
}
