/* What every lsph program shares: messages in the form "program: input: what
 * is wrong", exit codes (0 ok, 1 data/run-time, 2 usage), --version, the
 * stdin/stdout defaults of the pipeline, and a stderr log sink with progress
 * shown only on a terminal. */
#ifndef LSPH_TOOL_COMMON_H
#define LSPH_TOOL_COMMON_H

#include <stdio.h>

#include "lsph/log.h"
#include "lsph/status.h"

/* Set the program name used in messages ("dem2bnd", "seed", ...). */
void tool_init(const char *program);
const char *tool_program(void);

/* "program: message" on stderr, then "Try 'lsph-program --help'." and exit 2. */
_Noreturn void tool_usage_error(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));
/* Print the library error as one line and return the exit code for it. */
int tool_report(int status, const lsph_error *e);
/* Print the versions of lsph and its libraries on stdout. */
void tool_print_version(void);

/* --help, the hidden --list-options and --version, as the library's parser
 * of the tool found them asked: print help_text() or list_text() (malloc'd
 * by the library) or the versions on stdout and return the exit status;
 * -1 when none was asked and the tool goes on. */
int tool_info(int help, int list_options, int version, char *(*help_text)(void),
              char *(*list_text)(void));

/* Input: path as given; NULL means "-" when stdin is not a terminal, else a
 * usage error. Output: likewise for stdout. */
const char *tool_input(const char *path);
const char *tool_output(const char *path);
/* Usage error unless out differs from in (same file = same device+inode). */
void tool_refuse_same_file(const char *in, const char *out);

/* Parse numbers strictly (whole string, finite) with libcore's parsers
 * (lsph/cli.h, those of the options libcore parses); their message as a
 * usage error otherwise (lsph-case). */
double tool_parse_double(const char *option, const char *text);
long tool_parse_long(const char *option, const char *text);
/* Parse "a,b,c,..." into at most max doubles; returns the count. */
int tool_parse_list(const char *option, const char *text, double *v, int max);

/* A log for libcore: info and warnings as "program: line" on stderr (unless
 * quiet), progress as a single rewritten line only when stderr is a tty. */
lsph_log tool_log(int quiet);
/* End a progress line if one was drawn. */
void tool_progress_done(void);

#endif
