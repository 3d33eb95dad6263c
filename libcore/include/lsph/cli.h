/* What the library's parsers of the tools' command lines share (GDAL's
 * pattern: lsph/dem2bnd_cli.h, lsph/post_cli.h, lsph/seed_cli.h,
 * lsph/run_options.h): strict numbers with the tools' messages, and for a
 * table of options the getopt_long tables, the step that turns getopt's
 * '?' and ':' into one message, the hidden --list-options text and
 * --help's option lines. Nothing here prints or exits. */
#ifndef LSPH_CLI_H
#define LSPH_CLI_H

#include <stddef.h>

#include "lsph/status.h"
#include "lsph/text.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The whole of text as a finite number: LSPH_OK, or LSPH_EUSAGE with
 * "OPTION: 'TEXT' is not a number" ('5m', 'nan', 'inf', '1e400', ''). */
int lsph_cli_number(const char *option, const char *text, double *v, lsph_error *e);
/* The whole of text as a decimal long: "OPTION: 'TEXT' is not an integer". */
int lsph_cli_long(const char *option, const char *text, long *v, lsph_error *e);
/* "a,b,..." into at most max numbers, *n of them: "OPTION: 'TEXT' is not a
 * comma-separated list of numbers", "OPTION: 'TEXT' has more than MAX
 * numbers". */
int lsph_cli_numbers(const char *option, const char *text, double *v, int max, int *n,
                     lsph_error *e);

/* One option of a tool's table. */
typedef struct lsph_cli_option {
  const char *name; /* long name without "--"; NULL: the letter alone ("-o") */
  int letter;       /* short option, 0: none */
  int arg;          /* 1: takes a value */
  int id;           /* what the parse step gives for it (the letter, when there is one) */
  const char *meta; /* the value's name in --help; "" for none */
  const char *help; /* --help text, lines split by '\n'; a leading '\n' starts
                       it on the line below the option; "": the option alone
                       on its line; NULL: the next row shares the line
                       ("--help, --version") */
} lsph_cli_option;

/* getopt_long's tables of the n options: lopts has n + 1 entries (the
 * long names, then a zero row), shorts 2 n + 2 characters. Resets getopt
 * (optind 0, opterr 0) for a parse. */
struct option;
void lsph_cli_start(const lsph_cli_option *o, size_t n, struct option *lopts, char *shorts);
/* The next option of argv: LSPH_OK with *id and *arg (*id 0 at the end:
 * optind is then the first operand), or LSPH_EUSAGE with "unknown option
 * '--x'", "unknown option '-x'" or "option '--x' needs a value". */
int lsph_cli_next(int argc, char **argv, const struct option *lopts, const char *shorts, int *id,
                  const char **arg, lsph_error *e);

/* What an option callback returns to end the parse with LSPH_OK (--help,
 * --version: the rest of argv is not read). */
#define LSPH_CLI_DONE (-1)
/* One option: id (the table's letter or id) and its value (NULL for a
 * flag) into ctx; LSPH_OK, LSPH_CLI_DONE or an error code with e set. */
typedef int (*lsph_cli_option_fn)(void *ctx, int id, const char *arg, lsph_error *e);
/* Every option of argv, from the table o of n options (lsph_cli_start,
 * lsph_cli_next), through option: LSPH_OK at the first operand (optind),
 * LSPH_CLI_DONE when option returned it, or the first error (usage, or
 * option's own). */
int lsph_cli_options(int argc, char **argv, const lsph_cli_option *o, size_t n,
                     lsph_cli_option_fn option, void *ctx, lsph_error *e);

/* "--name" a line, and "-x" after it for a letter (alone for a letter
 * alone): the hidden --list-options (tests/cli/help_options.sh). NULL when
 * out of memory; the caller frees it. */
char *lsph_cli_list(const lsph_cli_option *o, size_t n);
/* --help's lines of the n options into t: "  -x, --name META" ("  -x META"
 * for a letter alone; or, with indent, "      --name META" for an option
 * without a letter), the text at column (after two spaces when the head
 * reaches it), its later lines at the column too. */
void lsph_cli_help_lines(lsph_text *t, const lsph_cli_option *o, size_t n, int column,
                         int indent);
/* A whole --help: intro, the option lines (lsph_cli_help_lines), outro.
 * NULL when out of memory; the caller frees it. */
char *lsph_cli_help(const char *intro, const lsph_cli_option *o, size_t n, int column,
                    int indent, const char *outro);

#ifdef __cplusplus
}
#endif
#endif
