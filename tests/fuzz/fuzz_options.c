/* libFuzzer target: the shared option parsers of tools/tool_common.c
 * (numbers, integers, lists; libcore's lsph/cli.h, whose message they
 * turn into a usage error). The first byte picks the parser, the rest is
 * the option's text. A usage error exits 2 from inside the parser: linked
 * with --wrap=exit (scripts/fuzz.sh), that exit jumps back here, so that the
 * parsers run in the fuzzer's own process and their coverage is seen. An
 * input must return a finite value or exit 2 with a message; any other
 * exit status, a non-finite value or a signal is a bug. Built by
 * scripts/fuzz.sh only. */
#include <math.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <fcntl.h>
#include <unistd.h>

#include "tool_common.h"

static jmp_buf parser_exit;
static int in_parser;
static int null_fd = -1, saved_stderr = -1;

/* the usage messages are expected: they go to /dev/null while a parser runs,
 * and the fuzzer's own log keeps stderr */
static void quiet(int on) {
  fflush(stderr);
  dup2(on ? null_fd : saved_stderr, 2);
}

void __real_exit(int status);
void __wrap_exit(int status) {
  if (in_parser) longjmp(parser_exit, status == 2 ? 1 : 2);
  __real_exit(status);
}

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  tool_init("fuzz");
  null_fd = open("/dev/null", O_WRONLY);
  saved_stderr = dup(2);
  if (null_fd < 0 || saved_stderr < 0) abort();
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 256) return 0;
  char text[257];
  memcpy(text, data, size);
  text[size] = '\0';
  int which = size ? data[0] % 3 : 0;
  const char *t = size ? text + 1 : text;
  int jumped = setjmp(parser_exit);
  if (jumped) {
    in_parser = 0;
    quiet(0);
    if (jumped != 1) abort(); /* exited with a status other than 2 */
    return 0;
  }
  in_parser = 1;
  quiet(1);
  double v[8];
  int n = 1;
  if (which == 0)
    v[0] = tool_parse_double("--x", t);
  else if (which == 1)
    v[0] = (double)tool_parse_long("--n", t);
  else
    n = tool_parse_list("--list", t, v, 8);
  in_parser = 0;
  quiet(0);
  /* checked with stderr back, so that the report reaches the log (a signal
   * inside a parser still leaves its input in crashes/) */
  if (n < 1 || n > 8) abort();
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) abort();
  return 0;
}
